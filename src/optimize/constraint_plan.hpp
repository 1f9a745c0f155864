// How targets become smooth constraints and residuals for the optimizer.
//
// Each entry reads one source value (a target's statistic, or its metric at one sweep position,
// relative to ride height for max_abs_change) and turns it into c = (sign * source - bound) /
// scale: an equality c = 0, or an inequality c <= 0 tightened by a margin so that the result
// still meets the target when re-analysed.
#pragma once

#include <cmath>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/objective.hpp"

namespace slasim::optimizer {

struct PlanEntry {
  int target = 0;
  int position = -1;          // index into TargetValues::curves[target], or -1 for the statistic
  bool relative_to_ride = false;
  double sign = 1.0;
  double bound = 0.0;
  double scale = 1.0;
  bool equality = false;
  double weight = 1.0;
};

struct ConstraintPlan {
  std::vector<PlanEntry> entries;
  int equalities = 0;
  int inequalities = 0;
};

// The margin by which inequality targets are tightened: a target's tolerance when it gives
// one, else 10 % of the bound (at least 1e-3).
double inequalityMargin(const Target& t, double bound);

// The scale on which shortfalls of different targets are added up: a value target's
// tolerance, an inequality's margin.
double shortfallScale(const Target& t);

ConstraintPlan makePlan(const Problem& problem);

template <typename T>
T planValue(const PlanEntry& e, const TargetValues<T>& v) {
  T source = e.position < 0 ? v.statistics[e.target] : v.curves[e.target][e.position];
  if (e.relative_to_ride) source = source - v.rides[e.target];
  return (constant<T>(e.sign) * source - constant<T>(e.bound)) / constant<T>(e.scale);
}

// Writes the equalities first, then the inequalities, as the plan orders them.
template <typename T>
void constraintValues(const ConstraintPlan& plan, const TargetValues<T>& v, T* equalities, T* inequalities) {
  int ie = 0, ii = 0;
  for (const PlanEntry& e : plan.entries) {
    const T c = planValue(e, v);
    if (e.equality) equalities[ie++] = c; else inequalities[ii++] = c;
  }
}

// Least-squares residuals: equalities as they are, inequalities as hinges, each times
// sqrt(weight).
template <typename T>
void residualValues(const ConstraintPlan& plan, const TargetValues<T>& v, T* residuals) {
  for (std::size_t i = 0; i < plan.entries.size(); ++i) {
    const PlanEntry& e = plan.entries[i];
    const T c = planValue(e, v);
    const T r = (e.equality || value(c) > 0.0) ? c : constant<T>(0);
    residuals[i] = r * constant<T>(std::sqrt(e.weight));
  }
}

}  // namespace slasim::optimizer
