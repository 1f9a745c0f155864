#include "slasim/vehicle_analysis.hpp"

namespace slasim {

std::optional<AxleRideProblem> axleRide(const Design& d, const Analysis& a, AxleRide<double>& out) {
  const Axle axle = d.vehicle.axle;
  const Metrics<double>& ride = a.ride();
  const MotionResult* roll = a.result(Motion::Roll);
  if (!ride.has(Metric::WheelRate)) return AxleRideProblem{axle, "wheel_rate at ride height"};
  if (!ride.has(Metric::KinematicRollCenterHeight)) return AxleRideProblem{axle, "kinematic_roll_center_height at ride height"};
  if (!roll || !roll->gains.has(Metric::TravelLeft)) return AxleRideProblem{axle, "the roll sweep's travel_left gain"};
  out.wheel_rate = ride[Metric::WheelRate];
  out.roll_travel = roll->gains[Metric::TravelLeft];
  out.bar_twist = roll->gains.has(Metric::BarTwist) ? std::optional<double>(roll->gains[Metric::BarTwist]) : std::nullopt;
  out.roll_center_height = ride[Metric::KinematicRollCenterHeight];
  out.half_track = a.corner.ride_contact.x;
  auto optional = [&](Metric m) { return ride.has(m) ? std::optional<double>(ride[m]) : std::nullopt; };
  out.anti_dive = optional(Metric::AntiDive);
  out.anti_squat = optional(Metric::AntiSquat);
  out.anti_lift = optional(Metric::AntiLift);
  return std::nullopt;
}

namespace {

// Solves one wheel at one step from `angle` (updated on success) into `out`.
Reach solveWheel(const VehicleDesign& v, const Corner<double>& corner, Wheel wheel, const BodyStep& step, double& angle,
                 WheelPosition& out) {
  const WheelGround ground = wheelGround(step, wheel, v.vehicle);
  Pose<double> pose;
  const Reach reach = solveOnGround(corner, ground, angle, pose);
  if (reach != Reach::Ok) return reach;
  out.angle = angle;
  out.travel = pose.travel;
  cornerMetricsInto(corner, v.axle(axleOf(wheel)).vehicle, pose, armRates(corner, pose), out.metrics);
  return Reach::Ok;
}

// Solves every wheel of `steps` in order into `out`, each from the wheel's angle at the step
// before (`angles`, updated); stops at the first step a wheel cannot reach.
std::optional<BodyLimit> solveSteps(const VehicleDesign& v, const Corner<double>& front, const Corner<double>& rear,
                                    const std::vector<BodyStep>& steps, const std::vector<double>& at, std::array<double, 4>& angles,
                                    std::vector<BodyPosition>& out) {
  for (std::size_t k = 0; k < steps.size(); ++k) {
    BodyPosition p;
    p.at = at[k];
    p.step = steps[k];
    for (Wheel w : kWheels) {
      const int i = static_cast<int>(w);
      const Reach reach = solveWheel(v, axleOf(w) == Axle::Front ? front : rear, w, steps[k], angles[i], p.wheels[i]);
      if (reach != Reach::Ok) return BodyLimit{steps[k], w, reach};
    }
    out.push_back(std::move(p));
  }
  return std::nullopt;
}

BodyStep stepOf(BodyMotionKind kind, double value) {
  BodyStep s;
  if (kind == BodyMotionKind::Heave) s.heave = value;
  else if (kind == BodyMotionKind::Pitch) s.pitch = value;
  else s.roll = value;
  return s;
}

}  // namespace

BodyMotionResult runBodySteps(const VehicleDesign& v, const Corner<double>& front, const Corner<double>& rear,
                              const std::vector<BodyStep>& steps, const std::vector<double>& at) {
  BodyMotionResult r;
  r.kind = BodyMotionKind::Schedule;
  std::array<double, 4> angles{};  // the design position's angle: ride height's, or close to it
  r.limit = solveSteps(v, front, rear, steps, at, angles, r.positions);
  return r;
}

BodyMotionResult runBodyMotion(const VehicleDesign& v, const Corner<double>& front, const Corner<double>& rear, BodyMotionKind kind,
                               double half, int steps) {
  BodyMotionResult r;
  r.kind = kind;
  r.name = std::string(name(kind));
  // Outward from ride height each way, every wheel from its neighbour's solution.
  std::vector<BodyStep> down, up;
  std::vector<double> at_down, at_up;
  for (int k = 0; k <= steps; ++k) {
    const double value = half * k / steps;
    up.push_back(stepOf(kind, value));
    at_up.push_back(value);
    if (k == 0) continue;
    down.push_back(stepOf(kind, -value));
    at_down.push_back(-value);
  }
  std::vector<BodyPosition> upward, downward;
  std::array<double, 4> angles{};
  const std::optional<BodyLimit> high = solveSteps(v, front, rear, up, at_up, angles, upward);
  std::optional<BodyLimit> low;
  if (!upward.empty()) {
    for (Wheel w : kWheels) angles[static_cast<int>(w)] = upward.front().wheels[static_cast<int>(w)].angle;
    low = solveSteps(v, front, rear, down, at_down, angles, downward);
  }
  r.limit = low ? low : high;
  r.positions.reserve(downward.size() + upward.size());
  for (auto it = downward.rbegin(); it != downward.rend(); ++it) r.positions.push_back(std::move(*it));
  for (BodyPosition& p : upward) r.positions.push_back(std::move(p));
  return r;
}

VehicleAnalysis analyzeVehicle(const VehicleDesign& v) {
  VehicleAnalysis out;
  out.front = analyze(v.front);
  out.rear = analyze(v.rear);
  AxleRide<double> front_ride, rear_ride;
  out.problem = axleRide(v.front, out.front, front_ride);
  if (!out.problem) out.problem = axleRide(v.rear, out.rear, rear_ride);
  if (!out.problem) out.values = vehicleValues(contribution(front_ride, v.front), contribution(rear_ride, v.rear), v.vehicle, v.units);
  const BodyMotionSettings& s = v.analysis;
  const Corner<double>& front = out.front.corner;
  const Corner<double>& rear = out.rear.corner;
  out.body[0] = runBodyMotion(v, front, rear, BodyMotionKind::Heave, s.heave, s.steps);
  out.body[1] = runBodyMotion(v, front, rear, BodyMotionKind::Pitch, s.pitch, s.steps);
  out.body[2] = runBodyMotion(v, front, rear, BodyMotionKind::Roll, s.roll, s.steps);
  for (const NamedMotion& m : s.motions) {
    std::vector<double> at;
    for (std::size_t k = 0; k < m.steps.size(); ++k) at.push_back(static_cast<double>(k));
    BodyMotionResult r = runBodySteps(v, front, rear, m.steps, at);
    r.name = m.name;
    out.motions.push_back(std::move(r));
  }
  return out;
}

}  // namespace slasim
