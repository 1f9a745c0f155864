// Loads in the members: the static equilibrium of a corner at a solved pose under a force (and
// moment) on the tyre, giving the axial force in every pin-jointed member, the ball joints'
// forces on the knuckle, the inner-pivot reactions of an arm that carries the rod (or a direct
// spring), the spring force and the rocker pivot's reaction. Templated on the scalar like the
// rest of the core; no I/O. docs/loads.md gives the conventions; src/core/loads.cpp runs it over
// the sweep of each load case of a design (heave, steer or roll: cornerUnderLoad below picks the
// design's corner out of a motion's state, with its contact point and the bar's twist).
//
// The bodies and what holds each:
//   the knuckle   six equations (force and moment), six unknowns: the ball joint of an arm that
//                 carries the rod as a force vector (3), each leg of a plain A-arm as an axial
//                 force (2), the tie rod (1), and a rod or direct spring on the upright (1). With
//                 an arm rigid, moments about its joint leave a 3 x 3 system (Cramer's rule);
//                 with the rod on the upright it is one 6 x 6 elimination;
//   a rigid arm   (the one carrying the rod or direct spring) its moment about its pivot axis
//                 gives the rod's (spring's) force; its other five equations its pivot
//                 reactions, the part along the pivot axis shared equally by its two pivots;
//   the rocker    its moment about its axis gives the spring's force; its bearings take the
//                 resultant. The drop link carries nothing in heave (the bar is not twisted);
//                 in steer and roll the bar's twist (the two wheels' bar arms turned apart) times
//                 its rate is a moment on the bar arm, which the drop link holds: its force
//                 joins the rod's on the rocker.
// A corner without a spring has only five members on the knuckle: it has no static equilibrium
// under a vertical load (Equilibrium::NoSpring).
//
// Signs: member forces are positive in tension; joint forces are the forces on the knuckle;
// pivot and rocker reactions the forces from the chassis on the body; the spring force is
// positive in compression (the sign of the spring's preload).
#pragma once

#include <array>
#include <cmath>
#include <string_view>
#include <utility>
#include <variant>

#include "slasim/load_case.hpp"
#include "slasim/motions.hpp"
#include "slasim/pose.hpp"

namespace slasim {

enum class Equilibrium {
  Ok,
  NoSpring,         // no spring linkage: five members cannot hold the knuckle under a load
  KnuckleSingular,  // the knuckle's members cannot take the load (two of them in line, say)
  ArmSingular,      // the rod (or direct spring) has no moment arm about its arm's pivot axis
  RockerSingular,   // the spring has no moment arm about the rocker's axis
  BarSingular,      // the drop link has no moment arm about the anti-roll bar's axis
  NoBarRate,        // the bar is twisted (steer, roll) but has no rate: the drop link's force is unknown
  NoMotion,         // the case's motion is not among the sweeps given (steer without a steering block)
};

constexpr std::string_view describe(Equilibrium e) {
  switch (e) {
    case Equilibrium::Ok: return "in equilibrium";
    case Equilibrium::NoSpring:
      return "the corner has no spring (an actuation block): without one the suspension has no static equilibrium under a "
             "vertical load";
    case Equilibrium::KnuckleSingular:
      return "the knuckle's equilibrium is singular: its members cannot take the load (two of them in line, or all meeting one "
             "line)";
    case Equilibrium::ArmSingular:
      return "the arm's equilibrium is singular: the rod (or spring) on it has no moment arm about its pivot axis";
    case Equilibrium::RockerSingular:
      return "the rocker's equilibrium is singular: the spring has no moment arm about the rocker's axis";
    case Equilibrium::BarSingular:
      return "the anti-roll bar's equilibrium is singular: the drop link has no moment arm about the bar's axis";
    case Equilibrium::NoBarRate:
      return "the anti-roll bar is twisted in this motion but has no rate (actuation.anti_roll_bar.rate): the drop link's force "
             "is unknown";
    case Equilibrium::NoMotion: return "the design does not have this case's motion (steer needs a steering block)";
  }
  return "";
}

// How far from singular an equilibrium may come before it is refused: the volume of its unit
// columns (knuckle), or a moment arm relative to the body's size (arm, rocker). Members in line
// give round-off (1e-16); a knuckle of any car is above 1e-4.
inline constexpr double kSingularEquilibrium = 1e-9;

namespace detail {

// |x| >= kSingularEquilibrium * scale, compared squared (x^2 against scale_sq, the scale's square)
// so that the scale's norms need no square roots: they were five of the equilibrium's twelve a
// position, which queue at the divider with its divisions. False for a NaN, as unsquared.
inline bool awayFromSingular(double x, double scale_sq) {
  return x * x >= kSingularEquilibrium * kSingularEquilibrium * scale_sq;
}

}  // namespace detail

// The load on the knuckle: a force through `point` and a moment (about `point`).
template <typename T>
struct AppliedLoad {
  Vec3<T> force;
  Vec3<T> point;
  Vec3<T> moment;
};

// A load case at a pose: the force at the contact point, with its fore-aft part (slasim z) at
// the wheel centre instead when the chassis reacts it (inboard brakes, inboard drive): moved
// there, it adds (W - C) x F_z to the moment about the contact point.
template <typename T>
AppliedLoad<T> appliedLoad(const Pose<T>& pose, const Vec3<T>& contact, const Vec3<T>& force, const Vec3<T>& moment,
                           bool fore_aft_at_centre) {
  AppliedLoad<T> a{force, contact, moment};
  if (fore_aft_at_centre) {
    const Vec3<T> fore_aft{constant<T>(0), constant<T>(0), force.z};
    a.moment += cross(pose.wheel_center - contact, fore_aft);
  }
  return a;
}

// The same at the pose's own contact point (the lowest point on the level ground: heave, steer).
template <typename T>
AppliedLoad<T> appliedLoad(const Pose<T>& pose, const Vec3<T>& force, const Vec3<T>& moment, bool fore_aft_at_centre) {
  return appliedLoad(pose, pose.contact, force, moment, fore_aft_at_centre);
}

// Everything the equilibrium gives at one pose under one load.
template <typename T>
struct MemberLoads {
  std::array<T, kMemberCount> force{};   // axial, tension +, of each member present
  std::array<T, kMemberCount> length{};  // its length at the pose
  unsigned present = 0;                 // bit i: member i carries an axial force here
  // Joint forces on the knuckle.
  Vec3<T> upper_outer{}, lower_outer{}, tie_rod_outer{};
  Vec3<T> outer{};                      // rod.outer or spring.outer when on the upright
  bool upright_joint = false;
  // The arm that carries the rod (or direct spring), when one does: chassis on the arm.
  bool rigid_arm = false;
  Body arm = Body::LowerArm;
  Vec3<T> pivot_front{}, pivot_rear{};
  T spring_force{};                     // compression +
  bool rocker = false;
  Vec3<T> rocker_reaction{};            // chassis on the rocker, resultant
  // A MacPherson strut: the top mount's force on the knuckle (through the strut), and its part
  // across the strut axis (what bends the damper rod and loads the top mount's bearing sideways).
  bool strut = false;
  Vec3<T> strut_top{}, strut_top_transverse{};

  bool has(Member m) const { return (present >> static_cast<int>(m)) & 1u; }
  const T& operator[](Member m) const { return force[static_cast<int>(m)]; }
};

// The two ends of every member at a pose: a member's force on its first end is force *
// unit(second - first) (a member in tension pulls each end toward the other). The first is the
// end on the knuckle, an arm or the rocker; the second the chassis's (or the other body's). The
// spring linkage's members are there only with one. Always inlined: the equilibrium reads the
// ends where they are worked out instead of from a copy.
template <typename T>
struct MemberEnds {
  std::array<Vec3<T>, kMemberCount> first, second;
};

template <typename T>
SLASIM_ALWAYS_INLINE MemberEnds<T> memberEnds(const Corner<T>& c, const Pose<T>& pose) {
  using P = HardPoint;
  using M = Member;
  const auto at = [&](P p) SLASIM_ALWAYS_INLINE_LAMBDA { return pointAt(c, pose, p); };
  MemberEnds<T> e;
  const auto set = [&](M m, const Vec3<T>& first, const Vec3<T>& second) {
    e.first[static_cast<int>(m)] = first;
    e.second[static_cast<int>(m)] = second;
  };
  const Vec3<T> lo = at(P::LowerOuter);
  set(M::LowerFront, lo, at(P::LowerFrontInner));
  set(M::LowerRear, lo, at(P::LowerRearInner));
  set(M::TieRod, at(P::TieRodOuter), at(P::TieRodInner));
  if (std::holds_alternative<MacPherson<T>>(c.linkage)) {
    // A strut: its spring is the strut, from strut_lower (on the knuckle) to the top mount.
    const Vec3<T> none = Vec3<T>::of(0, 0, 0);
    set(M::UpperFront, none, none);
    set(M::UpperRear, none, none);
    set(M::Rod, none, none);
    set(M::DropLink, none, none);
    set(M::Spring, at(P::StrutLower), at(P::StrutTop));
    return e;
  }
  const Vec3<T> uo = at(P::UpperOuter);
  set(M::UpperFront, uo, at(P::UpperFrontInner));
  set(M::UpperRear, uo, at(P::UpperRearInner));
  if (c.actuation) {
    const ActuationPose<T>& a = pose.actuation;
    const bool rocker = c.actuation->layout.kind == ActuationKind::Rocker;
    set(M::Rod, a.outer, rocker ? a.rod_inner : a.outer);
    set(M::Spring, a.spring_end, c.actuation->spring_chassis);
    set(M::DropLink, a.bar_rocker, c.actuation->layout.bar ? a.bar_arm_end : a.bar_rocker);
  }
  return e;
}

// The two ends of one member at a pose (memberEnds(c, pose) for one).
template <typename T>
std::pair<Vec3<T>, Vec3<T>> memberEnds(const Corner<T>& c, const Pose<T>& pose, Member m) {
  const MemberEnds<T> e = memberEnds(c, pose);
  return {e.first[static_cast<int>(m)], e.second[static_cast<int>(m)]};
}

namespace detail {

// Solves the n x n system a x = b in place by Gaussian elimination with partial pivoting (on the
// values, so that Jets pivot as their values do). Returns |det| / (product of the column norms):
// 1 for orthogonal columns, 0 for dependent ones.
template <typename T, int N>
double solveLinear(std::array<std::array<T, N>, N>& a, std::array<T, N>& b) {
  double norms = 1.0;  // the product of the squared column norms
  for (int j = 0; j < N; ++j) {
    double sq = 0.0;
    for (int i = 0; i < N; ++i) sq += value(a[i][j]) * value(a[i][j]);
    norms *= sq;
  }
  double det = 1.0;
  std::array<T, N> inverse;
  for (int k = 0; k < N; ++k) {
    int p = k;
    for (int i = k + 1; i < N; ++i)
      if (std::abs(value(a[i][k])) > std::abs(value(a[p][k]))) p = i;
    if (p != k) {
      std::swap(a[p], a[k]);
      std::swap(b[p], b[k]);
    }
    det *= value(a[k][k]);
    if (value(a[k][k]) == 0.0) return 0.0;
    inverse[k] = constant<T>(1) / a[k][k];
    for (int i = k + 1; i < N; ++i) {
      const T f = a[i][k] * inverse[k];
      for (int j = k + 1; j < N; ++j) a[i][j] -= f * a[k][j];
      b[i] -= f * b[k];
    }
  }
  for (int k = N - 1; k >= 0; --k) {
    T s = b[k];
    for (int j = k + 1; j < N; ++j) s -= a[k][j] * b[j];
    b[k] = s * inverse[k];
  }
  return norms > 0.0 ? std::abs(det) / std::sqrt(norms) : 0.0;
}

// Member m's length and unit vector (first end to second) at the pose, marked present.
template <typename T>
void measureMember(const MemberEnds<T>& ends, Member m, MemberLoads<T>& out, std::array<Vec3<T>, kMemberCount>& unit) {
  const int i = static_cast<int>(m);
  const Vec3<T> d = ends.second[i] - ends.first[i];
  out.length[i] = norm(d);
  unit[i] = d / out.length[i];
  out.present |= 1u << i;
}

// The axial forces of two legs meeting at `legs` (unit directions a1, a2) and of the tie rod at
// `tie` (unit a3) whose moments about `joint` balance the load's: three scalar unknowns once the
// force at the joint is left out, a 3 x 3 system solved by Cramer's rule. False where the three
// cannot take the load (singular).
template <typename T>
SLASIM_ALWAYS_INLINE bool axialForcesAbout(const Vec3<T>& joint, const Vec3<T>& legs, const Vec3<T>& a1, const Vec3<T>& a2,
                                           const Vec3<T>& tie, const Vec3<T>& a3, const AppliedLoad<T>& load, T& t1, T& t2, T& t3) {
  const Vec3<T> r_legs = legs - joint, r_tie = tie - joint;
  const Vec3<T> c1 = cross(r_legs, a1), c2 = cross(r_legs, a2), c3 = cross(r_tie, a3);
  const Vec3<T> rhs = -(cross(load.point - joint, load.force) + load.moment);
  const Vec3<T> c23 = cross(c2, c3);
  const T det = dot(c1, c23);
  const double legs_sq = value(dot(r_legs, r_legs));  // the scale: |r_legs|^2 |r_tie|
  if (!awayFromSingular(value(det), legs_sq * legs_sq * value(dot(r_tie, r_tie)))) return false;
  const T inv_det = constant<T>(1) / det;
  t1 = dot(rhs, c23) * inv_det;
  t2 = dot(c1, cross(rhs, c3)) * inv_det;
  t3 = dot(c1, cross(c2, rhs)) * inv_det;
  return true;
}

// A MacPherson strut's knuckle (with the strut's body fixed to it): the lower arm's two legs
// and the tie rod (axial forces) and the top mount's force (three components: the strut's axial
// force, which is its spring's, and the force across the strut). Moments about the top mount
// leave the three axial forces (a 3 x 3 system, Cramer's rule); the force balance gives the top
// mount's.
template <typename T>
Equilibrium solveStrutLoads(const Corner<T>& c, const Pose<T>& pose, const AppliedLoad<T>& load, MemberLoads<T>& out) {
  using M = Member;
  out.present = 0;
  out.rigid_arm = false;
  out.rocker = false;
  out.upright_joint = false;
  out.strut = true;
  const MemberEnds<T> ends = memberEnds(c, pose);
  std::array<Vec3<T>, kMemberCount> unit;
  for (M m : {M::LowerFront, M::LowerRear, M::TieRod, M::Spring}) measureMember(ends, m, out, unit);
  const auto u = [&](M m) -> const Vec3<T>& { return unit[static_cast<int>(m)]; };
  const Vec3<T>& top = ends.second[static_cast<int>(M::Spring)];
  const Vec3<T>& lo = ends.first[static_cast<int>(M::LowerFront)];
  const Vec3<T>& tro = ends.first[static_cast<int>(M::TieRod)];
  T t1, t2, t3;
  if (!axialForcesAbout(top, lo, u(M::LowerFront), u(M::LowerRear), tro, u(M::TieRod), load, t1, t2, t3))
    return Equilibrium::KnuckleSingular;
  out.force[static_cast<int>(M::LowerFront)] = t1;
  out.force[static_cast<int>(M::LowerRear)] = t2;
  out.force[static_cast<int>(M::TieRod)] = t3;
  out.lower_outer = u(M::LowerFront) * t1 + u(M::LowerRear) * t2;
  out.tie_rod_outer = u(M::TieRod) * t3;
  out.upper_outer = Vec3<T>::of(0, 0, 0);
  out.strut_top = -(load.force + out.lower_outer + out.tie_rod_outer);
  const T axial = dot(out.strut_top, u(M::Spring));  // tension + (pulls strut_lower toward the top mount)
  out.force[static_cast<int>(M::Spring)] = axial;
  out.strut_top_transverse = out.strut_top - u(M::Spring) * axial;
  out.spring_force = -axial;
  return Equilibrium::Ok;
}

}  // namespace detail

// The equilibrium of the corner at `pose` under `load`. `bar_moment`, when given, is the anti-roll
// bar's moment on this corner's bar arm about the bar's axis (bar_axis[0] to [1], right-handed):
// the twisted bar of a steer or roll position (barMoment); without it the bar is untwisted (heave)
// and the drop link carries nothing. On anything but Ok, `out` is left partly written and must
// not be read.
template <typename T>
Equilibrium solveMemberLoads(const Corner<T>& c, const Pose<T>& pose, const AppliedLoad<T>& load, MemberLoads<T>& out,
                             const T* bar_moment = nullptr) {
  using P = HardPoint;
  using M = Member;
  if (!c.actuation) return Equilibrium::NoSpring;
  if (std::holds_alternative<MacPherson<T>>(c.linkage)) return detail::solveStrutLoads(c, pose, load, out);
  const ActuationLayout& al = c.actuation->layout;
  const bool rocker = al.kind == ActuationKind::Rocker;
  const M carried = rocker ? M::Rod : M::Spring;  // the member on the rod's body
  const bool upper_rigid = al.body == Body::UpperArm, lower_rigid = al.body == Body::LowerArm;

  out.present = 0;
  out.rigid_arm = upper_rigid || lower_rigid;
  out.arm = al.body;
  out.rocker = rocker;
  out.upright_joint = al.body == Body::Upright;

  // Every member's ends, length and unit vector (first end to second) once.
  const MemberEnds<T> ends = memberEnds(c, pose);
  std::array<Vec3<T>, kMemberCount> unit;
  const auto measure = [&](M m) { detail::measureMember(ends, m, out, unit); };
  const auto u = [&](M m) -> const Vec3<T>& { return unit[static_cast<int>(m)]; };
  if (!upper_rigid) measure(M::UpperFront), measure(M::UpperRear);
  if (!lower_rigid) measure(M::LowerFront), measure(M::LowerRear);
  measure(M::TieRod);
  measure(carried);
  if (rocker) measure(M::Spring);
  if (al.bar) {
    measure(M::DropLink);
    out.force[static_cast<int>(M::DropLink)] = constant<T>(0);  // the bar is not twisted in heave
  }
  const Vec3<T>& uo = ends.first[static_cast<int>(M::UpperFront)];
  const Vec3<T>& lo = ends.first[static_cast<int>(M::LowerFront)];
  const Vec3<T>& tro = ends.first[static_cast<int>(M::TieRod)];
  const Vec3<T>& outer = pose.actuation.outer;

  // The knuckle. With one arm rigid its ball joint's force is three unknowns, and moments about
  // that joint leave three scalar ones (the other arm's legs, the tie rod): a 3 x 3 system,
  // solved by Cramer's rule. Otherwise (a rod or spring on the upright) six scalar unknowns:
  // forces on the knuckle as columns (force; moment about the wheel centre / tyre radius).
  if (out.rigid_arm) {
    const Vec3<T>& ball = upper_rigid ? uo : lo;   // the rigid arm's joint
    const Vec3<T>& other = upper_rigid ? lo : uo;  // the plain arm's
    const M leg1 = upper_rigid ? M::LowerFront : M::UpperFront, leg2 = upper_rigid ? M::LowerRear : M::UpperRear;
    T t1, t2, t3;
    if (!detail::axialForcesAbout(ball, other, u(leg1), u(leg2), tro, u(M::TieRod), load, t1, t2, t3))
      return Equilibrium::KnuckleSingular;
    out.force[static_cast<int>(leg1)] = t1;
    out.force[static_cast<int>(leg2)] = t2;
    out.force[static_cast<int>(M::TieRod)] = t3;
    const Vec3<T> plain = u(leg1) * t1 + u(leg2) * t2;
    out.tie_rod_outer = u(M::TieRod) * t3;
    const Vec3<T> rigid = -(load.force + plain + out.tie_rod_outer);
    out.upper_outer = upper_rigid ? rigid : plain;
    out.lower_outer = upper_rigid ? plain : rigid;
  } else {
    const Vec3<T>& o = pose.wheel_center;
    const T inv_length = constant<T>(1) / c.tyre_radius;
    std::array<std::array<T, 6>, 6> a;
    std::array<T, 6> b;
    int n = 0;
    const auto column = [&](const Vec3<T>& dir, const Vec3<T>& r) {  // r: from o to the point of action
      const Vec3<T> m = cross(r, dir) * inv_length;
      a[0][n] = dir.x, a[1][n] = dir.y, a[2][n] = dir.z;
      a[3][n] = m.x, a[4][n] = m.y, a[5][n] = m.z;
      ++n;
    };
    column(u(M::UpperFront), uo - o);
    column(u(M::UpperRear), uo - o);
    column(u(M::LowerFront), lo - o);
    column(u(M::LowerRear), lo - o);
    column(u(M::TieRod), tro - o);
    column(u(carried), outer - o);
    const Vec3<T> load_moment = (cross(load.point - o, load.force) + load.moment) * inv_length;
    b[0] = -load.force.x, b[1] = -load.force.y, b[2] = -load.force.z;
    b[3] = -load_moment.x, b[4] = -load_moment.y, b[5] = -load_moment.z;
    if (!(detail::solveLinear<T, 6>(a, b) >= kSingularEquilibrium)) return Equilibrium::KnuckleSingular;
    const auto set = [&](M m, const T& f) { out.force[static_cast<int>(m)] = f; };
    set(M::UpperFront, b[0]);
    set(M::UpperRear, b[1]);
    set(M::LowerFront, b[2]);
    set(M::LowerRear, b[3]);
    set(M::TieRod, b[4]);
    out.upper_outer = u(M::UpperFront) * b[0] + u(M::UpperRear) * b[1];
    out.lower_outer = u(M::LowerFront) * b[2] + u(M::LowerRear) * b[3];
    out.tie_rod_outer = u(M::TieRod) * b[4];
    out.force[static_cast<int>(carried)] = b[5];
  }
  const auto set = [&](M m, const T& f) { out.force[static_cast<int>(m)] = f; };

  T carried_force;
  if (out.upright_joint) {
    carried_force = out.force[static_cast<int>(carried)];
    out.outer = u(carried) * carried_force;
  } else {
    // The rigid arm: its moment about its pivot axis (front to rear inner pivot) holds the ball
    // joint's force (the knuckle's on the arm, -F) with the rod's (spring's).
    const Vec3<T> pf = pointAt(c, pose, upper_rigid ? P::UpperFrontInner : P::LowerFrontInner);
    const Vec3<T> pr = pointAt(c, pose, upper_rigid ? P::UpperRearInner : P::LowerRearInner);
    const Vec3<T>& ball = upper_rigid ? uo : lo;
    const Vec3<T> on_arm = -(upper_rigid ? out.upper_outer : out.lower_outer);
    const Vec3<T> d = pr - pf;
    const T inv_dd = constant<T>(1) / dot(d, d);
    const T arm_of_member = dot(d, cross(outer - pf, u(carried)));  // times |d|
    const Vec3<T> ball_arm = ball - pf;  // the scale: |ball - pf| |d|
    if (!detail::awayFromSingular(value(arm_of_member), value(dot(ball_arm, ball_arm)) * value(dot(d, d))))
      return Equilibrium::ArmSingular;
    const Vec3<T> m_ball = cross(ball - pf, on_arm);
    carried_force = -dot(d, m_ball) / arm_of_member;
    // Pivot reactions: R_f + R_r = -F_ext, (P_r - P_f) x R_r = -M_ext (about P_f), the part of
    // -F_ext along the axis shared equally.
    const Vec3<T> f_member = u(carried) * carried_force;
    const Vec3<T> f_ext = on_arm + f_member;
    const Vec3<T> m_ext = m_ball + cross(outer - pf, f_member);
    const Vec3<T> rear = (cross(d, m_ext) - d * (dot(f_ext, d) * constant<T>(0.5))) * inv_dd;
    out.pivot_rear = rear;
    out.pivot_front = -f_ext - rear;
  }
  set(carried, carried_force);

  if (rocker) {
    // The rocker: the rod's pull and the spring's about the rocker axis.
    const Vec3<T> ra = pointAt(c, pose, P::RockerAxisA);
    const Vec3<T> axis = pointAt(c, pose, P::RockerAxisB) - ra;  // not unit: both moments scale alike
    const Vec3<T>& rod_inner = pose.actuation.rod_inner;
    const Vec3<T>& spring_end = pose.actuation.spring_end;
    const Vec3<T> rod_on_rocker = u(M::Rod) * -carried_force;  // the rod's pull on its rocker end
    const T rod_moment = dot(axis, cross(rod_inner - ra, rod_on_rocker));
    const T spring_arm = dot(axis, cross(spring_end - ra, u(M::Spring)));
    // The scale (|rod_inner - ra| + |spring_end - ra|) |axis|, squared: one square root, of the
    // product of the two ends' squares, where their norms took three.
    const Vec3<T> rod_end = rod_inner - ra, spring_lever = spring_end - ra;
    const double rod_sq = value(dot(rod_end, rod_end)), spring_sq = value(dot(spring_lever, spring_lever));
    const double size_sq = (rod_sq + spring_sq + 2.0 * std::sqrt(rod_sq * spring_sq)) * value(dot(axis, axis));
    if (!detail::awayFromSingular(value(spring_arm), size_sq)) return Equilibrium::RockerSingular;
    if (al.bar && bar_moment) {
      // The bar arm: the drop link's pull on its end balances the bar's moment about its axis;
      // the link's pull on the rocker then joins the rod's.
      const Vec3<T> ba = pointAt(c, pose, P::BarAxisA);
      const Vec3<T> bar_axis = pointAt(c, pose, P::BarAxisB) - ba;  // not unit: its length divides out
      const Vec3<T>& arm_end = pose.actuation.bar_arm_end;
      const T lever = dot(bar_axis, cross(arm_end - ba, -u(M::DropLink)));  // the link's moment per unit tension, times |axis|
      const Vec3<T> bar_arm = arm_end - ba;  // the scale: |arm_end - ba| |axis|
      if (!detail::awayFromSingular(value(lever), value(dot(bar_arm, bar_arm)) * value(dot(bar_axis, bar_axis))))
        return Equilibrium::BarSingular;
      const T drop = -*bar_moment * norm(bar_axis) / lever;
      set(M::DropLink, drop);
      const Vec3<T> drop_on_rocker = u(M::DropLink) * drop;
      const T drop_moment = dot(axis, cross(pose.actuation.bar_rocker - ra, drop_on_rocker));
      const T spring = -(rod_moment + drop_moment) / spring_arm;
      set(M::Spring, spring);
      out.rocker_reaction = -(rod_on_rocker + u(M::Spring) * spring + drop_on_rocker);
    } else {
      const T spring = -rod_moment / spring_arm;
      set(M::Spring, spring);
      out.rocker_reaction = -(rod_on_rocker + u(M::Spring) * spring);
    }
  }
  out.spring_force = -out[M::Spring];
  return Equilibrium::Ok;
}

// The anti-roll bar's moment on the bar arm of the corner at `self` about the bar's axis (as
// solveMemberLoads takes it), the other wheel at `other` (both poses of the left-hand model, as
// steer and roll solve them): the bar resists its twist, the two bar arms' angles apart, with its
// rate (moment per degree). Zero when both wheels sit alike (heave, no roll).
template <typename T>
T barMoment(const Corner<T>& c, const Pose<T>& self, const Pose<T>& other) {
  using std::atan2;
  const T twist = detail::degrees(atan2(self.actuation.bar_sin, self.actuation.bar_cos) -
                                  atan2(other.actuation.bar_sin, other.actuation.bar_cos));
  return -constant<T>(*c.actuation->layout.bar_rate) * twist;
}

// The design's corner at a position of a motion's sweep, as a load case sees it: its pose (in
// heave the corner; in steer and roll the left wheel, or the right one of a right-hand design, a
// pose of the left-hand model), the contact point where the ground meets it (on the rolled
// ground in roll), and in steer and roll the bar's moment, the other wheel at `other`.
template <typename T>
struct CornerUnderLoad {
  const Pose<T>* pose = nullptr;
  Vec3<T> contact{};
  bool twisted = false;  // the bar turns apart from its other end (steer, roll, with a bar)
  T bar_moment{};        // with a rate
};

// `at` is the position's motion variable (the roll angle in degrees for roll); `right_side`
// whether the design's corner is the right wheel of steer and roll (a right-hand design).
template <typename T>
CornerUnderLoad<T> cornerUnderLoad(const Corner<T>& c, Motion motion, const AxleState<T>& s, double at, bool right_side) {
  CornerUnderLoad<T> u;
  if (motion == Motion::Heave) {
    u.pose = &s.left;
    u.contact = s.left.contact;
    return u;
  }
  const Pose<T>& self = right_side ? s.right : s.left;
  const Pose<T>& other = right_side ? s.left : s.right;
  u.pose = &self;
  u.contact = motion == Motion::Roll ? lowestPoint(self.wheel_center, self.spin_axis, c.tyre_radius, groundNormal(constant<T>(at), right_side))
                                     : self.contact;
  if (c.actuation && c.actuation->layout.bar) {
    u.twisted = true;
    if (c.actuation->layout.bar_rate) u.bar_moment = barMoment(c, self, other);
  }
  return u;
}

// A load case's equilibrium at the corner under load: its force and moment at the contact point
// (the fore-aft part at the wheel centre when the chassis reacts it).
template <typename T>
Equilibrium solveCornerLoads(const Corner<T>& c, const CornerUnderLoad<T>& under, const Vec3<T>& force, const Vec3<T>& moment,
                             bool fore_aft_at_centre, MemberLoads<T>& out) {
  if (under.twisted && c.actuation && !c.actuation->layout.bar_rate) return Equilibrium::NoBarRate;
  const AppliedLoad<T> load = appliedLoad(*under.pose, under.contact, force, moment, fore_aft_at_centre);
  return solveMemberLoads(c, *under.pose, load, out, under.twisted ? &under.bar_moment : nullptr);
}

}  // namespace slasim
