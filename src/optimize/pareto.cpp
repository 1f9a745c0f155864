// Trade-off fronts between two targets by the epsilon-constraint method.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "search.hpp"
#include "slasim/optimize.hpp"

namespace slasim {

namespace {

using optimizer::Objective;
using optimizer::Search;

// Every target but a and b met, and every constraint.
bool othersMet(const Problem& p, const std::vector<double>& x, int a, int b) {
  const std::vector<double> s = reanalyseTargets(p, x);
  for (std::size_t j = 0; j < s.size(); ++j)
    if (static_cast<int>(j) != a && static_cast<int>(j) != b && !p.targets[j].met(s[j])) return false;
  const std::vector<double> m = constraintMargins(p, x);
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!constraintMet(p.constraints[i], m[i])) return false;
  return true;
}

// What B's optimisation minimises: a max target's statistic, a min target's negative, a value
// target's squared distance from its value.
Objective objectiveOf(const Problem& p, int b) {
  const Target& t = p.targets[b];
  if (t.value) return {b, 1.0, *t.value};
  return {b, t.max ? 1.0 : -1.0, std::nullopt};
}

void append(std::vector<StageSummary>& to, const std::vector<StageSummary>& from, const std::string& prefix) {
  for (StageSummary s : from) {
    s.stage = prefix + s.stage;
    to.push_back(s);
  }
}

}  // namespace

ParetoFront paretoFront(const Problem& problem, int a, int b, int points, const OptimizeOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  ParetoFront front;
  front.a = a;
  front.b = b;
  // Each search reports on its own; the caller hears one run.
  int evaluations_before = 0;  // of the searches finished
  std::string stage;
  auto optionsFor = [&](const std::string& prefix) {
    OptimizeOptions o = options;
    if (options.progress)
      o.progress = [&, prefix](const OptimizeProgress& p) {
        stage = prefix + p.stage;
        options.progress({stage.c_str(), evaluations_before + p.evaluations, p.best_merit,
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()});
      };
    return o;
  };
  auto finish = [&](const Search& search, const std::string& prefix) {
    append(front.stages, search.stages(), prefix);
    evaluations_before += search.evaluations();
    front.cancelled = front.cancelled || search.stopped();
  };
  auto done = [&] {
    front.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return front;
  };

  // 1. A design that meets every other target: the smallest change, as optimize finds it.
  const OptimizeOptions base_options = optionsFor("feasible: ");
  Search base(problem, base_options, {a, b});
  std::vector<double> feasible = base.global();
  if (!base.stopped()) feasible = base.smallestChange(feasible);
  finish(base, "feasible: ");
  if (front.cancelled) return done();

  // 2. A's reachable range over the designs that meet the others: its min and its max.
  const OptimizeOptions range_options = optionsFor("range of A: ");
  Search range(problem, range_options, {a, b});
  range.setObjective({a, 1.0, std::nullopt});
  const std::vector<double> lowest = range.smallestChange(feasible);
  range.setObjective({a, -1.0, std::nullopt});
  const std::vector<double> highest = range.smallestChange(feasible);
  finish(range, "range of A: ");
  if (front.cancelled) return done();
  front.a_min = reanalyseTargets(problem, lowest)[a];
  front.a_max = reanalyseTargets(problem, highest)[a];

  // 3. A held at each value in turn (an equality target), B optimised, from the previous point.
  std::vector<double> from = lowest;
  const double span = front.a_max - front.a_min;
  for (int k = 0; k < points; ++k) {
    const double held = points > 1 ? front.a_min + span * k / (points - 1) : front.a_min;
    Problem at = problem;
    Target& hold = at.targets[a];
    hold.value = held;
    hold.min.reset();
    hold.max.reset();
    hold.robust.reset();
    hold.tolerance = std::max(1e-9, 1e-4 * std::abs(span));
    const std::string prefix = "point " + std::to_string(k + 1) + " of " + std::to_string(points) + ": ";
    const OptimizeOptions point_options = optionsFor(prefix);
    Search search(at, point_options, {b});
    search.setObjective(objectiveOf(at, b));
    const std::vector<double> x = search.smallestChange(from);
    finish(search, prefix);
    if (front.cancelled) break;  // this point's search did not finish: the front ends before it
    const std::vector<double> s = reanalyseTargets(problem, x);
    ParetoPoint p;
    p.a = s[a];
    p.b = s[b];
    p.met = othersMet(problem, x, a, b) && std::isfinite(p.a) && std::isfinite(p.b);
    p.x = x;
    front.points.push_back(p);
    if (p.met) from = x;  // continuation: the next point starts from this one
  }
  std::sort(front.points.begin(), front.points.end(), [](const ParetoPoint& l, const ParetoPoint& r) { return l.a < r.a; });
  return done();
}

}  // namespace slasim
