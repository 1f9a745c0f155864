// Metrics<T>: every quantity of SPEC §4 at one pose, written once for any scalar type.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string_view>

#include "slasim/pose.hpp"
#include "slasim/vehicle.hpp"

namespace slasim {

enum class Metric {
  Camber,
  Toe,
  Caster,
  KingpinInclination,
  MechanicalTrail,
  ScrubRadius,
  SpindleLength,
  TrackChange,
  WheelbaseChange,
  FvsaLength,
  RollCenterHeight,
  AntiDive,
  AntiLift,
  AntiSquat,
};
inline constexpr int kMetricCount = 14;

enum class Quantity { Angle, Length, Percent };

struct MetricInfo {
  std::string_view name;   // as in files and on the command line
  std::string_view label;  // for people
  Quantity quantity;
};

inline constexpr std::array<MetricInfo, kMetricCount> kMetricInfo = {{
    {"camber", "camber", Quantity::Angle},
    {"toe", "toe", Quantity::Angle},
    {"caster", "caster", Quantity::Angle},
    {"kingpin_inclination", "kingpin inclination", Quantity::Angle},
    {"mechanical_trail", "mechanical trail", Quantity::Length},
    {"scrub_radius", "scrub radius", Quantity::Length},
    {"spindle_length", "spindle length", Quantity::Length},
    {"track_change", "track change", Quantity::Length},
    {"wheelbase_change", "wheelbase change", Quantity::Length},
    {"fvsa_length", "FVSA length", Quantity::Length},
    {"roll_center_height", "roll centre height", Quantity::Length},
    {"anti_dive", "anti-dive", Quantity::Percent},
    {"anti_lift", "anti-lift", Quantity::Percent},
    {"anti_squat", "anti-squat", Quantity::Percent},
}};

constexpr const MetricInfo& info(Metric m) { return kMetricInfo[static_cast<int>(m)]; }
std::optional<Metric> metricFromName(std::string_view name);

// Whether a metric applies to this vehicle at all (anti-dive only on a braked front axle, ...).
bool applies(Metric m, const Vehicle& v);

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
};

// A homogeneous point farther than this many length units is treated as at infinity; the
// metrics that stay finite in that limit (roll-centre height, anti-features) are computed from
// its direction and do not care.
inline constexpr double kFarAway = 1e9;

namespace detail {

template <typename T>
T degrees(const T& radians) {
  return radians * constant<T>(180.0 / M_PI);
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
  return x * x <= 1e-24 * (x * x + y * y);
}

}  // namespace detail

template <typename T>
Metrics<T> computeMetrics(const Corner<T>& c, const Vehicle& vehicle, const Pose<T>& pose) {
  using std::asin;
  using std::atan2;
  using detail::degrees;
  using P = HardPoint;
  const Vec3<T>& p = pose.lower_outer;
  const Vec3<T>& q = pose.upper_outer;
  const Vec3<T>& w = pose.wheel_center;
  const Vec3<T>& cp = pose.contact;
  const Vec3<T>& s = pose.spin_axis;
  Metrics<T> m;

  m.set(Metric::Camber, degrees(-asin(s.y)));
  m.set(Metric::Toe, degrees(atan2(s.z, s.x)));
  const T rise = q.y - p.y;  // steering axis height; the parametric forms below divide by it
  m.set(Metric::Caster, degrees(atan2(p.z - q.z, rise)));
  m.set(Metric::KingpinInclination, degrees(atan2(p.x - q.x, rise)));
  const bool axis_not_level = !detail::nearlyZeroComponent(rise, c.kingpin_length);
  const Vec3<T> axis = q - p;
  const Vec3<T> ground_hit = p + axis * ((cp.y - p.y) / rise);
  m.set(Metric::MechanicalTrail, ground_hit.z - cp.z, axis_not_level);
  m.set(Metric::ScrubRadius, cp.x - ground_hit.x, axis_not_level);
  m.set(Metric::SpindleLength, w.x - (p.x + axis.x * ((w.y - p.y) / rise)), axis_not_level);
  m.set(Metric::TrackChange, constant<T>(2) * (cp.x - c.ride_contact.x));
  m.set(Metric::WheelbaseChange, w.z - c.design[P::WheelCenter].z);

  // Instant axis: the line where the two A-arm planes meet. Its traces in the front view
  // (plane z = C.z) and side view (plane x = C.x) give the FVIC and SVIC as homogeneous points.
  const Plane<T> upper = planeThrough(c.design[P::UpperFrontInner], c.design[P::UpperRearInner], q);
  const Plane<T> lower = planeThrough(c.design[P::LowerFrontInner], c.design[P::LowerRearInner], p);
  m.fvic = join(detail::trace(upper, 0, 1, 2, cp.z), detail::trace(lower, 0, 1, 2, cp.z));
  m.svic = join(detail::trace(upper, 2, 1, 0, cp.x), detail::trace(lower, 2, 1, 0, cp.x));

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
  const T zero = constant<T>(0);
  for (Metric a : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat}) m.set(a, zero, false);
  bool ok = false;
  if (applies(Metric::AntiDive, vehicle)) {
    const T t = tan_theta(vehicle.brakes, ok);
    m.set(Metric::AntiDive, t * constant<T>(vehicle.brake_bias_front) * ratio, ok);
  }
  if (applies(Metric::AntiLift, vehicle)) {
    const T t = tan_theta(vehicle.brakes, ok);
    m.set(Metric::AntiLift, t * constant<T>(100.0 - vehicle.brake_bias_front) * ratio, ok);
  }
  if (applies(Metric::AntiSquat, vehicle)) {
    const T t = tan_theta(vehicle.drive, ok);
    m.set(Metric::AntiSquat, t * constant<T>(100.0) * ratio, ok);
  }
  return m;
}

}  // namespace slasim
