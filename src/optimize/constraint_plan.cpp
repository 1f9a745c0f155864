#include "optimize/constraint_plan.hpp"

#include <algorithm>

namespace slasim::optimizer {

double inequalityMargin(const Target& t, double bound) {
  if (t.tolerance > 0.0) return t.tolerance;
  return std::max(0.1 * std::abs(bound), 1e-3);
}

double shortfallScale(const Target& t) {
  if (t.value) return t.tolerance;
  return inequalityMargin(t, t.max ? *t.max : t.min.value_or(0.0));
}

ConstraintPlan makePlan(const Problem& problem) {
  ConstraintPlan plan;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const Target& t = problem.targets[j];
    int in_window = 0;
    for (double h : motionValues(t.motion, problem.design)) in_window += (!t.window || t.window->contains(h)) ? 1 : 0;
    auto add = [&](PlanEntry e) {
      e.target = static_cast<int>(j);
      e.weight = t.weight;
      (e.equality ? plan.equalities : plan.inequalities)++;
      plan.entries.push_back(e);
    };
    // An upper bound U on a maximum (max_abs_change, max) or a lower bound L on a minimum
    // holds when it holds at every position: one smooth constraint per position.
    auto perPosition = [&](double limit, bool upper) {
      const double margin = inequalityMargin(t, limit);
      for (int k = 0; k < in_window; ++k) {
        if (t.statistic == Statistic::MaxAbsChange) {
          for (double sign : {1.0, -1.0}) add({0, k, true, sign, limit - margin, margin, false});
        } else {
          add({0, k, false, upper ? 1.0 : -1.0, upper ? limit - margin : -(limit + margin), margin, false});
        }
      }
    };
    auto onStatistic = [&](double limit, bool upper) {
      const double margin = inequalityMargin(t, limit);
      add({0, -1, false, upper ? 1.0 : -1.0, upper ? limit - margin : -(limit + margin), margin, false});
    };
    const bool extreme = isExtreme(t.statistic);
    // Which side of an extreme statistic is "every position": the top of max/max_abs_change,
    // the bottom of min.
    const bool upper_is_per_position = t.statistic != Statistic::Min;
    if (t.value) {
      const double tol = t.tolerance;
      if (!extreme) {
        add({0, -1, false, 1.0, *t.value, tol, true});
      } else {
        // value +- tol on an extreme: its per-position side within half the band, its other
        // side on the (non-smooth) statistic itself.
        const double hi = *t.value + tol, lo = *t.value - tol;
        const double m = 0.5 * tol;
        if (upper_is_per_position) {
          for (int k = 0; k < in_window; ++k) {
            if (t.statistic == Statistic::MaxAbsChange)
              for (double sign : {1.0, -1.0}) add({0, k, true, sign, hi - m, m, false});
            else
              add({0, k, false, 1.0, hi - m, m, false});
          }
          add({0, -1, false, -1.0, -(lo + m), m, false});
        } else {
          for (int k = 0; k < in_window; ++k) add({0, k, false, -1.0, -(lo + m), m, false});
          add({0, -1, false, 1.0, hi - m, m, false});
        }
      }
      continue;
    }
    if (t.max) {
      if (extreme && upper_is_per_position) perPosition(*t.max, true); else onStatistic(*t.max, true);
    }
    if (t.min) {
      if (extreme && !upper_is_per_position) perPosition(*t.min, false); else onStatistic(*t.min, false);
    }
  }
  // Equalities first, then inequalities, in a stable order.
  std::stable_partition(plan.entries.begin(), plan.entries.end(), [](const PlanEntry& e) { return e.equality; });
  return plan;
}

}  // namespace slasim::optimizer
