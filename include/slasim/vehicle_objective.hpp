// An axle's contribution to the car at a variable vector x, for any scalar: the statistics the
// vehicle values read (wheel rate, kinematic roll-centre height and the anti values at ride
// height, the roll gains of the wheel's travel and the bar's twist) through the objective
// evaluator, and the ride contact point's x. With Jets, the vehicle values' exact derivatives.
#pragma once

#include <vector>

#include "slasim/objective.hpp"
#include "slasim/vehicle_analysis.hpp"

namespace slasim {

// The targets whose statistics an axle's AxleRide is read from (their values are unused), in
// the order axleRideAt() reads them.
inline std::vector<Target> axleRideTargets(const Design& d) {
  auto target = [](Motion motion, Metric m, Statistic s) {
    Target t;
    t.motion = motion;
    t.metric = m;
    t.statistic = s;
    t.value = 0.0;
    return t;
  };
  std::vector<Target> out = {target(Motion::Heave, Metric::WheelRate, Statistic::Static),
                             target(Motion::Heave, Metric::KinematicRollCenterHeight, Statistic::Static),
                             target(Motion::Roll, Metric::TravelLeft, Statistic::Gain)};
  if (d.layout.actuation.bar) out.push_back(target(Motion::Roll, Metric::BarTwist, Statistic::Gain));
  for (Metric m : {Metric::AntiDive, Metric::AntiSquat, Metric::AntiLift})
    if (applies(m, d)) out.push_back(target(Motion::Heave, m, Statistic::Static));
  return out;
}

// A problem of the axle's design with `variables` and the axle's ride targets.
inline Problem axleRideProblem(const Design& d, std::vector<Variable> variables) {
  Problem p;
  p.design = d;
  p.variables = std::move(variables);
  p.targets = axleRideTargets(d);
  return p;
}

// The axle's AxleRide at x (problem from axleRideProblem).
template <typename T>
Feasibility axleRideAt(const Problem& problem, const T* x, AxleRide<T>& out) {
  const Design& d = problem.design;
  TargetValues<T> values;
  const Feasibility f = evaluateTargets(problem, x, values);
  if (f != Feasibility::Ok) return f;
  std::size_t k = 0;
  out.wheel_rate = values.statistics[k++];
  out.roll_center_height = values.statistics[k++];
  out.roll_travel = values.statistics[k++];
  out.bar_twist = d.layout.actuation.bar ? std::optional<T>(values.statistics[k++]) : std::nullopt;
  out.anti_dive = out.anti_squat = out.anti_lift = std::nullopt;
  if (applies(Metric::AntiDive, d)) out.anti_dive = values.statistics[k++];
  if (applies(Metric::AntiSquat, d)) out.anti_squat = values.statistics[k++];
  if (applies(Metric::AntiLift, d)) out.anti_lift = values.statistics[k++];
  const HardPoints<T> hp = applyVariables(d.hardpoints.template valuesAs<T>(), problem.variables, x);
  out.half_track = makeCorner(hp, d.layout).ride_contact.x;
  return Feasibility::Ok;
}

}  // namespace slasim
