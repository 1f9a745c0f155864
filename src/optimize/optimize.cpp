#include "slasim/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "robust.hpp"
#include "search.hpp"

namespace slasim {

namespace {

using optimizer::Search;

// How good a candidate is, judged by re-analysis: more targets and constraints met, then
// smaller total shortfall, then (all met) smaller movement.
struct Verdict {
  int met = 0;
  double shortfall = INFINITY;
  double movement = INFINITY;
  bool betterThan(const Verdict& o) const {
    if (met != o.met) return met > o.met;
    if (std::abs(shortfall - o.shortfall) > 1e-12) return shortfall < o.shortfall;
    return movement < o.movement;
  }
};

Verdict verdictOf(const Problem& problem, const Search& search, const std::vector<double>& x) {
  const std::vector<double> s = reanalyseTargets(problem, x);
  Verdict v;
  v.shortfall = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const Target& t = problem.targets[j];
    if (t.met(s[j])) ++v.met;
    v.shortfall += std::isfinite(s[j]) ? t.shortfall(s[j]) / optimizer::shortfallScale(t) : 1e6;
  }
  const std::vector<double> margins = constraintMargins(problem, x);
  for (std::size_t i = 0; i < margins.size(); ++i) {
    const Constraint& k = problem.constraints[i];
    if (constraintMet(k, margins[i])) ++v.met;
    v.shortfall += std::isfinite(margins[i]) ? std::max(0.0, -margins[i]) / optimizer::constraintMargin(k, problem.design.units) : 1e6;
  }
  v.movement = search.movement(x.data());
  return v;
}

bool hasRobust(const Problem& p) {
  return std::any_of(p.targets.begin(), p.targets.end(), [](const Target& t) { return t.robust.has_value(); });
}

}  // namespace

OptimizeResult optimize(const Problem& problem, const OptimizeOptions& options) {
  Search search(problem, options);
  const std::vector<double> x0 = problem.start();
  const bool robust = hasRobust(problem);
  if (robust) optimizer::updateRobustShifts(problem, x0, search.plan());

  std::vector<double> best = x0;
  Verdict best_verdict = verdictOf(problem, search, x0);
  auto consider = [&](const std::vector<double>& x) {
    const Verdict v = verdictOf(problem, search, x);
    if (v.betterThan(best_verdict)) {
      best = x;
      best_verdict = v;
    }
    return x;
  };
  // A robust target's spread depends on the design: re-estimated at each local result.
  auto respread = [&](const std::vector<double>& at) {
    if (robust && optimizer::updateRobustShifts(problem, at, search.plan())) search.planChanged();
  };

  // Each stage runs unless a stop was asked for; the best candidate so far is kept either way.
  const std::vector<double> global = search.global();
  consider(global);
  if (options.mode == OptimizeMode::SmallestChange) {
    if (!search.stopped()) consider(search.smallestChange(x0));
    if (!search.stopped() && global != x0) consider(search.smallestChange(global));
    for (int round = 0; robust && round < 2 && !search.stopped(); ++round) {
      respread(best);
      consider(search.smallestChange(best));
    }
    if (!search.stopped()) consider(search.refine(best, 1e-3));
  } else {
    if (!search.stopped()) consider(search.refine(global, 1e-3));
    if (!search.stopped() && global != x0) consider(search.refine(x0, 1e-3));
  }

  OptimizeResult r;
  // Robust targets: the Monte Carlo of the result; while a quantile misses its band, tighten
  // that target's entries by the miss and search again from the result.
  r.robust.assign(problem.targets.size(), std::nullopt);
  auto check = [&](const std::vector<double>& x) {
    bool all = true;
    for (std::size_t j = 0; j < problem.targets.size(); ++j) {
      if (!problem.targets[j].robust) continue;
      r.robust[j] = optimizer::monteCarloCheck(problem, x, static_cast<int>(j), 10000, options.seed);
      all = all && r.robust[j]->met;
    }
    return all;
  };
  // The total Monte Carlo shortfall of the robust targets, scaled like target shortfalls.
  auto robustMiss = [&]() {
    double miss = 0.0;
    for (std::size_t j = 0; j < problem.targets.size(); ++j)
      if (r.robust[j]) miss += robustShortfall(problem.targets[j], *r.robust[j]) / optimizer::shortfallScale(problem.targets[j]);
    return miss;
  };
  if (robust && !search.stopped()) {
    bool ok = check(best);
    double miss = robustMiss();
    for (int round = 0; round < 4 && !ok && !search.stopped(); ++round) {
      for (std::size_t j = 0; j < problem.targets.size(); ++j) {
        if (!r.robust[j] || r.robust[j]->met) continue;
        const double by = robustShortfall(problem.targets[j], *r.robust[j]) + r.robust[j]->standard_error;
        for (optimizer::PlanEntry& e : search.plan().entries)
          if (e.target == static_cast<int>(j)) e.bound -= by * std::abs(e.sign);
      }
      search.planChanged();
      respread(best);
      // The tightened search's result replaces the best when it still meets what the best
      // meets by re-analysis and its Monte Carlo misses less.
      const std::vector<double> candidate = search.smallestChange(best);
      const std::vector<std::optional<RobustCheck>> kept = r.robust;
      const bool candidate_ok = check(candidate);
      const double candidate_miss = robustMiss();
      if (!verdictOf(problem, search, candidate).betterThan(best_verdict) && verdictOf(problem, search, candidate).met < best_verdict.met) {
        r.robust = kept;
        continue;
      }
      if (candidate_miss < miss) {
        best = candidate;
        best_verdict = verdictOf(problem, search, candidate);
        miss = candidate_miss;
        ok = candidate_ok;
      } else {
        r.robust = kept;
      }
    }
  }

  r.x = best;
  r.start_statistics = reanalyseTargets(problem, x0);
  r.result_statistics = reanalyseTargets(problem, best, &r.result_assembles);
  r.all_met = true;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    r.start_met.push_back(problem.targets[j].met(r.start_statistics[j]));
    const bool met = problem.targets[j].met(r.result_statistics[j]) && (!r.robust[j] || r.robust[j]->met);
    r.met.push_back(met);
    r.all_met = r.all_met && met;
  }
  r.start_margins = constraintMargins(problem, x0);
  r.result_margins = constraintMargins(problem, best);
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    r.constraint_met.push_back(constraintMet(problem.constraints[i], r.result_margins[i]));
    r.all_met = r.all_met && r.constraint_met.back();
  }
  r.movement = std::sqrt(search.movement(best.data()));
  // Every moved point counts, by how far it moved: a linked variable moves each of its points,
  // and a coordinate in a group and alone moves by both.
  const HardPoints<double> moved = problem.hardpointsAt(best);
  double length = 0.0;
  for (int i = 0; i < kHardPointCount; ++i) {
    const Vec3<double> change = moved.points[i] - problem.design.hardpoints.points[i];
    length += dot(change, change);
  }
  r.movement_length = std::sqrt(length);
  r.evaluations = search.evaluations();
  r.seconds = search.seconds();
  r.stages = search.stages();
  r.cancelled = search.stopped();
  return r;
}

bool OptimizeOptions::isValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (max_evaluations < 1) return fail(fmt::format("the evaluation budget must be at least 1, not {}", max_evaluations));
  return true;
}

}  // namespace slasim
