// The steer metrics: each wheel's steer angle, Ackermann, steering-wheel angle and ratio, at
// one rack position with both contact points on the ride-height ground.
//
// The right wheel at rack r is the mirror of the left corner at rack -r, so both wheels are
// poses of the one (left) corner model; toe keeps its ISO meaning for each side.
#pragma once

#include <optional>

#include "slasim/metrics.hpp"

namespace slasim {

// What the steer metrics need besides the two poses: fixed for a design.
// (The track, 2 C_x at ride height, and the static toe, from which steer angles are counted,
// come from the corner itself, so that their derivatives follow the hard points.)
struct SteerGeometry {
  double wheelbase = 0.0;
  std::optional<double> c_factor;  // rack travel per pinion revolution
  double wheel_sign = 1.0;  // +1 when a positive rack turns the wheels left, else -1
  bool report_right = false;  // corner metrics of the right corner (a right-hand design)
};

// How a corner moves along the rack with its wheel travel held: d angle / d rack (the
// lower-arm angle follows) and d toe / d rack (deg per length). `by_angle` are the pose's rates
// for a unit lower-arm angle (armRates), `travel_slope` = travelRate of those.
template <typename T>
struct RackRate {
  T angle;
  T toe;
};

template <typename T>
RackRate<T> rackRate(const Corner<T>& c, const Pose<T>& pose, const PoseRates<T>& by_angle, const T& travel_slope) {
  const PoseRates<T> by_rack = rackRates(c, pose);
  RackRate<T> r;
  r.angle = -travelRate(c, pose, by_rack) / travel_slope;
  const Vec3<T> omega = by_rack.omega + by_angle.omega * r.angle;
  const Vec3<T>& s = pose.spin_axis;
  const Vec3<T> s_rate = cross(omega, s);
  r.toe = detail::degrees((s.x * s_rate.z - s.z * s_rate.x) / (s.x * s.x + s.z * s.z));
  return r;
}

template <typename T>
T toeRackRate(const Corner<T>& c, const Pose<T>& pose, const PoseRates<T>& by_angle) {
  return rackRate(c, pose, by_angle, travelRate(c, pose, by_angle)).toe;
}

// The rates a steer position's metrics need of each wheel's pose.
template <typename T>
struct SteerRates {
  PoseRates<T> left, right;  // for a unit lower-arm angle (armRates)
  T toe_left, toe_right;     // toeRackRate
};

// (None of them, zeros, when no `wanted` metric reads them.)
template <typename T>
SteerRates<T> steerRates(const Corner<T>& c, const Pose<T>& left, const Pose<T>& right, const MetricSet& wanted = {}) {
  SteerRates<T> r{};
  if (!needsRates(wanted) && !wanted.has(Metric::SteeringRatio)) return r;
  r.left = armRates(c, left);
  r.right = armRates(c, right);
  r.toe_left = toeRackRate(c, left, r.left);
  r.toe_right = toeRackRate(c, right, r.right);
  return r;
}

// Every steer metric at rack `rack` (the `wanted` ones): `left` is the left corner at rack r,
// `right` the left corner model at rack -r (the right wheel, mirrored), both at zero wheel travel.
template <typename T>
void steerMetricsInto(const Corner<T>& c, const Vehicle& vehicle, const SteerGeometry& g, const Pose<T>& left,
                      const Pose<T>& right, const T& rack, const SteerRates<T>& rates, Metrics<T>& m, const MetricSet& wanted = {}) {
  using std::atan;
  using std::tan;
  using detail::degrees;
  MetricSet corner = wanted;
  corner.add(Metric::Toe);  // the steer angles start from it
  if (g.report_right) cornerMetricsInto(c, vehicle, right, rates.right, m, corner);
  else cornerMetricsInto(c, vehicle, left, rates.left, m, corner);
  const T toe0 = detail::toeOf(c.ride_spin_axis);
  const T track_per_wheelbase = constant<T>(2.0 / g.wheelbase) * c.ride_contact.x;
  // The reported corner's toe is already in m.
  const T toe_left = g.report_right ? detail::toeOf(left.spin_axis) : m[Metric::Toe];
  const T toe_right = g.report_right ? m[Metric::Toe] : detail::toeOf(right.spin_axis);
  const T steer_left = -(toe_left - toe0);  // toe-out on the left = turning left
  const T steer_right = toe_right - toe0;
  const T mean = (steer_left + steer_right) * constant<T>(0.5);
  m.set(Metric::SteerLeft, steer_left);
  m.set(Metric::SteerRight, steer_right);
  m.set(Metric::MeanSteer, mean);
  if (value(rack) != 0.0 && value(mean) != 0.0 && wanted.hasAny({Metric::Ackermann, Metric::AckermannError})) {
    // Ideal Ackermann with the turning centre on the rear-axle line: cot(outer) = cot(inner) + t / L.
    const double sign = value(mean) > 0.0 ? 1.0 : -1.0;
    const T inner = constant<T>(sign) * (sign > 0.0 ? steer_left : steer_right);
    const T outer = constant<T>(sign) * (sign > 0.0 ? steer_right : steer_left);
    const T tan_inner = tan(inner * constant<T>(kRadiansPerDegree));
    const T ideal = degrees(atan(tan_inner / (constant<T>(1) + tan_inner * track_per_wheelbase)));
    m.set(Metric::Ackermann, constant<T>(100) * (inner - outer) / (inner - ideal));
    m.set(Metric::AckermannError, outer - ideal);
  }
  if (g.c_factor) {
    const T per_length = constant<T>(g.wheel_sign * 360.0 / *g.c_factor);  // deg of steering wheel per length of rack
    m.set(Metric::SteeringWheelAngle, per_length * rack);
    // d(wheel angle)/d(mean steer) = (360 / c) / (d mean / d rack); the right wheel's rack is -r.
    const T mean_rate = (rates.toe_left + rates.toe_right) * constant<T>(-0.5);
    m.set(Metric::SteeringRatio, per_length / mean_rate);
  }
}

template <typename T>
Metrics<T> steerMetrics(const Corner<T>& c, const Vehicle& vehicle, const SteerGeometry& g, const Pose<T>& left,
                        const Pose<T>& right, const T& rack, const SteerRates<T>& rates, const MetricSet& wanted = {}) {
  Metrics<T> m;
  steerMetricsInto(c, vehicle, g, left, right, rack, rates, m, wanted);
  return m;
}

}  // namespace slasim
