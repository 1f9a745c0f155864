// DoubleWishbone<T>: the short-long-arm linkage, one implementation of the linkage seam.
//
// What a linkage provides (the seam; a strut provides the same):
//   fixed data made once from the hard points          makeDoubleWishbone(hp)
//   solve(q, rack) -> the knuckle's frame, steering axis   solveLinkage(...)
//   the instant axis of the knuckle at a solved state    instantAxis(...)
//   the knuckle's twist per unit q or per unit rack       linkageTwist(...), rackTwist(...)
//   the knuckle's angular acceleration per unit q^2      linkageAccelerations(...)
//   its moving points, by hard-point name (outputs, drawings)   movingPoints(...)
//   the direction a ball joint's articulation measures    jointDirection(...)
//   its drawing: which points are joined, as what        kDoubleWishboneSegments
//   its scale: the steering axis's length at design     steeringAxisLength(...)
// Everything else (the wheel on the knuckle, the spring linkage, the metrics, the motions)
// reads only the KnuckleState and the twist (knuckle_state.hpp); the shared types are in
// linkage.hpp.
#pragma once

#include <array>
#include <utility>

#include "slasim/linkage.hpp"

namespace slasim {


template <typename T>
struct DoubleWishbone {
  Vec3<T> upper_front_inner, upper_rear_inner, lower_front_inner, lower_rear_inner;
  Vec3<T> tie_rod_inner;     // at the design position, rack centred
  Circle<T> lower_circle;    // lower outer joint about the lower pivot axis; angle > 0 lifts it
  Circle<T> upper_circle;    // upper outer joint about the upper pivot axis
  bool lower_reversed = false;  // lower_circle was turned so that a positive angle is jounce-ward
  T kingpin_length;          // |upper_outer - lower_outer|
  T inverse_kingpin_length;
  T tie_rod_length;          // |tie_rod_outer - tie_rod_inner|
  // The steering arm: the tie rod outer joint turns about the steering axis on a circle whose
  // centre lies `steering_arm_along` up the axis from the lower outer joint.
  T steering_arm_along;
  T steering_arm_radius;
  T inverse_steering_arm_radius;
  int upper_branch = 1;      // circle-sphere solution side of the design position
  int tie_rod_branch = 1;    // circle-sphere solution side of the design position
};

// The linkage's own moving points at a solve.
template <typename T>
struct DoubleWishboneState {
  T arm_cos, arm_sin;     // of the lower-arm angle: every point of the lower arm turns by it
  Vec3<T> lower_outer;    // P
  Vec3<T> upper_outer;    // Q
  Vec3<T> tie_rod_outer;
  Vec3<T> tie_rod_inner;  // moved by the rack
};

// The circle the tie rod outer joint can turn on about the steering axis, for a knuckle whose
// lower outer joint is at `lower_outer` with unit steering axis `axis`.
template <typename T>
Circle<T> steeringArmCircle(const DoubleWishbone<T>& l, const Vec3<T>& lower_outer, const Vec3<T>& axis) {
  Circle<T> circle;
  circle.centre = lower_outer + axis * l.steering_arm_along;
  circle.normal = axis;
  circle.radius = l.steering_arm_radius;
  return circle;  // u, v unused: circleSphere() needs only centre, normal and radius
}


// The fixed linkage from hard points that passed checkLinkage() (design.hpp).
template <typename T>
DoubleWishbone<T> makeDoubleWishbone(const HardPoints<T>& hp) {
  using P = HardPoint;
  DoubleWishbone<T> l;
  l.upper_front_inner = hp[P::UpperFrontInner];
  l.upper_rear_inner = hp[P::UpperRearInner];
  l.lower_front_inner = hp[P::LowerFrontInner];
  l.lower_rear_inner = hp[P::LowerRearInner];
  l.tie_rod_inner = hp[P::TieRodInner];
  const Vec3<T>& lower_outer = hp[P::LowerOuter];
  const Vec3<T>& upper_outer = hp[P::UpperOuter];
  const Vec3<T>& tie_rod_outer = hp[P::TieRodOuter];
  l.lower_circle = rotationCircle(hp[P::LowerRearInner], hp[P::LowerFrontInner], lower_outer);
  l.lower_reversed = value(l.lower_circle.v.y) < 0.0;  // orient so that a positive angle is jounce-ward
  if (l.lower_reversed) l.lower_circle = l.lower_circle.reversed();
  l.upper_circle = rotationCircle(hp[P::UpperRearInner], hp[P::UpperFrontInner], upper_outer);
  l.kingpin_length = norm(upper_outer - lower_outer);
  l.tie_rod_length = norm(tie_rod_outer - hp[P::TieRodInner]);
  const Vec3<T> axis = normalized(upper_outer - lower_outer);
  l.steering_arm_along = dot(tie_rod_outer - lower_outer, axis);
  l.steering_arm_radius = norm(tie_rod_outer - lower_outer - axis * l.steering_arm_along);
  l.inverse_kingpin_length = constant<T>(1) / l.kingpin_length;
  l.inverse_steering_arm_radius = constant<T>(1) / l.steering_arm_radius;
  l.upper_branch = branchOf(l.upper_circle, lower_outer, l.kingpin_length, upper_outer);
  l.tie_rod_branch = branchOf(steeringArmCircle(l, lower_outer, axis), hp[P::TieRodInner], l.tie_rod_length, tie_rod_outer);
  return l;
}

// The same linkage in a wider scalar U (vec3.hpp's widen()).
template <typename U, typename T>
DoubleWishbone<U> widen(const DoubleWishbone<T>& l) {
  DoubleWishbone<U> w;
  w.upper_front_inner = widen<U>(l.upper_front_inner);
  w.upper_rear_inner = widen<U>(l.upper_rear_inner);
  w.lower_front_inner = widen<U>(l.lower_front_inner);
  w.lower_rear_inner = widen<U>(l.lower_rear_inner);
  w.tie_rod_inner = widen<U>(l.tie_rod_inner);
  w.lower_circle = widen<U>(l.lower_circle);
  w.upper_circle = widen<U>(l.upper_circle);
  w.lower_reversed = l.lower_reversed;
  w.kingpin_length = U(l.kingpin_length);
  w.inverse_kingpin_length = U(l.inverse_kingpin_length);
  w.tie_rod_length = U(l.tie_rod_length);
  w.steering_arm_along = U(l.steering_arm_along);
  w.steering_arm_radius = U(l.steering_arm_radius);
  w.inverse_steering_arm_radius = U(l.inverse_steering_arm_radius);
  w.upper_branch = l.upper_branch;
  w.tie_rod_branch = l.tie_rod_branch;
  return w;
}

// The steering axis's length at design: the scale of "nearly zero" for its metrics.
template <typename T>
const T& steeringAxisLength(const DoubleWishbone<T>& l) {
  return l.kingpin_length;
}

// The knuckle's frame at the design position (the frame the wheel is fixed in).
template <typename T>
KnuckleFrame<T> designKnuckleFrame(const DoubleWishbone<T>&, const HardPoints<T>& hp) {
  using P = HardPoint;
  return KnuckleFrame<T>::through(hp[P::LowerOuter], hp[P::UpperOuter], hp[P::TieRodOuter]);
}

// Solves the linkage exactly at `inputs`: the lower outer joint follows its circle; the upper
// outer joint is the circle-sphere intersection (its arm's circle, the kingpin's sphere about
// the lower joint) on the design's branch; the tie rod outer joint likewise (the steering arm's
// circle about the steering axis, the tie rod's sphere about its rack-displaced inner joint).
// Writes the knuckle's frame and steering axis into `k`. Inlined into the pose's solve (the
// sweeps' hottest call): called, it stores the frame only to load it again (5-8 % of a sweep).
// The arm's cosine and sine are worked out anew even when the state holds them `turned_by`
// short of the inputs' angle (poseNear in pose.hpp; a strut turns them): the double wishbone's
// outputs are kept to the last digit.
template <typename T>
SLASIM_ALWAYS_INLINE Assembly solveLinkage(const DoubleWishbone<T>& l, const Inputs<T>& inputs, DoubleWishboneState<T>& s, KnuckleState<T>& k,
                                           const T* /*turned_by*/ = nullptr) {
  using std::cos;
  using std::sin;
  s.arm_cos = cos(inputs.arm_angle);
  s.arm_sin = sin(inputs.arm_angle);
  s.lower_outer = l.lower_circle.atCosSin(s.arm_cos, s.arm_sin);
  if (!circleSphere(l.upper_circle, s.lower_outer, l.kingpin_length, l.upper_branch, s.upper_outer))
    return Assembly::UpperArmCannotReach;
  KnuckleFrame<T>& frame = k.frame;
  frame.origin = s.lower_outer;
  frame.e1 = (s.upper_outer - s.lower_outer) * l.inverse_kingpin_length;
  const Circle<T> arm = steeringArmCircle(l, s.lower_outer, frame.e1);
  s.tie_rod_inner = l.tie_rod_inner;
  s.tie_rod_inner.x += inputs.rack;
  if (!circleSphere(arm, s.tie_rod_inner, l.tie_rod_length, l.tie_rod_branch, s.tie_rod_outer))
    return Assembly::TieRodCannotReach;
  frame.e2 = (s.tie_rod_outer - arm.centre) * l.inverse_steering_arm_radius;
  frame.e3 = cross(frame.e1, frame.e2);
  k.axis_lower = s.lower_outer;
  k.axis_upper = s.upper_outer;
  return Assembly::Ok;
}

// The instant axis: where the two A-arm planes (each through its pivot axis and its outer
// joint) meet.
template <typename T>
InstantAxis<T> instantAxis(const DoubleWishbone<T>& l, const DoubleWishboneState<T>& s) {
  return {planeThrough(l.upper_front_inner, l.upper_rear_inner, s.upper_outer),
          planeThrough(l.lower_front_inner, l.lower_rear_inner, s.lower_outer)};
}

// ---- Velocity analysis --------------------------------------------------------------------
// Each constraint (a link of fixed length, a point on a circle) differentiated once is linear
// in the unknown rates: closed form, no iteration, no finite difference.



template <typename T>
LinkageTwist<T> linkageTwist(const DoubleWishbone<T>& l, const DoubleWishboneState<T>& s, const Inputs<T>& rates) {
  LinkageTwist<T> r;
  r.strut_rate = constant<T>(0);
  const Vec3<T>& p = s.lower_outer;
  const Vec3<T>& q = s.upper_outer;
  r.twist.origin_velocity = circleVelocity(l.lower_circle, p, rates.arm_angle);
  // Q turns on the upper arm's circle at rate a; the kingpin Q - P keeps its length.
  const Vec3<T> k = q - p;
  const Vec3<T> tangent_q = cross(l.upper_circle.normal, q - l.upper_circle.centre);
  r.upper_rate = dot(r.twist.origin_velocity, k) / dot(tangent_q, k);
  const Vec3<T> w = tangent_q * r.upper_rate - r.twist.origin_velocity;  // v_Q - v_P = omega x k
  // omega's part across the kingpin (|k| is the kingpin length, fixed)
  const Vec3<T> omega_across = cross(k, w) * (l.inverse_kingpin_length * l.inverse_kingpin_length);
  // Its part along the kingpin from the tie rod: (v_T - v_inner) . (T - inner) = 0.
  const Vec3<T> d = s.tie_rod_outer - p;
  const Vec3<T> g = s.tie_rod_outer - s.tie_rod_inner;
  const T along = -(dot(r.twist.origin_velocity + cross(omega_across, d), g) - rates.rack * g.x) / dot(cross(k, d), g);
  r.twist.omega = omega_across + k * along;
  return r;
}

// The knuckle's twist for a unit rack displacement with the lower-arm angle held (the arms stay
// put, the knuckle turns about the steering axis).
template <typename T>
KnuckleTwist<T> rackTwist(const DoubleWishbone<T>&, const DoubleWishboneState<T>& s) {
  const Vec3<T> k = s.upper_outer - s.lower_outer;
  const Vec3<T> d = s.tie_rod_outer - s.lower_outer;
  const Vec3<T> g = s.tie_rod_outer - s.tie_rod_inner;
  KnuckleTwist<T> t;
  t.origin_velocity = Vec3<T>::of(0, 0, 0);
  t.omega = k * (g.x / dot(cross(k, d), g));  // (omega x d - x) . g = 0 with omega along k
  return t;
}


template <typename T>
LinkageAccelerations<T> linkageAccelerations(const DoubleWishbone<T>& l, const DoubleWishboneState<T>& s,
                                             const LinkageTwist<T>& r) {
  LinkageAccelerations<T> acc;
  acc.strut_acceleration = constant<T>(0);
  const Vec3<T>& p = s.lower_outer;
  const Vec3<T>& omega = r.twist.omega;
  const Vec3<T> k = s.upper_outer - p;
  // P turns at a steady unit rate: its acceleration is centripetal only.
  acc.origin_acceleration = l.lower_circle.centre - p;
  // The kingpin keeps its length: |k'|^2 + k . k'' = 0 gives the upper arm's acceleration.
  const Vec3<T> upper_radial = s.upper_outer - l.upper_circle.centre;
  const Vec3<T> tangent_q = cross(l.upper_circle.normal, upper_radial);
  const Vec3<T> k_rate = cross(omega, k);  // v_Q - v_P
  const Vec3<T> centripetal_q = upper_radial * -(r.upper_rate * r.upper_rate);
  acc.upper_acceleration = -(dot(k_rate, k_rate) + dot(centripetal_q - acc.origin_acceleration, k)) / dot(tangent_q, k);
  const Vec3<T> q_acceleration = tangent_q * acc.upper_acceleration + centripetal_q;
  // Knuckle: Q'' - P'' - omega x (omega x k) = epsilon x k; the tie rod fixes epsilon along k.
  const Vec3<T> w2 = q_acceleration - acc.origin_acceleration - cross(omega, k_rate);
  const Vec3<T> epsilon_across = cross(k, w2) * (l.inverse_kingpin_length * l.inverse_kingpin_length);
  const Vec3<T> d = s.tie_rod_outer - p;
  const Vec3<T> g = s.tie_rod_outer - s.tie_rod_inner;
  const Vec3<T> d_rate = cross(omega, d);
  const Vec3<T> t_rate = r.twist.origin_velocity + d_rate;
  const Vec3<T> known = acc.origin_acceleration + cross(epsilon_across, d) + cross(omega, d_rate);
  acc.epsilon = epsilon_across + k * (-(dot(t_rate, t_rate) + dot(g, known)) / dot(g, cross(k, d)));
  return acc;
}

// ---- Bodies, points and drawing ------------------------------------------------------------

// The cosine and sine of the upper arm's angle from design at a solve.
template <typename T>
void upperArmCosSin(const DoubleWishbone<T>& l, const DoubleWishboneState<T>& s, T& c, T& sn) {
  l.upper_circle.cosSinOf(s.upper_outer, c, sn);
}


// The direction whose turning a ball joint's articulation measures, in the frame of the body it
// turns against: the kingpin in the arm's frame (an A-arm's ball joint; turning about the
// kingpin is the stud spinning, not articulation), the tie rod in the knuckle's frame (its
// outer joint) or the chassis's (its inner joint).
template <typename T>
Vec3<T> jointDirection(const DoubleWishbone<T>& l, const DoubleWishboneState<T>& s, const KnuckleFrame<T>& knuckle, HardPoint joint) {
  const Vec3<T> kingpin = (s.upper_outer - s.lower_outer) * l.inverse_kingpin_length;
  const Vec3<T> tie_rod = (s.tie_rod_inner - s.tie_rod_outer) / l.tie_rod_length;
  switch (joint) {
    case HardPoint::UpperOuter: {
      T ca, sa;
      l.upper_circle.cosSinOf(s.upper_outer, ca, sa);
      return turnedBack(l.upper_circle.normal, ca, sa, kingpin);
    }
    case HardPoint::LowerOuter: return turnedBack(l.lower_circle.normal, s.arm_cos, s.arm_sin, kingpin);
    case HardPoint::TieRodOuter: return knuckle.directionToLocal(tie_rod);
    default: break;
  }
  return tie_rod;  // TieRodInner: in the chassis's axes
}

// The linkage's moving points by hard-point name, for outputs and drawings.
template <typename T>
std::array<std::pair<HardPoint, Vec3<T>>, 4> movingPoints(const DoubleWishboneState<T>& s) {
  return {{{HardPoint::UpperOuter, s.upper_outer},
           {HardPoint::LowerOuter, s.lower_outer},
           {HardPoint::TieRodOuter, s.tie_rod_outer},
           {HardPoint::TieRodInner, s.tie_rod_inner}}};
}


// The double wishbone as a drawing: each arm's two legs and pivot axis, the upright's triangle,
// the tie rod and the wheel. (The spring linkage draws its own.)
inline constexpr std::array<LinkageSegment, 11> kDoubleWishboneSegments = {{
    {HardPoint::UpperFrontInner, HardPoint::UpperOuter, SegmentKind::Arm},
    {HardPoint::UpperRearInner, HardPoint::UpperOuter, SegmentKind::Arm},
    {HardPoint::UpperFrontInner, HardPoint::UpperRearInner, SegmentKind::PivotAxis},
    {HardPoint::LowerFrontInner, HardPoint::LowerOuter, SegmentKind::Arm},
    {HardPoint::LowerRearInner, HardPoint::LowerOuter, SegmentKind::Arm},
    {HardPoint::LowerFrontInner, HardPoint::LowerRearInner, SegmentKind::PivotAxis},
    {HardPoint::LowerOuter, HardPoint::UpperOuter, SegmentKind::SteeringAxis},
    {HardPoint::UpperOuter, HardPoint::TieRodOuter, SegmentKind::Upright},
    {HardPoint::LowerOuter, HardPoint::TieRodOuter, SegmentKind::SteeringArm},
    {HardPoint::TieRodInner, HardPoint::TieRodOuter, SegmentKind::TieRod},
    {HardPoint::WheelCenter, HardPoint::ContactPatch, SegmentKind::Wheel},
}};

template <typename T>
SegmentList segments(const DoubleWishbone<T>&) {
  return {kDoubleWishboneSegments.data(), kDoubleWishboneSegments.size()};
}

}  // namespace slasim
