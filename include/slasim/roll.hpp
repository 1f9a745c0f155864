// Roll of the axle: both corners, the right one the left corner's mirror, with equal and
// opposite wheel travel relative to the body and one ground touching both wheels.
//
// In body axes the ground's upward normal is n = (sin phi, cos phi, 0) at roll angle phi
// (ISO 8855: positive = the body's left side up, as in a left turn). The right wheel is a pose
// of the left corner model, which sees the mirrored ground n_m = (-sin phi, cos phi, 0).
#pragma once

#include "slasim/metrics.hpp"

namespace slasim {

// The ground's upward normal in body axes at roll `degrees`, as the left corner sees it
// (mirror = false) or as the mirrored right corner does.
template <typename T>
Vec3<T> groundNormal(const T& degrees, bool mirror) {
  using std::cos;
  using std::sin;
  const T phi = degrees * constant<T>(kRadiansPerDegree);
  return {mirror ? -sin(phi) : sin(phi), cos(phi), constant<T>(0)};
}

// The two constraints of a roll position, zero when solved: equal and opposite travel,
// F0 = travel_left + travel_right, and both lowest points on one ground, F1 = n . (C_left - C_right).
template <typename T>
void rollResiduals(const Corner<T>& c, const Pose<T>& left, const Pose<T>& right, const T& degrees, T* f) {
  const Vec3<T> n = groundNormal(degrees, false);
  const Vec3<T> c_left = lowestPoint(left.wheel_center, left.spin_axis, c.tyre_radius, n);
  const Vec3<T> c_right = mirrored(lowestPoint(right.wheel_center, right.spin_axis, c.tyre_radius, groundNormal(degrees, true)));
  f[0] = left.travel + right.travel;
  f[1] = dot(n, c_left - c_right);
}

// Every roll metric at roll angle `roll` (deg), the `wanted` ones; `right` is the right wheel as
// a pose of the left model.
template <typename T>
Metrics<T> rollMetrics(const Corner<T>& c, const Pose<T>& left, const Pose<T>& right, const T& roll, const MetricSet& wanted = {}) {
  using std::asin;
  using std::atan2;
  using detail::degrees;
  const Vec3<T> n = groundNormal(roll, false);
  const Vec3<T> n_m = groundNormal(roll, true);
  const Vec3<T> c_left = lowestPoint(left.wheel_center, left.spin_axis, c.tyre_radius, n);
  const Vec3<T> c_right_m = lowestPoint(right.wheel_center, right.spin_axis, c.tyre_radius, n_m);
  Metrics<T> m;
  m.set(Metric::TravelLeft, left.travel);
  m.set(Metric::TravelRight, right.travel);
  // Each wheel plane's inclination from the ground normal, ISO sign per side.
  m.set(Metric::CamberGroundLeft, degrees(-asin(dot(left.spin_axis, n))));
  m.set(Metric::CamberGroundRight, degrees(-asin(dot(right.spin_axis, n_m))));
  m.set(Metric::ToeLeft, detail::toeOf(left.spin_axis));
  m.set(Metric::ToeRight, detail::toeOf(right.spin_axis));
  // Roll centre: the two front-view lines from each contact point toward its own FVIC.
  if (wanted.hasAny({Metric::RollCenterLateral, Metric::RollCenterHeight})) {
    const Homogeneous2<T> fvic_left = detail::frontViewInstantCentre(instantAxisOf(c, left), c_left.z);
    const Homogeneous2<T> fvic_right = mirroredX(detail::frontViewInstantCentre(instantAxisOf(c, right), c_right_m.z));
    const Homogeneous2<T> line_left = join(point2(c_left.x, c_left.y), fvic_left);
    const Homogeneous2<T> line_right = join(point2(-c_right_m.x, c_right_m.y), fvic_right);
    const Homogeneous2<T> centre = join(line_left, line_right);
    if (!isFarOrInfinite(centre, kFarAway)) {
      const T x = centre.x / centre.w, y = centre.y / centre.w;
      m.set(Metric::RollCenterLateral, x);
      m.set(Metric::RollCenterHeight, n.x * (x - c_left.x) + n.y * (y - c_left.y));
    }
  }
  m.set(Metric::TrackChangeLeft, c_left.x - c.ride_contact.x);
  m.set(Metric::TrackChangeRight, c_right_m.x - c.ride_contact.x);
  if (const auto* strut = std::get_if<MacPherson<T>>(&c.linkage)) {
    m.set(Metric::StrutTravelLeft, strut->strut_length - left.strut_length);
    m.set(Metric::StrutTravelRight, strut->strut_length - right.strut_length);
  }
  if (c.actuation) {
    const Actuation<T>& a = *c.actuation;
    m.set(Metric::SpringTravelLeft, a.spring_length - left.spring_length);
    m.set(Metric::SpringTravelRight, a.spring_length - right.spring_length);
    if (a.layout.bar)
      m.set(Metric::BarTwist, degrees(atan2(left.actuation.bar_sin, left.actuation.bar_cos) -
                                      atan2(right.actuation.bar_sin, right.actuation.bar_cos)));
  }
  return m;
}

}  // namespace slasim
