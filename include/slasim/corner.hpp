// Corner<T>: the fixed model of one SLA corner, derived once from its hard points.
//
// It holds what never changes while the suspension moves: the arms' rotation circles, the
// link lengths, the assembly branches of the design position, and the wheel centre and spin
// axis in the knuckle's own frame. What a solve writes lives in Pose<T> (pose.hpp).
#pragma once

#include "slasim/geometry.hpp"
#include "slasim/hardpoints.hpp"

namespace slasim {

// Orthonormal frame of the knuckle from its three joints: e1 along the steering axis
// (lower -> upper outer joint), e2 toward the tie rod outer joint, e3 = e1 x e2.
template <typename T>
struct KnuckleFrame {
  Vec3<T> origin, e1, e2, e3;

  static KnuckleFrame through(const Vec3<T>& lower_outer, const Vec3<T>& upper_outer, const Vec3<T>& tie_rod_outer) {
    KnuckleFrame f;
    f.origin = lower_outer;
    f.e1 = normalized(upper_outer - lower_outer);
    const Vec3<T> t = tie_rod_outer - lower_outer;
    f.e2 = normalized(t - f.e1 * dot(t, f.e1));
    f.e3 = cross(f.e1, f.e2);
    return f;
  }

  Vec3<T> toLocal(const Vec3<T>& p) const {
    const Vec3<T> d = p - origin;
    return {dot(d, e1), dot(d, e2), dot(d, e3)};
  }
  Vec3<T> pointFromLocal(const Vec3<T>& l) const { return origin + e1 * l.x + e2 * l.y + e3 * l.z; }
  Vec3<T> directionFromLocal(const Vec3<T>& l) const { return e1 * l.x + e2 * l.y + e3 * l.z; }
};

template <typename T>
struct Corner {
  HardPoints<T> design;      // the ride-height hard points, slasim frame
  Circle<T> lower_circle;    // lower outer joint about the lower pivot axis; angle > 0 lifts it
  Circle<T> upper_circle;    // upper outer joint about the upper pivot axis
  T kingpin_length;          // |upper_outer - lower_outer|
  T tie_rod_length;          // |tie_rod_outer - tie_rod_inner|
  // The steering arm: the tie rod outer joint turns about the steering axis on a circle whose
  // centre lies `steering_arm_along` up the axis from the lower outer joint.
  T steering_arm_along;
  T steering_arm_radius;
  int upper_branch = 1;      // circle-sphere solution side of the design position
  int tie_rod_branch = 1;    // circle-sphere solution side of the design position
  Vec3<T> wheel_center_local;  // wheel centre in the knuckle frame
  Vec3<T> spin_axis_local;     // spin axis (unit, outboard) in the knuckle frame
  T tyre_radius;               // loaded radius |wheel_center - contact_patch|
  Vec3<T> ride_spin_axis;      // s0 = unit((W0 - C0) x z): zero static toe
  Vec3<T> ride_contact;        // contact point at ride height (= contact_patch for valid designs)
};

// The circle the tie rod outer joint can turn on about the steering axis, for a knuckle whose
// lower outer joint is at `lower_outer` with unit steering axis `axis`.
template <typename T>
Circle<T> steeringArmCircle(const Corner<T>& c, const Vec3<T>& lower_outer, const Vec3<T>& axis) {
  Circle<T> circle;
  circle.centre = lower_outer + axis * c.steering_arm_along;
  circle.normal = axis;
  circle.radius = c.steering_arm_radius;
  return circle;  // u, v unused: circleSphere() needs only centre, normal and radius
}

// Builds the model. The hard points must have passed checkLinkage() (design.hpp).
template <typename T>
Corner<T> makeCorner(const HardPoints<T>& hp) {
  using P = HardPoint;
  Corner<T> c;
  c.design = hp;
  const Vec3<T>& lower_outer = hp[P::LowerOuter];
  const Vec3<T>& upper_outer = hp[P::UpperOuter];
  const Vec3<T>& tie_rod_outer = hp[P::TieRodOuter];

  c.lower_circle = rotationCircle(hp[P::LowerRearInner], hp[P::LowerFrontInner], lower_outer);
  if (value(c.lower_circle.v.y) < 0.0) {  // orient so that a positive angle is jounce-ward
    c.lower_circle.normal = -c.lower_circle.normal;
    c.lower_circle.v = -c.lower_circle.v;
  }
  c.upper_circle = rotationCircle(hp[P::UpperRearInner], hp[P::UpperFrontInner], upper_outer);

  c.kingpin_length = norm(upper_outer - lower_outer);
  c.tie_rod_length = norm(tie_rod_outer - hp[P::TieRodInner]);
  const Vec3<T> axis = normalized(upper_outer - lower_outer);
  c.steering_arm_along = dot(tie_rod_outer - lower_outer, axis);
  c.steering_arm_radius = norm(tie_rod_outer - lower_outer - axis * c.steering_arm_along);

  const CircleSphereSetup<T> s = circleSphereSetup(c.upper_circle, lower_outer, c.kingpin_length);
  c.upper_branch = value(dot(upper_outer - s.foot, s.across)) >= 0.0 ? 1 : -1;
  const CircleSphereSetup<T> t = circleSphereSetup(steeringArmCircle(c, lower_outer, axis), hp[P::TieRodInner], c.tie_rod_length);
  c.tie_rod_branch = value(dot(tie_rod_outer - t.foot, t.across)) >= 0.0 ? 1 : -1;

  const Vec3<T> radius_vector = hp[P::WheelCenter] - hp[P::ContactPatch];
  c.tyre_radius = norm(radius_vector);
  c.ride_spin_axis = normalized(cross(radius_vector, Vec3<T>::of(0, 0, 1)));
  const KnuckleFrame<T> frame = KnuckleFrame<T>::through(lower_outer, upper_outer, tie_rod_outer);
  c.wheel_center_local = frame.toLocal(hp[P::WheelCenter]);
  c.spin_axis_local = {dot(c.ride_spin_axis, frame.e1), dot(c.ride_spin_axis, frame.e2),
                       dot(c.ride_spin_axis, frame.e3)};
  c.ride_contact = hp[P::WheelCenter] +
                   normalized(Vec3<T>::of(0, -1, 0) + c.ride_spin_axis * c.ride_spin_axis.y) * c.tyre_radius;
  return c;
}

}  // namespace slasim
