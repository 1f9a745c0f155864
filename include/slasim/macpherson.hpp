// MacPherson<T>: the strut linkage, the second implementation of the linkage seam (the same
// functions as double_wishbone.hpp's, over the strut's own fixed data and state).
//
// The knuckle is one rigid body through the lower outer joint P (on its arm), the strut axis
// (the line through strut_lower L, fixed in the knuckle) and the tie rod outer joint T. The
// damper rod slides through the top mount S and turns in it freely: at every pose the strut
// axis passes through S. The steering axis is the line from P to S.
//
// The solve, in closed form. The strut axis's foot F nearest P, and the offset o = P - F
// (perpendicular to the axis, |o| the strut's offset from the ball joint), are fixed in the
// knuckle. With the axis through S, S - P = h u - o, h = sqrt(|S - P|^2 - |o|^2): the unit
// vector from P toward S is, in the knuckle's own axes, a = (h u - o) / |S - P|, a known
// function of the lower-arm angle alone. The knuckle may still turn about P-S (steering): T
// lies on the circle about P-S whose height and radius its knuckle coordinates give, and the
// tie rod's sphere picks the point on it (as for the double wishbone). The knuckle's rotation
// then maps its own triad (a, T's radial direction, their cross product) onto the world's.
#pragma once

#include <array>
#include <cmath>
#include <utility>

#include "slasim/linkage.hpp"

namespace slasim {

template <typename T>
struct MacPherson {
  Vec3<T> lower_front_inner, lower_rear_inner;
  Vec3<T> strut_top;         // S: the top mount, on the chassis
  Vec3<T> tie_rod_inner;     // at the design position, rack centred
  Circle<T> lower_circle;    // lower outer joint about the lower pivot axis; angle > 0 lifts it
  bool lower_reversed = false;
  // The knuckle in its own frame (designKnuckleFrame: origin P, e1 toward S, e2 toward T).
  Vec3<T> strut_axis_local;    // u: unit, from strut_lower toward strut_top
  Vec3<T> offset_local;        // o = P - F, perpendicular to u (zero with no offset)
  T offset_sq;                 // |o|^2
  Vec3<T> tie_rod_local;       // T - P
  T tie_rod_along_strut;       // (T - P) . u
  T tie_rod_along_offset;      // (T - P) . o
  T tie_rod_local_sq;          // |T - P|^2
  T strut_lower_along;         // (L - F) . u: where L sits on the axis
  T tie_rod_length;
  T strut_length;              // |S - L| at the design position
  T steering_axis_length;      // |S - P| at the design position
  int tie_rod_branch = 1;      // circle-sphere solution side of the design position
};

// The strut's own moving points at a solve.
template <typename T>
struct MacPhersonState {
  T arm_cos, arm_sin;     // of the lower-arm angle
  Vec3<T> lower_outer;    // P
  Vec3<T> strut_lower;    // L
  Vec3<T> strut_axis;     // u, unit, toward the top mount
  Vec3<T> tie_rod_outer;
  Vec3<T> tie_rod_inner;  // moved by the rack
};

// The knuckle's frame at the design position: origin at the lower outer joint, e1 toward the
// top mount (along the steering axis), e2 toward the tie rod outer joint.
template <typename T>
KnuckleFrame<T> designKnuckleFrame(const MacPherson<T>&, const HardPoints<T>& hp) {
  using P = HardPoint;
  return KnuckleFrame<T>::through(hp[P::LowerOuter], hp[P::StrutTop], hp[P::TieRodOuter]);
}

// The fixed strut from hard points that passed checkLinkage() (design.hpp).
template <typename T>
MacPherson<T> makeMacPherson(const HardPoints<T>& hp) {
  using P = HardPoint;
  MacPherson<T> l;
  l.lower_front_inner = hp[P::LowerFrontInner];
  l.lower_rear_inner = hp[P::LowerRearInner];
  l.strut_top = hp[P::StrutTop];
  l.tie_rod_inner = hp[P::TieRodInner];
  const Vec3<T>& lower_outer = hp[P::LowerOuter];
  const Vec3<T>& strut_lower = hp[P::StrutLower];
  const Vec3<T>& tie_rod_outer = hp[P::TieRodOuter];
  l.lower_circle = rotationCircle(hp[P::LowerRearInner], hp[P::LowerFrontInner], lower_outer);
  l.lower_reversed = value(l.lower_circle.v.y) < 0.0;  // orient so that a positive angle is jounce-ward
  if (l.lower_reversed) l.lower_circle = l.lower_circle.reversed();
  const KnuckleFrame<T> frame = designKnuckleFrame(l, hp);
  const Vec3<T> u = normalized(l.strut_top - strut_lower);
  const Vec3<T> foot = strut_lower + u * dot(lower_outer - strut_lower, u);
  l.strut_axis_local = frame.directionToLocal(u);
  l.offset_local = frame.directionToLocal(lower_outer - foot);
  l.offset_sq = squaredNorm(l.offset_local);
  l.tie_rod_local = frame.toLocal(tie_rod_outer);
  l.tie_rod_along_strut = dot(l.tie_rod_local, l.strut_axis_local);
  l.tie_rod_along_offset = dot(l.tie_rod_local, l.offset_local);
  l.tie_rod_local_sq = squaredNorm(l.tie_rod_local);
  l.strut_lower_along = dot(strut_lower - foot, u);
  l.tie_rod_length = norm(tie_rod_outer - hp[P::TieRodInner]);
  l.strut_length = norm(l.strut_top - strut_lower);
  l.steering_axis_length = norm(l.strut_top - lower_outer);
  // The tie rod's circle at design: about P-S, at T's height along it.
  const Vec3<T> e = (l.strut_top - lower_outer) / l.steering_axis_length;
  Circle<T> arm;
  arm.centre = lower_outer + e * dot(tie_rod_outer - lower_outer, e);
  arm.normal = e;
  arm.radius = norm(tie_rod_outer - arm.centre);
  l.tie_rod_branch = branchOf(arm, hp[P::TieRodInner], l.tie_rod_length, tie_rod_outer);
  return l;
}

// The same strut in a wider scalar U (vec3.hpp's widen()).
template <typename U, typename T>
MacPherson<U> widen(const MacPherson<T>& l) {
  MacPherson<U> w;
  w.lower_front_inner = widen<U>(l.lower_front_inner);
  w.lower_rear_inner = widen<U>(l.lower_rear_inner);
  w.strut_top = widen<U>(l.strut_top);
  w.tie_rod_inner = widen<U>(l.tie_rod_inner);
  w.lower_circle = widen<U>(l.lower_circle);
  w.lower_reversed = l.lower_reversed;
  w.strut_axis_local = widen<U>(l.strut_axis_local);
  w.offset_local = widen<U>(l.offset_local);
  w.offset_sq = U(l.offset_sq);
  w.tie_rod_local = widen<U>(l.tie_rod_local);
  w.tie_rod_along_strut = U(l.tie_rod_along_strut);
  w.tie_rod_along_offset = U(l.tie_rod_along_offset);
  w.tie_rod_local_sq = U(l.tie_rod_local_sq);
  w.strut_lower_along = U(l.strut_lower_along);
  w.tie_rod_length = U(l.tie_rod_length);
  w.strut_length = U(l.strut_length);
  w.steering_axis_length = U(l.steering_axis_length);
  w.tie_rod_branch = l.tie_rod_branch;
  return w;
}

// The steering axis's length at design: the scale of "nearly zero" for its metrics.
template <typename T>
const T& steeringAxisLength(const MacPherson<T>& l) {
  return l.steering_axis_length;
}

namespace detail {

// The knuckle's rotation R = e a^T + (B B_l^T + C C_l^T) / r^2 in pieces (see solveLinkage),
// and the strut's h.
template <typename T>
struct StrutRotation {
  Vec3<T> e;       // P toward S, world axes
  Vec3<T> a;       // P toward S, knuckle axes
  Vec3<T> radial;  // B = T - centre
  Vec3<T> b_l;     // B_l / r^2
  Vec3<T> c_l;     // a x B_l / r^2
  T h;
};

// The lower outer joint, the tie rod outer joint and the rotation's pieces at `inputs`.
// The tie rod's circle needs only scalars of a ((T - P) . a from constants) and its squared
// radius: the knuckle's own direction is worked out beside the circle-sphere solve, not before
// it, and the rotation needs only the inverse of the squared radius, not its root (this is the
// sweeps' hottest path).
// With `turned_by`, the state holds the cosine and sine of the angle *turned_by short of the
// inputs' (|*turned_by| <= 1e-5: a travel solver's Newton step, poseNear in pose.hpp), and they
// are turned by it, cos(x + d) = cos x cos d - sin x sin d with cos d = 1 - d^2/2 and
// sin d = d - d^3/6: exact to the rounding (the next terms, d^4/24 and d^5/120, are below
// 1e-21), without the library's sincos on the path the sweep waits on.
template <typename T>
SLASIM_ALWAYS_INLINE Assembly placeStrut(const MacPherson<T>& l, const Inputs<T>& inputs, MacPhersonState<T>& s, StrutRotation<T>& r,
                                         const T* turned_by = nullptr) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (turned_by) {
    const T& d = *turned_by;
    const T cos_d = constant<T>(1) - constant<T>(0.5) * d * d;
    const T sin_d = d - d * d * d * constant<T>(1.0 / 6.0);
    const T c = s.arm_cos, sn = s.arm_sin;
    s.arm_cos = c * cos_d - sn * sin_d;
    s.arm_sin = sn * cos_d + c * sin_d;
  } else {
    s.arm_cos = cos(inputs.arm_angle);
    s.arm_sin = sin(inputs.arm_angle);
  }
  const Vec3<T>& p = s.lower_outer = l.lower_circle.atCosSin(s.arm_cos, s.arm_sin);
  const Vec3<T> to_top = l.strut_top - p;
  const T rho_sq = squaredNorm(to_top);
  const T h_sq = rho_sq - l.offset_sq;
  if (!(value(h_sq) > 0.0)) return Assembly::StrutCannotReach;  // S nearer P than the strut's offset
  const T inverse_rho = constant<T>(1) / sqrt(rho_sq);
  r.h = sqrt(h_sq);
  r.e = to_top * inverse_rho;
  const T along = (l.tie_rod_along_strut * r.h - l.tie_rod_along_offset) * inverse_rho;  // (T - P) . a
  const T radius_sq = l.tie_rod_local_sq - along * along;
  const Vec3<T> centre = p + r.e * along;
  s.tie_rod_inner = l.tie_rod_inner;
  s.tie_rod_inner.x += inputs.rack;
  if (!circleSphere(centre, r.e, radius_sq, s.tie_rod_inner, l.tie_rod_length, l.tie_rod_branch, s.tie_rod_outer))
    return Assembly::TieRodCannotReach;
  const T inverse_radius_sq = constant<T>(1) / radius_sq;
  r.a = (l.strut_axis_local * r.h - l.offset_local) * inverse_rho;
  // With the radial vectors B = T - centre and B_l = (T - P) - a along (both of the radius's
  // length) and C = e x B, C_l = a x B_l: b_l = B_l / r^2, c_l = C_l / r^2.
  r.radial = s.tie_rod_outer - centre;
  r.b_l = (l.tie_rod_local - r.a * along) * inverse_radius_sq;
  r.c_l = cross(r.a, r.b_l);
  return Assembly::Ok;
}

}  // namespace detail

// Solves the strut exactly at `inputs` (see the head of this file): the lower outer joint on
// its circle, the knuckle's direction toward the top mount from the strut's length, the tie rod
// outer joint on its circle about the steering axis (the design's branch), the knuckle's frame
// from the two triads (detail::placeStrut). Writes the frame, the steering axis and the strut's
// length into `k`.
// (`turned_by`: see detail::placeStrut.)
template <typename T>
SLASIM_ALWAYS_INLINE Assembly solveLinkage(const MacPherson<T>& l, const Inputs<T>& inputs, MacPhersonState<T>& s, KnuckleState<T>& k,
                                           const T* turned_by = nullptr) {
  detail::StrutRotation<T> r;
  const Assembly placed = detail::placeStrut(l, inputs, s, r, turned_by);
  if (placed != Assembly::Ok) return placed;
  // Rotation R = [e b c] [a b_l c_l]^T: frame.e_i = R's column i, C = e x B (b = B / r, and so
  // on: no root of r^2).
  const Vec3<T>& e = r.e;
  const Vec3<T>& a = r.a;
  const Vec3<T> c = cross(e, r.radial);
  KnuckleFrame<T>& frame = k.frame;
  frame.origin = s.lower_outer;
  frame.e1 = e * a.x + r.radial * r.b_l.x + c * r.c_l.x;
  frame.e2 = e * a.y + r.radial * r.b_l.y + c * r.c_l.y;
  frame.e3 = e * a.z + r.radial * r.b_l.z + c * r.c_l.z;
  s.strut_axis = frame.directionFromLocal(l.strut_axis_local);
  k.strut_length = r.h - l.strut_lower_along;  // S and L both on the axis: S at h from the foot
  s.strut_lower = l.strut_top - s.strut_axis * k.strut_length;
  k.axis_lower = s.lower_outer;
  k.axis_upper = l.strut_top;
  return Assembly::Ok;
}

// The instant axis: where the lower arm's plane (its pivot axis and its outer joint) meets the
// plane through the top mount perpendicular to the strut.
template <typename T>
InstantAxis<T> instantAxis(const MacPherson<T>& l, const MacPhersonState<T>& s) {
  Plane<T> top;
  top.normal = s.strut_axis;
  top.offset = dot(s.strut_axis, l.strut_top);
  return {top, planeThrough(l.lower_front_inner, l.lower_rear_inner, s.lower_outer)};
}

// ---- Velocity analysis --------------------------------------------------------------------
// The knuckle's material point at S may only slide along the strut: v_P + omega x s = lambda u
// with s = S - P. Dotted with s, lambda = (v_P . s) / (u . s); then omega's part across s is
// s x (lambda u - v_P) / |s|^2, and the tie rod fixes its part along s as for the double
// wishbone. Every point of the strut axis slides at lambda along it: the strut shortens at
// lambda, d strut_length = -lambda.

namespace detail {

// omega's component along s that keeps the tie rod's length, given its other part `across`.
// (The divisor is inverted beside the rest: the twist's three divisions then do not wait on
// one another.)
template <typename T>
T alongSteeringAxis(const MacPhersonState<T>& s, const Vec3<T>& axis, const Vec3<T>& origin_velocity, const Vec3<T>& across,
                    const T& rack_rate) {
  const Vec3<T> d = s.tie_rod_outer - s.lower_outer;
  const Vec3<T> g = s.tie_rod_outer - s.tie_rod_inner;
  const T inverse = constant<T>(1) / dot(cross(axis, d), g);
  return -(dot(origin_velocity + cross(across, d), g) - rack_rate * g.x) * inverse;
}

}  // namespace detail

template <typename T>
LinkageTwist<T> linkageTwist(const MacPherson<T>& l, const MacPhersonState<T>& s, const Inputs<T>& rates) {
  LinkageTwist<T> r;
  r.upper_rate = constant<T>(0);
  const Vec3<T> axis = l.strut_top - s.lower_outer;
  const Vec3<T>& v_p = r.twist.origin_velocity = circleVelocity(l.lower_circle, s.lower_outer, rates.arm_angle);
  const T inverse_along = constant<T>(1) / dot(s.strut_axis, axis);
  const T inverse_sq = constant<T>(1) / squaredNorm(axis);
  const T slide = dot(v_p, axis) * inverse_along;
  const Vec3<T> across = (cross(axis, s.strut_axis) * slide - cross(axis, v_p)) * inverse_sq;
  r.twist.omega = across + axis * detail::alongSteeringAxis(s, axis, v_p, across, rates.rack);
  r.strut_rate = -slide;
  return r;
}

// The knuckle's twist for a unit rack displacement with the lower-arm angle held: it turns
// about the steering axis P-S.
template <typename T>
KnuckleTwist<T> rackTwist(const MacPherson<T>& l, const MacPhersonState<T>& s) {
  const Vec3<T> axis = l.strut_top - s.lower_outer;
  KnuckleTwist<T> t;
  t.origin_velocity = Vec3<T>::of(0, 0, 0);
  t.omega = axis * detail::alongSteeringAxis(s, axis, t.origin_velocity, t.origin_velocity, constant<T>(1));
  return t;
}

// Second derivatives with respect to the lower-arm angle (rack held, unit rate). With the strut
// length l and u = R u0, the constraint S - P + o - l u = 0 differentiated twice gives
// epsilon x s = -a_P - omega x (omega x s) - 2 l' omega x u - l'' u; dotted with s it gives l''.
template <typename T>
LinkageAccelerations<T> linkageAccelerations(const MacPherson<T>& l, const MacPhersonState<T>& s, const LinkageTwist<T>& r) {
  LinkageAccelerations<T> acc;
  acc.upper_acceleration = constant<T>(0);
  const Vec3<T>& p = s.lower_outer;
  const Vec3<T>& omega = r.twist.omega;
  const Vec3<T>& u = s.strut_axis;
  const Vec3<T> axis = l.strut_top - p;
  acc.origin_acceleration = l.lower_circle.centre - p;  // P turns at a steady unit rate
  const Vec3<T> d = s.tie_rod_outer - p;
  const Vec3<T> g = s.tie_rod_outer - s.tie_rod_inner;
  // The three divisors inverted side by side: the solve below then does not wait on them in turn.
  const T inverse_along = constant<T>(1) / dot(u, axis);
  const T inverse_sq = constant<T>(1) / squaredNorm(axis);
  const T inverse_tie_rod = constant<T>(1) / dot(g, cross(axis, d));
  const Vec3<T> known = -acc.origin_acceleration - cross(omega, cross(omega, axis)) - cross(omega, u) * (constant<T>(2) * r.strut_rate);
  acc.strut_acceleration = dot(known, axis) * inverse_along;
  const Vec3<T> epsilon_across = cross(axis, known - u * acc.strut_acceleration) * inverse_sq;
  // The tie rod keeps its length: |T'|^2 + g . T'' = 0 fixes epsilon along the axis.
  const Vec3<T> d_rate = cross(omega, d);
  const Vec3<T> t_rate = r.twist.origin_velocity + d_rate;
  const Vec3<T> t_known = acc.origin_acceleration + cross(epsilon_across, d) + cross(omega, d_rate);
  acc.epsilon = epsilon_across + axis * (-(dot(t_rate, t_rate) + dot(g, t_known)) * inverse_tie_rod);
  return acc;
}

// ---- Bodies, points and drawing ------------------------------------------------------------

// The direction whose turning a joint's articulation measures, in the frame of the body it
// turns against: the strut axis in the lower arm's frame (the ball joint; turning about the
// strut is steering, not articulation), the strut axis in the chassis's (the top mount), the
// tie rod in the knuckle's frame (its outer joint) or the chassis's (its inner joint).
template <typename T>
Vec3<T> jointDirection(const MacPherson<T>& l, const MacPhersonState<T>& s, const KnuckleFrame<T>& knuckle, HardPoint joint) {
  const Vec3<T> tie_rod = (s.tie_rod_inner - s.tie_rod_outer) / l.tie_rod_length;
  switch (joint) {
    case HardPoint::LowerOuter: return turnedBack(l.lower_circle.normal, s.arm_cos, s.arm_sin, s.strut_axis);
    case HardPoint::StrutTop: return s.strut_axis;
    case HardPoint::TieRodOuter: return knuckle.directionToLocal(tie_rod);
    default: break;
  }
  return tie_rod;  // TieRodInner: in the chassis's axes
}

// The strut's moving points by hard-point name, for outputs and drawings.
template <typename T>
std::array<std::pair<HardPoint, Vec3<T>>, 4> movingPoints(const MacPhersonState<T>& s) {
  return {{{HardPoint::LowerOuter, s.lower_outer},
           {HardPoint::StrutLower, s.strut_lower},
           {HardPoint::TieRodOuter, s.tie_rod_outer},
           {HardPoint::TieRodInner, s.tie_rod_inner}}};
}

// The strut as a drawing: the lower arm's legs and pivot axis, the steering axis, the strut,
// the knuckle's edges, the tie rod and the wheel.
inline constexpr std::array<LinkageSegment, 10> kMacPhersonSegments = {{
    {HardPoint::LowerFrontInner, HardPoint::LowerOuter, SegmentKind::Arm},
    {HardPoint::LowerRearInner, HardPoint::LowerOuter, SegmentKind::Arm},
    {HardPoint::LowerFrontInner, HardPoint::LowerRearInner, SegmentKind::PivotAxis},
    {HardPoint::LowerOuter, HardPoint::StrutTop, SegmentKind::SteeringAxis},
    {HardPoint::StrutLower, HardPoint::StrutTop, SegmentKind::Strut},
    {HardPoint::LowerOuter, HardPoint::StrutLower, SegmentKind::Upright},
    {HardPoint::StrutLower, HardPoint::TieRodOuter, SegmentKind::Upright},
    {HardPoint::LowerOuter, HardPoint::TieRodOuter, SegmentKind::SteeringArm},
    {HardPoint::TieRodInner, HardPoint::TieRodOuter, SegmentKind::TieRod},
    {HardPoint::WheelCenter, HardPoint::ContactPatch, SegmentKind::Wheel},
}};

template <typename T>
SegmentList segments(const MacPherson<T>&) {
  return {kMacPhersonSegments.data(), kMacPhersonSegments.size()};
}

}  // namespace slasim
