// The objective evaluator: what a problem's targets see of the design at a variable vector x,
// for any scalar T. With T = ceres::Jet the values carry exact derivatives with respect to x:
// the sweep is solved in double, then each needed pose is put at its exact travel by one
// Newton step in T, and gains come from nested Jets (gains.hpp).
#pragma once

#include <type_traits>
#include <vector>

#include "slasim/gains.hpp"
#include "slasim/sweep.hpp"
#include "slasim/targets.hpp"

namespace slasim {

enum class Feasibility {
  Ok,
  Degenerate,       // the moved hard points fail checkLinkage()
  CannotAssemble,   // the linkage binds somewhere in the travel
  MetricUndefined,  // a targeted metric has no finite value (an FVSA length at infinity, say)
};

// Whether a statistic is a maximum (or minimum) over sweep positions, which the optimizer
// handles as one constraint per position instead of the non-smooth extreme.
constexpr bool isExtreme(Statistic s) {
  return s == Statistic::MaxAbsChange || s == Statistic::Min || s == Statistic::Max;
}

template <typename T>
struct TargetValues {
  std::vector<T> statistics;            // per target: its statistic's true value
  std::vector<T> rides;                 // per target: the metric at ride height
  std::vector<std::vector<T>> curves;   // per extreme target: the metric at each position in its window
};

// Evaluates every target of `problem` at x (problem.variables.size() values).
template <typename T>
Feasibility evaluateTargets(const Problem& problem, const T* x, TargetValues<T>& out) {
  const Design& d = problem.design;
  const HardPoints<T> hp = applyVariables(d.hardpoints.template valuesAs<T>(), problem.variables, x);
  const HardPoints<double> hd = hp.template valuesAs<double>();
  if (checkLinkage(hd)) return Feasibility::Degenerate;
  const Corner<double> corner = makeCorner(hd);
  const Sweep sweep = runSweep(corner, d.vehicle, d.analysis.travel, d.analysis.steps);
  if (!sweep.complete()) return Feasibility::CannotAssemble;

  bool need_curve = false, need_gain = false;
  for (const Target& t : problem.targets) {
    need_curve = need_curve || (t.statistic != Statistic::Static && t.statistic != Statistic::Gain);
    need_gain = need_gain || t.statistic == Statistic::Gain;
  }

  // The metrics at every position (only ride height when no target needs the curve).
  const std::size_t n = sweep.positions.size();
  std::vector<Metrics<T>> metrics(n);
  Metrics<T> gains;
  if constexpr (std::is_same_v<T, double>) {
    for (std::size_t k = 0; k < n; ++k) metrics[k] = sweep.positions[k].metrics;
    if (need_gain) gains = rideHeightGains(hd, d.vehicle);
  } else {
    const Corner<T> corner_t = makeCorner(hp);
    const TravelSolver solver(corner);
    for (std::size_t k = 0; k < n; ++k) {
      if (!need_curve && k != sweep.ride_index) continue;
      const SweepPosition& p = sweep.positions[k];
      Pose<T> pose;
      if (k == sweep.ride_index) {
        if (poseAtAngle(corner_t, constant<T>(0), pose) != Assembly::Ok) return Feasibility::CannotAssemble;
      } else {
        const std::optional<double> slope = solver.exactSlope(p.solution.angle);
        if (!slope || poseAtTravel(corner_t, p.solution.angle, *slope, p.travel, pose) != Assembly::Ok)
          return Feasibility::CannotAssemble;
      }
      metrics[k] = computeMetrics(corner_t, d.vehicle, pose);
    }
    if (need_gain) gains = rideHeightGains(hp, d.vehicle);
  }

  const Metrics<T>& ride = metrics[sweep.ride_index];
  out.statistics.clear();
  out.rides.clear();
  out.curves.assign(problem.targets.size(), {});
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const Target& t = problem.targets[j];
    if (!ride.has(t.metric) || (t.statistic == Statistic::Gain && !gains.has(t.metric))) return Feasibility::MetricUndefined;
    std::vector<CurveSample<T>> samples;
    if (t.statistic != Statistic::Static && t.statistic != Statistic::Gain) {
      samples.reserve(n);
      for (std::size_t k = 0; k < n; ++k)
        samples.push_back({sweep.positions[k].travel, metrics[k][t.metric], metrics[k].has(t.metric)});
    }
    const std::optional<T> s = curveStatistic(t.statistic, samples, ride[t.metric], gains[t.metric], t.window);
    if (!s) return Feasibility::MetricUndefined;
    out.statistics.push_back(*s);
    out.rides.push_back(ride[t.metric]);
    if (isExtreme(t.statistic))
      for (const CurveSample<T>& sample : samples)
        if (!t.window || t.window->contains(sample.travel)) out.curves[j].push_back(sample.value);
  }
  return Feasibility::Ok;
}

}  // namespace slasim
