#include "slasim/vehicle_optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <nlopt.hpp>

#include "slasim/studies.hpp"

namespace slasim {

namespace {

// The scale a target's miss is measured in: its tolerance, or 1 % of its bound.
double scaleOf(const Target& goal) {
  if (goal.tolerance > 0.0) return goal.tolerance;
  const double bound = goal.value ? *goal.value : goal.min ? *goal.min : *goal.max;
  return std::max(1e-6, 0.01 * std::abs(bound));
}

struct Search {
  const VehicleProblem& problem;
  std::array<Problem, 2> axles;
  int evaluations = 0;

  // The targets' values at x, or false where the car cannot be evaluated.
  bool valuesAt(const double* x, std::vector<double>& out, Feasibility* why = nullptr) const {
    VehicleValues<double> v;
    const Feasibility f = evaluateVehicle(problem, axles, x, v);
    if (why) *why = f;
    if (f != Feasibility::Ok) return false;
    out.clear();
    for (const VehicleTarget& t : problem.targets) out.push_back(v[t.value]);
    return true;
  }

  double merit(const double* x) {
    ++evaluations;
    std::vector<double> values;
    if (!valuesAt(x, values)) return 1e12;  // a car that does not assemble: far worse than any miss
    double sum = 0.0;
    for (std::size_t j = 0; j < values.size(); ++j) {
      const Target& goal = problem.targets[j].goal;
      const double miss = goal.shortfall(values[j]) / scaleOf(goal);
      sum += goal.weight * miss * miss;
    }
    return sum;
  }
};

}  // namespace

VehicleOptimizeResult optimizeVehicle(const VehicleProblem& problem, const VehicleOptimizeOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  Search search{problem, {problem.axleProblem(0), problem.axleProblem(1)}};
  VehicleOptimizeResult r;
  r.start = problem.start();
  r.x = r.start;
  if (!search.valuesAt(r.start.data(), r.start_values, &r.feasibility)) {
    r.termination = std::string("the starting car cannot be evaluated: ") + std::string(describe(r.feasibility));
    return r;
  }
  std::vector<double> lower, upper;
  for (const std::vector<Variable>& vars : problem.variables)
    for (const Variable& v : vars) {
      lower.push_back(v.lower);
      upper.push_back(v.upper);
    }
  const unsigned n = static_cast<unsigned>(r.start.size());
  nlopt::opt opt(nlopt::LN_BOBYQA, n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(
      [](unsigned, const double* x, double*, void* data) { return static_cast<Search*>(data)->merit(x); }, &search);
  opt.set_stopval(0.0);  // every target inside its band
  opt.set_maxeval(options.max_evaluations);
  opt.set_xtol_rel(1e-10);
  std::vector<double> step;
  for (unsigned i = 0; i < n; ++i) step.push_back(0.1 * (upper[i] - lower[i]));
  opt.set_initial_step(step);
  double best = 0.0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = opt.optimize(r.x, best);
  } catch (const std::exception& e) {
    r.termination = std::string("NLopt stopped: ") + e.what();
  }
  search.valuesAt(r.x.data(), r.result_values);
  r.all_met = true;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    r.met.push_back(j < r.result_values.size() && problem.targets[j].goal.met(r.result_values[j]));
    r.all_met = r.all_met && r.met.back();
  }
  if (r.termination.empty())
    r.termination = r.all_met                          ? "every target met"
                    : result == nlopt::MAXEVAL_REACHED ? "used its budget of evaluations with targets unmet"
                                                       : "converged with targets unmet: no move within the bounds improves them further";
  r.evaluations = search.evaluations;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace slasim
