// How targets and packaging constraints become smooth constraints and residuals for the optimizer.
//
// Each entry reads one source value (a target's statistic, or its metric at one sweep position,
// relative to ride height for max_abs_change, or one row of a packaging constraint) and turns it
// into c = (sign * source + shift - bound) / scale: an equality c = 0, or an inequality c <= 0
// tightened by a margin so that the result still meets the target when re-analysed. `shift` is
// a robust target's spread (z sigma of the manufacturing tolerance), updated between stages.
#pragma once

#include <cmath>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/objective.hpp"

namespace slasim::optimizer {

struct PlanEntry {
  int target = -1;            // the target it comes from, or -1 for a constraint
  int constraint = -1;        // the constraint it comes from, or -1 for a target
  int position = -1;          // index into curves[target] or constraints[constraint], or -1 for the statistic
  bool relative_to_ride = false;
  double sign = 1.0;
  double bound = 0.0;
  double scale = 1.0;
  bool equality = false;
  double weight = 1.0;
  double shift = 0.0;         // a robust target's spread on this side (>= 0)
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

// The margin of packaging constraints' rows: 1e-3 in (in the design's unit) for lengths, 1e-5
// of the cosine for joint angles.
double constraintMargin(const Constraint& k, Units units);

// The plan of `problem`'s targets and constraints, leaving out the targets whose index is in
// `skip` (those a front traces).
ConstraintPlan makePlan(const Problem& problem, const std::vector<int>& skip = {});

template <typename T>
T planValue(const PlanEntry& e, const TargetValues<T>& v) {
  T source;
  if (e.constraint >= 0) {
    source = v.constraints[e.constraint][e.position];
  } else {
    source = e.position < 0 ? v.statistics[e.target] : v.curves[e.target][e.position];
    if (e.relative_to_ride) source = source - v.rides[e.target];
  }
  return (constant<T>(e.sign) * source + constant<T>(e.shift - e.bound)) / constant<T>(e.scale);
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
