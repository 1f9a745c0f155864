// Velocity analysis of a solved pose: how fast every part moves for given rates of the
// generalised inputs (d arm_angle, d rack). The linkage gives the knuckle's twist
// (linkageTwist); the wheel's and the spring linkage's rates follow from it here, for any
// linkage. Exact and in closed form: no iteration and no finite difference.
//
// It gives the exact slope d travel / d angle to the travel solver, the knuckle point's
// velocity to the kinematic roll centre, and the motion ratio of the spring.
#pragma once

#include "slasim/pose.hpp"

namespace slasim {

template <typename T>
struct PoseRates : KnuckleTwist<T> {
  T upper_rate;            // the upper arm's angular rate about its pivot axis (double wishbone)
  T strut_rate;            // d strut_length (strut)
  T rocker_rate;           // the rocker's angular rate (rocker linkage)
  T spring_rate;           // d spring_length
  Vec3<T> outer_velocity;       // of the rod's (or direct spring's) outer point (with a spring)
  Vec3<T> spring_end_velocity;  // of the spring's moving end (with a spring)
};

namespace detail {

// Angular rate of a link end B turning on `circle`, driven by the other end A moving at v_a:
// the link length |B - A| is held, (B - A) . (v_B - v_A) = 0 with v_B = rate * n x (B - c).
template <typename T>
T drivenRate(const Circle<T>& circle, const Vec3<T>& b, const Vec3<T>& a, const Vec3<T>& v_a) {
  const Vec3<T> link = b - a;
  return dot(link, v_a) / dot(link, cross(circle.normal, b - circle.centre));
}

}  // namespace detail

// The rates of every part of `pose` when its inputs change at `rates` (per unit of time, or of
// whatever parameter the inputs are functions of).
template <typename T>
PoseRates<T> poseRates(const Corner<T>& c, const Pose<T>& pose, const Inputs<T>& rates) {
  PoseRates<T> r;
  const LinkageTwist<T> l = withLinkage(c, pose, [&](const auto& linkage, const auto& s) { return linkageTwist(linkage, s, rates); });
  static_cast<KnuckleTwist<T>&>(r) = l.twist;
  r.upper_rate = l.upper_rate;
  r.strut_rate = l.strut_rate;
  r.rocker_rate = constant<T>(0);
  r.spring_rate = constant<T>(0);
  r.outer_velocity = r.spring_end_velocity = Vec3<T>::of(0, 0, 0);
  if (!c.actuation) return r;
  const Actuation<T>& a = *c.actuation;
  if (a.layout.kind == ActuationKind::Strut) {  // the spring is the strut
    r.spring_rate = r.strut_rate;
    return r;
  }
  const ActuationPose<T>& s = pose.actuation;
  Vec3<T> v_outer;
  switch (a.layout.body) {
    case Body::LowerArm: v_outer = circleVelocity(a.outer_circle, s.outer, rates.arm_angle); break;
    case Body::UpperArm: v_outer = circleVelocity(a.outer_circle, s.outer, r.upper_rate); break;
    case Body::Upright: v_outer = r.velocityAt(pose, s.outer); break;
  }
  Vec3<T> v_end = v_outer;
  if (a.layout.kind == ActuationKind::Rocker) {
    r.rocker_rate = detail::drivenRate(a.rocker_rod, s.rod_inner, s.outer, v_outer);
    v_end = circleVelocity(a.rocker_spring, s.spring_end, r.rocker_rate);
  }
  r.spring_rate = dot(s.spring_end - a.spring_chassis, v_end) / pose.spring_length;
  r.outer_velocity = v_outer;
  r.spring_end_velocity = v_end;
  return r;
}

// The rates for a unit change of the lower-arm angle with the rack held.
template <typename T>
PoseRates<T> armRates(const Corner<T>& c, const Pose<T>& pose) {
  return poseRates(c, pose, Inputs<T>{constant<T>(1), constant<T>(0)});
}

// The rates for a unit rack displacement with the lower-arm angle held (the arms stay put, the
// knuckle turns about the steering axis): only the knuckle's twist is set.
template <typename T>
PoseRates<T> rackRates(const Corner<T>& c, const Pose<T>& pose) {
  PoseRates<T> r;
  static_cast<KnuckleTwist<T>&>(r) = withLinkage(c, pose, [](const auto& l, const auto& s) { return rackTwist(l, s); });
  r.upper_rate = r.strut_rate = r.rocker_rate = r.spring_rate = constant<T>(0);
  r.outer_velocity = r.spring_end_velocity = Vec3<T>::of(0, 0, 0);
  return r;
}

// The rate of the spin axis.
template <typename T>
Vec3<T> spinAxisRate(const KnuckleState<T>& k, const KnuckleTwist<T>& r) {
  return cross(r.omega, k.spin_axis);
}

// The velocity of the lowest point of the wheel on a ground of upward unit normal n (fixed):
// C = W + radius unit(s (n.s) - n). Not the knuckle point at C: the tyre rolls.
template <typename T>
Vec3<T> contactVelocity(const Corner<T>& c, const KnuckleState<T>& pose, const KnuckleTwist<T>& r, const Vec3<T>& n) {
  const Vec3<T>& s = pose.spin_axis;
  const Vec3<T> s_rate = spinAxisRate(pose, r);
  const Vec3<T> d = s * dot(n, s) - n;
  const Vec3<T> d_rate = s_rate * dot(n, s) + s * dot(n, s_rate);
  const T length = norm(d);
  const Vec3<T> u = d / length;
  const Vec3<T> u_rate = (d_rate - u * dot(u, d_rate)) / length;
  return r.velocityAt(pose, pose.wheel_center) + u_rate * c.tyre_radius;
}

// The vertical velocity of the lowest point on level ground (contactVelocity(..., y).y): the
// rate of the wheel travel. Its height is W.y - radius sqrt(1 - s.y^2) (lowestPointOnLevelGround),
// so its rate is W.y' + radius s.y s.y' / sqrt(1 - s.y^2).
template <typename T>
T travelRate(const Corner<T>& c, const KnuckleState<T>& pose, const KnuckleTwist<T>& r) {
  using std::sqrt;
  const Vec3<T>& s = pose.spin_axis;
  const T s_rate_y = r.omega.z * s.x - r.omega.x * s.z;  // (omega x s).y
  const Vec3<T> arm = pose.wheel_center - pose.frame.origin;
  const T wheel_rate_y = r.origin_velocity.y + r.omega.z * arm.x - r.omega.x * arm.z;
  return wheel_rate_y + c.tyre_radius * s.y * s_rate_y / sqrt(constant<T>(1) - s.y * s.y);
}

// d travel / d arm angle at `pose`, rack held: the exact slope.
template <typename T>
T travelSlope(const Corner<T>& c, const Pose<T>& pose) {
  return travelRate(c, pose, armRates(c, pose));
}

// Second derivatives with respect to the lower-arm angle (rack held), from the same
// constraints differentiated twice: what the wheel rate needs (the change of the motion ratio).
template <typename T>
struct PoseAccelerations {
  Vec3<T> origin_acceleration;  // of the knuckle frame's origin
  Vec3<T> epsilon;             // the knuckle's angular acceleration
  T upper_acceleration;        // of the upper arm's angle (double wishbone)
  T strut_acceleration;        // d2 strut_length / d angle2 (strut)
  T travel_acceleration;       // d2 travel / d angle2
  T spring_acceleration;       // d2 spring_length / d angle2
};

namespace detail {

// Second derivative of a point x turning on `circle` at rate `rate` and angular acceleration
// `accel`: tangential t accel and centripetal n x (n x r) rate^2, which is -r rate^2 because the
// radius r = x - centre is perpendicular to the normal.
template <typename T>
Vec3<T> circleAcceleration(const Circle<T>& circle, const Vec3<T>& x, const T& rate, const T& accel) {
  const Vec3<T> radial = x - circle.centre;
  return cross(circle.normal, radial) * accel - radial * (rate * rate);
}

// Angular acceleration of a link end B on `circle` turning at `rate`, driven by the other end A
// (velocity v_a, acceleration a_a): the second derivative of |B - A|^2 = const,
// |v_B - v_A|^2 + (B - A) . (a_B - a_A) = 0, with a_B = t accel - (B - centre) rate^2.
template <typename T>
T drivenAcceleration(const Circle<T>& circle, const Vec3<T>& b, const T& rate, const Vec3<T>& a, const Vec3<T>& v_a,
                     const Vec3<T>& a_a) {
  const Vec3<T> radial = b - circle.centre;
  const Vec3<T> t = cross(circle.normal, radial);
  const Vec3<T> relative = t * rate - v_a;
  const Vec3<T> link = b - a;
  const Vec3<T> centripetal = radial * -(rate * rate);
  return -(dot(relative, relative) + dot(link, centripetal - a_a)) / dot(link, t);
}

}  // namespace detail

// The second derivatives with respect to the lower-arm angle at `pose`, from its rates `r`
// (armRates). Only what the wheel rate needs is worked out: the travel's and the spring
// length's second derivatives, and on the way the arms' and the knuckle's.
template <typename T>
PoseAccelerations<T> armAccelerations(const Corner<T>& c, const Pose<T>& pose, const PoseRates<T>& r) {
  using detail::circleAcceleration;
  using std::sqrt;
  PoseAccelerations<T> acc;
  const Vec3<T>& p = pose.frame.origin;
  LinkageTwist<T> twist;
  twist.twist = r;
  twist.upper_rate = r.upper_rate;
  twist.strut_rate = r.strut_rate;
  const LinkageAccelerations<T> linkage =
      withLinkage(c, pose, [&](const auto& l, const auto& s) { return linkageAccelerations(l, s, twist); });
  acc.origin_acceleration = linkage.origin_acceleration;
  acc.epsilon = linkage.epsilon;
  acc.upper_acceleration = linkage.upper_acceleration;
  acc.strut_acceleration = linkage.strut_acceleration;

  auto knuckleAcceleration = [&](const Vec3<T>& x) {
    const Vec3<T> arm = x - p;
    return acc.origin_acceleration + cross(acc.epsilon, arm) + cross(r.omega, cross(r.omega, arm));
  };
  // The lowest point's height W.y - radius L, L = sqrt(1 - s.y^2): its second derivative is
  // W.y'' + radius (s.y'^2 / L^3 + s.y s.y'' / L), with 1 - s.y^2 + s.y^2 = 1 folded in.
  const Vec3<T>& s = pose.spin_axis;
  const Vec3<T> s1 = cross(r.omega, s);
  const T s2_y = acc.epsilon.z * s.x - acc.epsilon.x * s.z + r.omega.z * s1.x - r.omega.x * s1.z;
  const T inverse_level = constant<T>(1) / sqrt(constant<T>(1) - s.y * s.y);
  const T contact_y = (s1.y * s1.y * inverse_level * inverse_level + s.y * s2_y) * inverse_level;
  const Vec3<T> wheel_arm = pose.wheel_center - p;
  const T wheel_acceleration_y = acc.origin_acceleration.y + acc.epsilon.z * wheel_arm.x - acc.epsilon.x * wheel_arm.z +
                                 r.omega.y * dot(r.omega, wheel_arm) - wheel_arm.y * dot(r.omega, r.omega);
  acc.travel_acceleration = wheel_acceleration_y + contact_y * c.tyre_radius;

  acc.spring_acceleration = constant<T>(0);
  if (!c.actuation) return acc;
  const Actuation<T>& a = *c.actuation;
  if (a.layout.kind == ActuationKind::Strut) {  // the spring is the strut
    acc.spring_acceleration = acc.strut_acceleration;
    return acc;
  }
  const ActuationPose<T>& sp = pose.actuation;
  const Vec3<T>& v_outer = r.outer_velocity;
  Vec3<T> a_outer;
  switch (a.layout.body) {
    case Body::LowerArm: a_outer = a.outer_circle.centre - sp.outer; break;  // steady unit rate
    case Body::UpperArm: a_outer = circleAcceleration(a.outer_circle, sp.outer, r.upper_rate, acc.upper_acceleration); break;
    case Body::Upright: a_outer = knuckleAcceleration(sp.outer); break;
  }
  Vec3<T> a_end = a_outer;
  if (a.layout.kind == ActuationKind::Rocker) {
    const T rocker_acceleration =
        detail::drivenAcceleration(a.rocker_rod, sp.rod_inner, r.rocker_rate, sp.outer, v_outer, a_outer);
    a_end = circleAcceleration(a.rocker_spring, sp.spring_end, r.rocker_rate, rocker_acceleration);
  }
  // l = |S - K|: l'' = (|S'|^2 - l'^2) / l + e . S''.
  const Vec3<T>& v_end = r.spring_end_velocity;
  const T inverse_length = constant<T>(1) / pose.spring_length;
  acc.spring_acceleration = (dot(v_end, v_end) - r.spring_rate * r.spring_rate) * inverse_length +
                            dot(sp.spring_end - a.spring_chassis, a_end) * inverse_length;
  return acc;
}

}  // namespace slasim
