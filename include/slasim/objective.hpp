// The objective evaluator: what a problem's targets see of the design at a variable vector x,
// for any scalar T. With T = ceres::Jet the values carry exact derivatives with respect to x:
// each motion's sweep is solved in double, then each needed position is lifted to T by one
// Newton step on the motion's constraints (liftInputs), and gains come from nested Jets
// (exactGains).
#pragma once

#include <array>
#include <type_traits>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/gains.hpp"
#include "slasim/load_targets.hpp"
#include "slasim/packaging.hpp"
#include "slasim/sweep.hpp"
#include "slasim/targets.hpp"

namespace slasim {

enum class Feasibility {
  Ok,
  Degenerate,       // the moved hard points fail checkLinkage()
  CannotAssemble,   // the linkage binds somewhere in a motion
  MetricUndefined,  // a targeted metric has no finite value (an FVSA length at infinity, say)
};
inline constexpr int kFeasibilityCount = 4;

template <typename T>
struct TargetValues {
  std::vector<T> statistics;            // per target: its statistic's true value
  std::vector<T> rides;                 // per target: the metric at the ride position
  std::vector<std::vector<T>> curves;   // per extreme target: the metric at each position in its window
  std::vector<std::vector<T>> constraints;  // per constraint: its rows g (<= 0 holds; on_plane: = 0)
};

// The `wanted` metrics at a solved double position, lifted to T (its inputs by one Newton
// step). Also returns the lifted inputs (for gains at the ride position) and, in `s` (the
// lift's workspace, liftInputs), the lifted state.
template <typename T>
bool liftedMetrics(const Sweep& sweep, const Corner<T>& corner, const SweepPosition& p, const MetricSet& wanted, Metrics<T>& m,
                   std::array<T, 2>& inputs, AxleState<T>& s) {
  const T q = constant<T>(p.at);
  return withMotionSystem(sweep.motion, [&](auto tag) {
    using Tag = decltype(tag);
    if (!liftInputs<Tag::template System>(corner, sweep.params, p.x.data(), p.jacobian.data(), p.at, inputs.data(), s))
      return false;
    m = typename Tag::template System<T>{corner, sweep.params}.metrics(s, q, wanted);
    return true;
  });
}

// Evaluates every target of `problem` at x (problem.variables.size() values).
template <typename T>
Feasibility evaluateTargets(const Problem& problem, const T* x, TargetValues<T>& out) {
  const Design& d = problem.design;
  const HardPoints<T> hp = applyVariables(d.hardpoints.template valuesAs<T>(), problem.variables, x);
  const HardPoints<double> hd = hp.template valuesAs<double>();
  if (checkLinkage(hd, d.layout)) return Feasibility::Degenerate;
  const Corner<double> corner = makeCorner(hd, d.layout);
  std::optional<Corner<T>> corner_t;
  if constexpr (!std::is_same_v<T, double>) corner_t = makeCorner(hp, d.layout);

  // Per motion: its sweep, the metrics at each position (only the ride position when no
  // target needs the curve) and the gains when a target needs them.
  struct MotionValues {
    bool used = false, need_curve = false, need_gain = false, need_states = false;
    // The metrics its targets read at ride height, at the other positions of their curves, and
    // those whose gains they read: under Jets only these are worked out.
    MetricSet at_ride = MetricSet::none(), on_curve = MetricSet::none(), gained = MetricSet::none();
    Sweep sweep;
    std::vector<Metrics<T>> metrics;   // every position's with need_curve, else the ride's alone
    std::vector<AxleState<T>> states;  // lifted, for the joint angles (T != double)
    Metrics<T> gains;
    // Where position k's metrics are kept. A Metrics of Jet<double, 30> is some 15 kB: keeping
    // all 51 when only the ride's is read cost more than the derivatives themselves.
    std::size_t slot(std::size_t k) const { return need_curve ? k : 0; }
    const Metrics<T>& ride() const { return metrics[slot(sweep.ride_index)]; }
  };
  std::array<MotionValues, kMotionCount> motions;
  for (const Target& t : problem.targets) {
    MotionValues& mv = motions[static_cast<int>(sweptMotion(t))];
    mv.used = true;
    if (t.loads) {  // the loads of a case at every position of its sweep, solved at each lifted pose
      mv.need_curve = mv.need_states = true;
      continue;
    }
    mv.need_curve = mv.need_curve || (t.statistic != Statistic::Static && t.statistic != Statistic::Gain);
    mv.need_gain = mv.need_gain || t.statistic == Statistic::Gain;
    mv.at_ride.add(t.metric);  // every target reports its metric's value at ride height too
    if (t.statistic == Statistic::Gain) mv.gained.add(t.metric);
    else if (t.statistic != Statistic::Static) mv.on_curve.add(t.metric);
  }
  // Joint articulation is checked over the heave sweep, and the steer sweep where the design steers.
  for (const Constraint& k : problem.constraints)
    if (k.type == ConstraintType::JointAngle)
      for (Motion m : {Motion::Heave, Motion::Steer}) {
        if (!hasMotion(m, d)) continue;
        MotionValues& mv = motions[static_cast<int>(m)];
        mv.used = mv.need_curve = mv.need_states = true;
      }
  for (int i = 0; i < kMotionCount; ++i) {
    MotionValues& mv = motions[i];
    if (!mv.used) continue;
    mv.sweep = sweepOf(static_cast<Motion>(i), corner, d);
    if (!mv.sweep.complete() || mv.sweep.positions.empty()) return Feasibility::CannotAssemble;
    const std::size_t n = mv.sweep.positions.size(), ride = mv.sweep.ride_index;
    mv.metrics.resize(mv.need_curve ? n : 1);
    if constexpr (std::is_same_v<T, double>) {
      for (std::size_t k = 0; k < n; ++k)
        if (mv.need_curve || k == ride) mv.metrics[mv.slot(k)] = mv.sweep.positions[k].metrics;
      if (mv.need_gain) mv.gains = rideGains(mv.sweep.motion, corner, mv.sweep.params, mv.sweep.ride().x.data(), mv.gained);
    } else {
      std::array<T, 2> inputs, ride_inputs;
      if (mv.need_states) mv.states.resize(n);
      AxleState<T> scratch;  // one workspace for every position whose state is not kept
      for (std::size_t k = 0; k < n; ++k) {
        if (!mv.need_curve && k != ride) continue;
        if (!liftedMetrics(mv.sweep, *corner_t, mv.sweep.positions[k], k == ride ? mv.at_ride : mv.on_curve, mv.metrics[mv.slot(k)], inputs,
                           mv.need_states ? mv.states[k] : scratch))
          return Feasibility::CannotAssemble;
        if (k == ride) ride_inputs = inputs;
      }
      if (mv.need_gain) mv.gains = rideGains(mv.sweep.motion, *corner_t, mv.sweep.params, ride_inputs.data(), mv.gained);
    }
  }

  out.statistics.clear();
  out.rides.clear();
  out.curves.assign(problem.targets.size(), {});
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const Target& t = problem.targets[j];
    const MotionValues& mv = motions[static_cast<int>(sweptMotion(t))];
    if (t.loads) {
      std::vector<CurveSample<T>> samples;
      std::optional<T> ride;
      const Motion motion = sweptMotion(t);
      const bool right = loadsOnRightWheel(d, motion);
      for (std::size_t k = 0; k < mv.sweep.positions.size(); ++k) {
        T v = constant<T>(0);
        LoadSample sample;
        const double at = mv.sweep.positions[k].at;
        if constexpr (std::is_same_v<T, double>)
          sample = loadTargetValue(d, corner, cornerUnderLoad(corner, motion, mv.sweep.positions[k].state, at, right), *t.loads, v);
        else sample = loadTargetValue(d, *corner_t, cornerUnderLoad(*corner_t, motion, mv.states[k], at, right), *t.loads, v);
        if (sample == LoadSample::NoEquilibrium) return Feasibility::MetricUndefined;
        if (sample != LoadSample::Defined) continue;
        samples.push_back({mv.sweep.positions[k].at, v, true});
        if (k == mv.sweep.ride_index) ride = v;
      }
      const std::optional<T> s = loadStatistic(t, samples, ride);
      if (!s) return Feasibility::MetricUndefined;
      out.statistics.push_back(*s);
      out.rides.push_back(ride ? *ride : *s);
      if (isExtreme(t.statistic))
        for (const CurveSample<T>& sample : samples)
          if (!t.window || t.window->contains(sample.at)) out.curves[j].push_back(sample.value);
      continue;
    }
    const Metrics<T>& ride = mv.ride();
    const bool needs_ride = t.statistic == Statistic::Static || t.statistic == Statistic::MaxAbsChange;
    if ((needs_ride && !ride.has(t.metric)) || (t.statistic == Statistic::Gain && !mv.gains.has(t.metric)))
      return Feasibility::MetricUndefined;
    std::vector<CurveSample<T>> samples;
    if (t.statistic != Statistic::Static && t.statistic != Statistic::Gain) {
      samples.reserve(mv.metrics.size());
      for (std::size_t k = 0; k < mv.metrics.size(); ++k)
        samples.push_back({mv.sweep.positions[k].at, mv.metrics[k][t.metric], mv.metrics[k].has(t.metric)});
    }
    const std::optional<T> s = curveStatistic(t.statistic, samples, ride[t.metric], mv.gains[t.metric], t.window);
    if (!s) return Feasibility::MetricUndefined;
    out.statistics.push_back(*s);
    out.rides.push_back(ride[t.metric]);
    if (isExtreme(t.statistic))
      for (const CurveSample<T>& sample : samples)
        if (!t.window || t.window->contains(sample.at)) out.curves[j].push_back(sample.value);
  }

  // Packaging: ride-height rows from the hard points, joint rows at every heave (and steer) position.
  out.constraints.assign(problem.constraints.size(), {});
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    const Constraint& k = problem.constraints[i];
    if (k.type != ConstraintType::JointAngle) {
      if constexpr (std::is_same_v<T, double>) out.constraints[i] = rideConstraintRows(k, corner, hp, d.vehicle);
      else out.constraints[i] = rideConstraintRows(k, *corner_t, hp, d.vehicle);
      continue;
    }
    const HardPoint joint = k.points.front();
    const T limit = constant<T>(std::cos(k.value * kRadiansPerDegree));
    auto stateOf = [&](const MotionValues& mv, std::size_t at) -> const Pose<T>& {
      if constexpr (std::is_same_v<T, double>) return mv.sweep.positions[at].state.left;
      else return mv.states[at].left;
    };
    auto cornerOf = [&]() -> const Corner<T>& {
      if constexpr (std::is_same_v<T, double>) return corner;
      else return *corner_t;
    };
    const MotionValues& heave = motions[static_cast<int>(Motion::Heave)];
    const Vec3<T> ride = jointDirection(cornerOf(), stateOf(heave, heave.sweep.ride_index), joint);
    for (Motion m : {Motion::Heave, Motion::Steer}) {
      const MotionValues& mv = motions[static_cast<int>(m)];
      if (!mv.used) continue;
      for (std::size_t at = 0; at < mv.sweep.positions.size(); ++at)
        out.constraints[i].push_back(limit - jointCosine(cornerOf(), stateOf(mv, at), joint, ride));
    }
  }
  return Feasibility::Ok;
}

// The double evaluation is compiled once, in src/core/objective.cpp: the studies, the optimizer
// and the tests call it without each instantiating the kinematics (and the gains' Jets) again.
extern template Feasibility evaluateTargets(const Problem&, const double*, TargetValues<double>&);

}  // namespace slasim
