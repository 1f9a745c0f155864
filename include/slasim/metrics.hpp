// Metrics<T>: the values of the metric registry (metric_info.hpp) at one position of a motion,
// and the corner's own metrics at a pose, written once for any scalar type.
#pragma once

#include <array>
#include <cmath>

#include "slasim/metric_info.hpp"
#include "slasim/rates.hpp"
#include "slasim/vehicle.hpp"

namespace slasim {

template <typename T>
struct Metrics {
  std::array<T, kMetricCount> values{};
  // False where the metric does not apply or has no finite value (an FVSA length with the
  // front-view instant centre at infinity, say). Such values are null in every output.
  std::array<bool, kMetricCount> defined{};
  Homogeneous2<T> fvic;  // front view (x, y, w), in the plane z = C.z
  Homogeneous2<T> svic;  // side view (z, y, w), in the plane x = C.x

  const T& operator[](Metric m) const { return values[static_cast<int>(m)]; }
  bool has(Metric m) const { return defined[static_cast<int>(m)]; }
  void set(Metric m, const T& v, bool ok = true) {
    values[static_cast<int>(m)] = v;
    defined[static_cast<int>(m)] = ok && std::isfinite(value(v));
  }
  void unset(Metric m) { defined[static_cast<int>(m)] = false; }
};

namespace detail {

template <typename T>
T degrees(const T& radians) {
  return radians * constant<T>(kDegreesPerRadian);
}

// The front- or side-view trace of plane n.x = d on the plane {axis = at}, as a homogeneous
// 2D line in coordinates (first, second).
template <typename T>
Homogeneous2<T> trace(const Plane<T>& p, int first, int second, int axis, const T& at) {
  return {p.normal[first], p.normal[second], -(p.offset - p.normal[axis] * at)};
}

// True when the direction (a, b) is so close to a = 0 that b / a is not a finite number.
// Decided on plain values and squares: no square root, and no Jet arithmetic.
template <typename T>
bool nearlyZeroComponent(const T& a, const T& b) {
  const double x = value(a), y = value(b);
  return x * x <= kNearlyZeroSquared * (x * x + y * y);
}

// The knuckle's instant axis traced on the front-view plane z = at_z: the front-view instant
// centre, homogeneous (x, y, w).
template <typename T>
Homogeneous2<T> frontViewInstantCentre(const InstantAxis<T>& axis, const T& at_z) {
  return join(trace(axis.first, 0, 1, 2, at_z), trace(axis.second, 0, 1, 2, at_z));
}

// ... and on the side-view plane x = at_x: the side-view instant centre, homogeneous (z, y, w).
template <typename T>
Homogeneous2<T> sideViewInstantCentre(const InstantAxis<T>& axis, const T& at_x) {
  return join(trace(axis.first, 2, 1, 0, at_x), trace(axis.second, 2, 1, 0, at_x));
}

// atan2(y, x), as atan(y / x) where x > 0 (every angle here but in odd geometry): the same
// value to a rounding, at half the cost of the library's atan2.
template <typename T>
T angleOf(const T& y, const T& x) {
  using std::atan;
  using std::atan2;
  return value(x) > 0.0 ? atan(y / x) : atan2(y, x);
}

// The toe of a spin axis: the heading of the wheel plane's ground line, toe-in positive.
template <typename T>
T toeOf(const Vec3<T>& s) {
  return degrees(angleOf(s.z, s.x));
}

}  // namespace detail

// Whether a metric applies to this vehicle at all (anti-dive only on a braked front axle, ...);
// the needs of the spring linkage and steering are decided with the design (design.hpp).
inline bool appliesToVehicle(Needs needs, const Vehicle& v) {
  switch (needs) {
    case Needs::AntiDive: return v.axle == Axle::Front && v.brakes != Reaction::None;
    case Needs::AntiLift: return v.axle == Axle::Rear && v.brakes != Reaction::None;
    case Needs::AntiSquat: return v.axle == Axle::Rear && v.drive != Reaction::None;
    default: return true;
  }
}
inline bool appliesToVehicle(Metric m, const Vehicle& v) { return appliesToVehicle(info(m).needs, v); }

// Which metrics read the instant axis, and which the linkage's rates: a caller that wants none
// of them (a Jet evaluation of a few targets) skips working them out.
inline bool needsInstantAxis(const MetricSet& wanted) {
  return wanted.hasAny({Metric::FvsaLength, Metric::RollCenterHeight, Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat});
}
inline bool needsRates(const MetricSet& wanted) {
  return wanted.hasAny({Metric::KinematicRollCenterHeight, Metric::MotionRatio, Metric::WheelRate});
}

// What the metrics need of the linkage's motion at a pose (knuckle_state.hpp), from the pose's
// rates for a unit lower-arm angle with the rack held (armRates). The second derivatives are
// worked out only where the wheel rate needs them (a spring with a rate).
// `travel_rate`, when the caller has it (a travel solver's exact slope), is travelRate's.
template <typename T>
KnuckleRates<T> knuckleRates(const Corner<T>& c, const Pose<T>& pose, const PoseRates<T>& rates, const MetricSet& wanted = {},
                             const T* travel_rate = nullptr) {
  KnuckleRates<T> k;
  k.twist = rates;
  k.spring_rate = rates.spring_rate;
  // Only the spring's metrics read the travel's rates (the heave sweep's hottest path has none).
  const bool spring = c.actuation && wanted.hasAny({Metric::MotionRatio, Metric::WheelRate});
  k.travel_rate = !spring ? constant<T>(0) : travel_rate ? *travel_rate : travelRate(c, pose, rates);
  if (spring && c.actuation->layout.rate && wanted.has(Metric::WheelRate)) {
    const PoseAccelerations<T> acc = armAccelerations(c, pose, rates);
    k.second_order = true;
    k.travel_acceleration = acc.travel_acceleration;
    k.spring_acceleration = acc.spring_acceleration;
  }
  return k;
}

// The spring linkage's metrics at a state (the `wanted` ones): its length and travel, the rocker's
// angle, and from the rates the motion ratio and the wheel rate.
template <typename T>
void springMetricsInto(const Actuation<T>& a, const KnuckleState<T>& pose, const KnuckleRates<T>& rates, Metrics<T>& m,
                       const MetricSet& wanted) {
  using detail::degrees;
  const T spring_travel = a.spring_length - pose.spring_length;  // positive in compression
  m.set(Metric::SpringLength, pose.spring_length);
  m.set(Metric::SpringTravel, spring_travel);
  if (a.layout.kind == ActuationKind::Rocker && wanted.has(Metric::RockerAngle))
    m.set(Metric::RockerAngle, degrees(detail::angleOf(pose.rocker_sin, pose.rocker_cos)));
  if (!wanted.hasAny({Metric::MotionRatio, Metric::WheelRate})) return;
  // Spring per wheel: d spring_travel / d travel = -(d length / d angle) / (d travel / d angle).
  const T travel_rate = rates.travel_rate;
  const T ratio_now = -rates.spring_rate / travel_rate;
  m.set(Metric::MotionRatio, ratio_now);
  if (a.layout.rate && rates.second_order) {
    // Virtual work: wheel force = spring force x motion ratio; its derivative in travel
    // needs d motion_ratio / d travel, from the second derivatives.
    const T ratio_change = -(rates.spring_acceleration * travel_rate - rates.spring_rate * rates.travel_acceleration) /
                           (travel_rate * travel_rate * travel_rate);
    const T k = constant<T>(*a.layout.rate);
    const T force = constant<T>(a.layout.preload) + k * spring_travel;
    m.set(Metric::WheelRate, k * ratio_now * ratio_now + force * ratio_change);
  }
}

// The corner's metrics at a knuckle state (the heave metrics; at any rack): camber to
// anti-squat, the kinematic roll centre, and the spring linkage's metrics, from the state and
// its instant axis and its rates alone (any linkage). Writes into `m` (every other metric undefined), or returns them
// (cornerMetrics below). Only the `wanted` metrics are worked out; the instant axis is read only
// when needsInstantAxis(wanted), the rates only when needsRates(wanted).
template <typename T>
void cornerMetricsInto(const Corner<T>& c, const Vehicle& vehicle, const KnuckleState<T>& pose, const InstantAxis<T>& instant_axis,
                       const KnuckleRates<T>& rates, Metrics<T>& m, const MetricSet& wanted = {}) {
  using std::asin;
  using detail::degrees;
  using P = HardPoint;
  const Vec3<T>& p = pose.axis_lower;
  const Vec3<T>& q = pose.axis_upper;
  const Vec3<T>& w = pose.wheel_center;
  const Vec3<T>& cp = pose.contact;
  const Vec3<T>& s = pose.spin_axis;
  m.defined.fill(false);

  if (wanted.has(Metric::Camber)) m.set(Metric::Camber, degrees(-asin(s.y)));
  if (wanted.has(Metric::Toe)) m.set(Metric::Toe, detail::toeOf(s));
  const T rise = q.y - p.y;  // steering axis height; the parametric forms below divide by it
  if (wanted.has(Metric::Caster)) m.set(Metric::Caster, degrees(detail::angleOf(p.z - q.z, rise)));
  if (wanted.has(Metric::KingpinInclination)) m.set(Metric::KingpinInclination, degrees(detail::angleOf(p.x - q.x, rise)));
  if (wanted.hasAny({Metric::MechanicalTrail, Metric::ScrubRadius, Metric::SpindleLength, Metric::MechanicalTrailWheel,
                     Metric::ScrubRadiusWheel})) {
    const bool axis_not_level = !detail::nearlyZeroComponent(rise, c.steering_axis_length);
    const Vec3<T> axis = q - p;
    const Vec3<T> ground_hit = p + axis * ((cp.y - p.y) / rise);
    m.set(Metric::MechanicalTrail, ground_hit.z - cp.z, axis_not_level);
    m.set(Metric::ScrubRadius, cp.x - ground_hit.x, axis_not_level);
    m.set(Metric::SpindleLength, w.x - (p.x + axis.x * ((w.y - p.y) / rise)), axis_not_level);
    if (wanted.hasAny({Metric::MechanicalTrailWheel, Metric::ScrubRadiusWheel})) {
      // The same offset G - C (horizontal: G lies on the ground through C) in the tyre's axes on
      // the ground: its heading h = (-s_z, 0, s_x)/n, the wheel plane's line on the ground
      // pointing forward, and its lateral axis l = (s_x, 0, s_z)/n pointing outboard,
      // n = sqrt(s_x^2 + s_z^2). At zero toe h = z and l = x, and they are the two above.
      using std::sqrt;
      const T ground_spin = sqrt(s.x * s.x + s.z * s.z);
      const T ahead = ground_hit.z - cp.z, outboard = cp.x - ground_hit.x;
      m.set(Metric::MechanicalTrailWheel, (ahead * s.x + outboard * s.z) / ground_spin, axis_not_level);
      m.set(Metric::ScrubRadiusWheel, (outboard * s.x - ahead * s.z) / ground_spin, axis_not_level);
    }
  }
  // The wheel plane's trace in the front view (z = const) runs along (-s_y, s_x) upward: its
  // angle from vertical, top outboard positive; -asin(s_y) (camber) at zero toe.
  if (wanted.has(Metric::CamberFrontView)) m.set(Metric::CamberFrontView, degrees(detail::angleOf(-s.y, s.x)));
  m.set(Metric::TrackChange, constant<T>(2) * (cp.x - c.ride_contact.x));
  m.set(Metric::WheelbaseChange, w.z - c.design[P::WheelCenter].z);
  if (const auto* strut = std::get_if<MacPherson<T>>(&c.linkage)) {
    m.set(Metric::StrutLength, pose.strut_length);
    m.set(Metric::StrutTravel, strut->strut_length - pose.strut_length);
  }

  if (needsRates(wanted)) {
    // Kinematic roll centre: the knuckle's material point at C moves at v in heave; the
    // front-view line through C perpendicular to v crosses the centreline C.x v.x / v.y above C.
    const Vec3<T> v = rates.twist.velocityAt(pose, cp);
    const bool krc_defined = !detail::nearlyZeroComponent(v.y, v.x);
    m.set(Metric::KinematicRollCenterHeight, krc_defined ? cp.x * v.x / v.y : constant<T>(0), krc_defined);
  }
  if (c.actuation) springMetricsInto(*c.actuation, pose, rates, m, wanted);
  if (!needsInstantAxis(wanted)) return;

  // The instant axis's traces in the front view (plane z = C.z) and side view (plane x = C.x)
  // give the FVIC and SVIC as homogeneous points.
  m.fvic = detail::frontViewInstantCentre(instant_axis, cp.z);
  m.svic = detail::sideViewInstantCentre(instant_axis, cp.x);

  const bool fvic_finite = !isFarOrInfinite(m.fvic, kFarAway);
  m.set(Metric::FvsaLength, fvic_finite ? cp.x - m.fvic.x / m.fvic.w : constant<T>(0), fvic_finite);

  // Roll centre: the line from C toward the FVIC (toward its direction when at infinity)
  // crosses the centreline x = 0. Direction from the homogeneous difference, so no division
  // by w: (F - C w) is the direction up to a scale whose sign cancels in the ratio.
  const T dx = m.fvic.x - cp.x * m.fvic.w;
  const T dy = m.fvic.y - cp.y * m.fvic.w;
  const bool rc_defined = !detail::nearlyZeroComponent(dx, dy);
  m.set(Metric::RollCenterHeight, rc_defined ? -cp.x * dy / dx : constant<T>(0), rc_defined);

  // Anti-features: tan of the side-view angle from the reference point to the SVIC, positive
  // with the SVIC above the reference on the wheelbase side (behind a front wheel).
  const T toward_wheelbase = constant<T>(vehicle.axle == Axle::Front ? -1.0 : 1.0);
  auto tan_theta = [&](Reaction where, bool& ok) {
    const Vec3<T>& ref = where == Reaction::Inboard ? w : cp;
    const T dz = (m.svic.x - ref.z * m.svic.w) * toward_wheelbase;
    const T dyy = m.svic.y - ref.y * m.svic.w;
    ok = !detail::nearlyZeroComponent(dz, dyy);
    return ok ? dyy / dz : constant<T>(0);
  };
  const T ratio = constant<T>(vehicle.wheelbase / vehicle.cg_height);
  bool ok = false;
  if (appliesToVehicle(Needs::AntiDive, vehicle)) {
    const T t = tan_theta(vehicle.brakes, ok);
    m.set(Metric::AntiDive, t * constant<T>(vehicle.brake_bias_front) * ratio, ok);
  }
  if (appliesToVehicle(Needs::AntiLift, vehicle)) {
    const T t = tan_theta(vehicle.brakes, ok);
    m.set(Metric::AntiLift, t * constant<T>(100.0 - vehicle.brake_bias_front) * ratio, ok);
  }
  if (appliesToVehicle(Needs::AntiSquat, vehicle)) {
    const T t = tan_theta(vehicle.drive, ok);
    m.set(Metric::AntiSquat, t * constant<T>(100.0) * ratio, ok);
  }

}

// The same from a pose and its rates for a unit lower-arm angle (armRates); the instant axis is
// worked out here when a wanted metric reads it.
template <typename T>
void cornerMetricsInto(const Corner<T>& c, const Vehicle& vehicle, const Pose<T>& pose, const PoseRates<T>& rates, Metrics<T>& m,
                       const MetricSet& wanted = {}) {
  const InstantAxis<T> axis = needsInstantAxis(wanted) ? instantAxisOf(c, pose) : InstantAxis<T>{};
  cornerMetricsInto(c, vehicle, static_cast<const KnuckleState<T>&>(pose), axis, knuckleRates(c, pose, rates, wanted), m, wanted);
}

template <typename T>
Metrics<T> cornerMetrics(const Corner<T>& c, const Vehicle& vehicle, const Pose<T>& pose, const PoseRates<T>& rates,
                         const MetricSet& wanted = {}) {
  Metrics<T> m;
  cornerMetricsInto(c, vehicle, pose, rates, m, wanted);
  return m;
}

// ... with the rates worked out here where a wanted metric reads them.
template <typename T>
Metrics<T> cornerMetrics(const Corner<T>& c, const Vehicle& vehicle, const Pose<T>& pose, const MetricSet& wanted = {}) {
  return cornerMetrics(c, vehicle, pose, needsRates(wanted) ? armRates(c, pose) : PoseRates<T>{}, wanted);
}

}  // namespace slasim
