#include "constraint_plan.hpp"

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

double constraintMargin(const Constraint& k, Units units) {
  if (k.type == ConstraintType::JointAngle) return 1e-5;
  return 1e-3 / millimetresPer(units) * 25.4;
}

ConstraintPlan makePlan(const Problem& problem, const std::vector<int>& skip) {
  ConstraintPlan plan;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    if (std::find(skip.begin(), skip.end(), static_cast<int>(j)) != skip.end()) continue;
    const Target& t = problem.targets[j];
    int in_window = 0;
    for (double h : motionValues(t.motion, problem.design)) in_window += (!t.window || t.window->contains(h)) ? 1 : 0;
    auto add = [&](PlanEntry e) {
      e.target = static_cast<int>(j);
      e.weight = t.weight;
      (e.equality ? plan.equalities : plan.inequalities)++;
      plan.entries.push_back(e);
    };
    // An entry on the statistic (position -1) or on the curve at one position.
    auto entry = [](int position, bool relative, double sign, double bound, double scale, bool equality) {
      PlanEntry e;
      e.position = position;
      e.relative_to_ride = relative;
      e.sign = sign;
      e.bound = bound;
      e.scale = scale;
      e.equality = equality;
      return e;
    };
    // An upper bound U on a maximum (max_abs_change, max) or a lower bound L on a minimum
    // holds when it holds at every position: one smooth constraint per position.
    auto perPosition = [&](double limit, bool upper) {
      const double margin = inequalityMargin(t, limit);
      for (int k = 0; k < in_window; ++k) {
        if (t.statistic == Statistic::MaxAbsChange) {
          for (double sign : {1.0, -1.0}) add(entry(k, true, sign, limit - margin, margin, false));
        } else {
          add(entry(k, false, upper ? 1.0 : -1.0, upper ? limit - margin : -(limit + margin), margin, false));
        }
      }
    };
    auto onStatistic = [&](double limit, bool upper) {
      const double margin = inequalityMargin(t, limit);
      add(entry(-1, false, upper ? 1.0 : -1.0, upper ? limit - margin : -(limit + margin), margin, false));
    };
    const bool extreme = isExtreme(t.statistic);
    // Which side of an extreme statistic is "every position": the top of max/max_abs_change,
    // the bottom of min.
    const bool upper_is_per_position = t.statistic != Statistic::Min;
    if (t.value && t.robust) {
      // A robust value target is a band: both quantiles inside value +- tolerance, each side
      // tightened by its own spread (set between stages).
      const double m = 0.1 * t.tolerance;
      add(entry(-1, false, 1.0, *t.value + t.tolerance - m, m, false));
      add(entry(-1, false, -1.0, -(*t.value - t.tolerance + m), m, false));
      continue;
    }
    if (t.value) {
      const double tol = t.tolerance;
      if (!extreme) {
        add(entry(-1, false, 1.0, *t.value, tol, true));
      } else {
        // value +- tol on an extreme: its per-position side within half the band, its other
        // side on the (non-smooth) statistic itself.
        const double hi = *t.value + tol, lo = *t.value - tol;
        const double m = 0.5 * tol;
        if (upper_is_per_position) {
          for (int k = 0; k < in_window; ++k) {
            if (t.statistic == Statistic::MaxAbsChange)
              for (double sign : {1.0, -1.0}) add(entry(k, true, sign, hi - m, m, false));
            else
              add(entry(k, false, 1.0, hi - m, m, false));
          }
          add(entry(-1, false, -1.0, -(lo + m), m, false));
        } else {
          for (int k = 0; k < in_window; ++k) add(entry(k, false, -1.0, -(lo + m), m, false));
          add(entry(-1, false, 1.0, hi - m, m, false));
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
  // Packaging: each row g <= -margin (on_plane rows g = 0).
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    const Constraint& k = problem.constraints[i];
    const double margin = constraintMargin(k, problem.design.units);
    const int rows = k.type == ConstraintType::JointAngle ? 0 : static_cast<int>(k.type == ConstraintType::InsideWheel ||
                                                                                        k.type == ConstraintType::OnPlane
                                                                                    ? k.points.size()
                                                                                    : 1);
    int count = rows;
    if (k.type == ConstraintType::JointAngle)
      for (Motion m : {Motion::Heave, Motion::Steer})
        if (hasMotion(m, problem.design)) count += static_cast<int>(motionValues(m, problem.design).size());
    for (int r = 0; r < count; ++r) {
      PlanEntry e;
      e.constraint = static_cast<int>(i);
      e.position = r;
      e.equality = k.type == ConstraintType::OnPlane;
      e.bound = e.equality ? 0.0 : -margin;
      e.scale = margin;
      (e.equality ? plan.equalities : plan.inequalities)++;
      plan.entries.push_back(e);
    }
  }
  // Equalities first, then inequalities, in a stable order.
  std::stable_partition(plan.entries.begin(), plan.entries.end(), [](const PlanEntry& e) { return e.equality; });
  return plan;
}

}  // namespace slasim::optimizer
