// Loads in the members: the static equilibrium of a corner at a solved pose under a force (and
// moment) on the tyre, giving the axial force in every pin-jointed member, the ball joints'
// forces on the knuckle, the inner-pivot reactions of an arm that carries the rod (or a direct
// spring), the spring force and the rocker pivot's reaction. Templated on the scalar like the
// rest of the core; no I/O. docs/loads.md gives the conventions; src/core/loads.cpp runs it over
// the heave sweep for each load case of a design.
//
// The bodies and what holds each:
//   the knuckle   six equations (force and moment), six unknowns: the ball joint of an arm that
//                 carries the rod as a force vector (3), each leg of a plain A-arm as an axial
//                 force (2), the tie rod (1), and a rod or direct spring on the upright (1);
//   a rigid arm   (the one carrying the rod or direct spring) its moment about its pivot axis
//                 gives the rod's (spring's) force; its other five equations its pivot
//                 reactions, the part along the pivot axis shared equally by its two pivots;
//   the rocker    its moment about its axis gives the spring's force (the drop link carries
//                 nothing in heave: the bar is not twisted); its bearings take the resultant.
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

#include "slasim/load_case.hpp"
#include "slasim/pose.hpp"

namespace slasim {

enum class Equilibrium {
  Ok,
  NoSpring,         // no spring linkage: five members cannot hold the knuckle under a load
  KnuckleSingular,  // the knuckle's members cannot take the load (two of them in line, say)
  ArmSingular,      // the rod (or direct spring) has no moment arm about its arm's pivot axis
  RockerSingular,   // the spring has no moment arm about the rocker's axis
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
  }
  return "";
}

// How far from singular an equilibrium may come before it is refused: the volume of its unit
// columns (knuckle), or a moment arm relative to the body's size (arm, rocker). Members in line
// give round-off (1e-16); a knuckle of any car is above 1e-4.
inline constexpr double kSingularEquilibrium = 1e-9;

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
AppliedLoad<T> appliedLoad(const Pose<T>& pose, const Vec3<T>& force, const Vec3<T>& moment, bool fore_aft_at_centre) {
  AppliedLoad<T> a{force, pose.contact, moment};
  if (fore_aft_at_centre) {
    const Vec3<T> fore_aft{constant<T>(0), constant<T>(0), force.z};
    a.moment += cross(pose.wheel_center - pose.contact, fore_aft);
  }
  return a;
}

// Everything the equilibrium gives at one pose under one load.
template <typename T>
struct MemberLoads {
  std::array<T, kMemberCount> force{};  // axial, tension +, of each member present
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

  bool has(Member m) const { return (present >> static_cast<int>(m)) & 1u; }
  const T& operator[](Member m) const { return force[static_cast<int>(m)]; }
};

// The two ends of a member at a pose: its force on the first end is force * unit(second - first)
// (a member in tension pulls each end toward the other). The first is the end on the knuckle, an
// arm or the rocker; the second the chassis's (or the other body's).
template <typename T>
std::pair<Vec3<T>, Vec3<T>> memberEnds(const Corner<T>& c, const Pose<T>& pose, Member m) {
  using P = HardPoint;
  const auto at = [&](P p) { return pointAt(c, pose, p); };
  switch (m) {
    case Member::UpperFront: return {at(P::UpperOuter), at(P::UpperFrontInner)};
    case Member::UpperRear: return {at(P::UpperOuter), at(P::UpperRearInner)};
    case Member::LowerFront: return {at(P::LowerOuter), at(P::LowerFrontInner)};
    case Member::LowerRear: return {at(P::LowerOuter), at(P::LowerRearInner)};
    case Member::TieRod: return {at(P::TieRodOuter), at(P::TieRodInner)};
    case Member::Rod: return {pose.actuation.outer, pose.actuation.rod_inner};
    case Member::Spring: return {pose.actuation.spring_end, c.actuation->spring_chassis};
    case Member::DropLink: return {pose.actuation.bar_rocker, pose.actuation.bar_arm_end};
  }
  return {};
}

namespace detail {

// Solves the n x n system a x = b in place by Gaussian elimination with partial pivoting (on the
// values, so that Jets pivot as their values do). Returns |det| / (product of the column norms):
// 1 for orthogonal columns, 0 for dependent ones.
template <typename T, int N>
double solveLinear(std::array<std::array<T, N>, N>& a, std::array<T, N>& b) {
  using std::abs;
  using std::sqrt;
  double hadamard = 1.0;
  for (int j = 0; j < N; ++j) {
    double s = 0.0;
    for (int i = 0; i < N; ++i) s += value(a[i][j]) * value(a[i][j]);
    hadamard *= sqrt(s);
  }
  double det = 1.0;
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
    const T inverse = constant<T>(1) / a[k][k];
    for (int i = k + 1; i < N; ++i) {
      const T f = a[i][k] * inverse;
      for (int j = k + 1; j < N; ++j) a[i][j] -= f * a[k][j];
      b[i] -= f * b[k];
    }
  }
  for (int k = N - 1; k >= 0; --k) {
    T s = b[k];
    for (int j = k + 1; j < N; ++j) s -= a[k][j] * b[j];
    b[k] = s / a[k][k];
  }
  return hadamard > 0.0 ? std::abs(det) / hadamard : 0.0;
}

}  // namespace detail

// The equilibrium of the corner at `pose` under `load`. On anything but Ok, `out` is left
// partly written and must not be read.
template <typename T>
Equilibrium solveMemberLoads(const Corner<T>& c, const Pose<T>& pose, const AppliedLoad<T>& load, MemberLoads<T>& out) {
  using P = HardPoint;
  using std::abs;
  if (!c.actuation) return Equilibrium::NoSpring;
  const Actuation<T>& act = *c.actuation;
  const ActuationLayout& al = act.layout;
  const bool rocker = al.kind == ActuationKind::Rocker;
  const Member carried = rocker ? Member::Rod : Member::Spring;  // the member on the rod's body
  const bool upper_rigid = al.body == Body::UpperArm, lower_rigid = al.body == Body::LowerArm;

  out = MemberLoads<T>{};
  out.rigid_arm = upper_rigid || lower_rigid;
  out.arm = al.body;
  out.rocker = rocker;

  const Vec3<T> uo = pointAt(c, pose, P::UpperOuter), lo = pointAt(c, pose, P::LowerOuter);
  const Vec3<T> tro = pointAt(c, pose, P::TieRodOuter);
  const auto unitAlong = [&](Member m) {
    const auto [first, second] = memberEnds(c, pose, m);
    return normalized(second - first);
  };

  // The knuckle: forces on it as columns (force; moment about the wheel centre / tyre radius),
  // the load on the right-hand side.
  const Vec3<T>& o = pose.wheel_center;
  const T inv_length = constant<T>(1) / c.tyre_radius;
  std::array<std::array<T, 6>, 6> a;
  std::array<T, 6> b;
  int n = 0;
  const auto column = [&](const Vec3<T>& dir, const Vec3<T>& at) {
    const Vec3<T> m = cross(at - o, dir) * inv_length;
    for (int i = 0; i < 3; ++i) {
      a[i][n] = dir[i];
      a[i + 3][n] = m[i];
    }
    ++n;
  };
  const Vec3<T> ex = Vec3<T>::of(1, 0, 0), ey = Vec3<T>::of(0, 1, 0), ez = Vec3<T>::of(0, 0, 1);
  const int upper_first = n;
  if (upper_rigid) {
    column(ex, uo);
    column(ey, uo);
    column(ez, uo);
  } else {
    column(unitAlong(Member::UpperFront), uo);
    column(unitAlong(Member::UpperRear), uo);
  }
  const int lower_first = n;
  if (lower_rigid) {
    column(ex, lo);
    column(ey, lo);
    column(ez, lo);
  } else {
    column(unitAlong(Member::LowerFront), lo);
    column(unitAlong(Member::LowerRear), lo);
  }
  const int tie_rod = n;
  const Vec3<T> u_tie_rod = unitAlong(Member::TieRod);
  column(u_tie_rod, tro);
  const int on_upright = n;
  Vec3<T> u_carried{};
  if (al.body == Body::Upright) {
    u_carried = unitAlong(carried);
    column(u_carried, pose.actuation.outer);
  }
  const Vec3<T> load_moment = (cross(load.point - o, load.force) + load.moment) * inv_length;
  for (int i = 0; i < 3; ++i) {
    b[i] = -load.force[i];
    b[i + 3] = -load_moment[i];
  }
  if (n != 6) return Equilibrium::NoSpring;  // cannot happen with a spring linkage: 3 + 2 + 1, or 2 + 2 + 1 + 1
  if (!(detail::solveLinear<T, 6>(a, b) >= kSingularEquilibrium)) return Equilibrium::KnuckleSingular;

  const auto set = [&](Member m, const T& f) {
    out.force[static_cast<int>(m)] = f;
    out.present |= 1u << static_cast<int>(m);
  };
  if (upper_rigid) {
    out.upper_outer = {b[upper_first], b[upper_first + 1], b[upper_first + 2]};
  } else {
    set(Member::UpperFront, b[upper_first]);
    set(Member::UpperRear, b[upper_first + 1]);
    out.upper_outer = unitAlong(Member::UpperFront) * b[upper_first] + unitAlong(Member::UpperRear) * b[upper_first + 1];
  }
  if (lower_rigid) {
    out.lower_outer = {b[lower_first], b[lower_first + 1], b[lower_first + 2]};
  } else {
    set(Member::LowerFront, b[lower_first]);
    set(Member::LowerRear, b[lower_first + 1]);
    out.lower_outer = unitAlong(Member::LowerFront) * b[lower_first] + unitAlong(Member::LowerRear) * b[lower_first + 1];
  }
  set(Member::TieRod, b[tie_rod]);
  out.tie_rod_outer = u_tie_rod * b[tie_rod];

  T carried_force;
  if (al.body == Body::Upright) {
    carried_force = b[on_upright];
    out.upright_joint = true;
    out.outer = u_carried * carried_force;
  } else {
    // The rigid arm: its moment about its pivot axis (front to rear inner pivot) holds the ball
    // joint's force (the knuckle's on the arm, -F) with the rod's (spring's).
    const Vec3<T> pf = c.design[upper_rigid ? P::UpperFrontInner : P::LowerFrontInner];
    const Vec3<T> pr = c.design[upper_rigid ? P::UpperRearInner : P::LowerRearInner];
    const Vec3<T> joint = upper_rigid ? uo : lo;
    const Vec3<T> on_arm = -(upper_rigid ? out.upper_outer : out.lower_outer);
    const Vec3<T> d = pr - pf;
    const Vec3<T> axis = normalized(d);
    const Vec3<T> x = pose.actuation.outer;
    const Vec3<T> u = unitAlong(carried);
    const T arm_of_member = dot(axis, cross(x - pf, u));
    if (!(std::abs(value(arm_of_member)) >= kSingularEquilibrium * value(norm(joint - pf)))) return Equilibrium::ArmSingular;
    carried_force = -dot(axis, cross(joint - pf, on_arm)) / arm_of_member;
    // Pivot reactions: R_f + R_r = -F_ext, (P_r - P_f) x R_r = -M_ext (about P_f), the part of
    // -F_ext along the axis shared equally.
    const Vec3<T> f_ext = on_arm + u * carried_force;
    const Vec3<T> m_ext = cross(joint - pf, on_arm) + cross(x - pf, u * carried_force);
    const Vec3<T> rear = cross(d, m_ext) / dot(d, d) - axis * (dot(f_ext, axis) * constant<T>(0.5));
    out.pivot_rear = rear;
    out.pivot_front = -f_ext - rear;
  }
  set(carried, carried_force);

  if (rocker) {
    // The rocker: the rod's pull and the spring's about the rocker axis.
    const Vec3<T> ra = c.design[P::RockerAxisA];
    const Vec3<T> axis = normalized(c.design[P::RockerAxisB] - ra);
    const Vec3<T> rod_on_rocker = normalized(pose.actuation.outer - pose.actuation.rod_inner) * carried_force;
    const Vec3<T> u_spring = unitAlong(Member::Spring);
    const T rod_moment = dot(axis, cross(pose.actuation.rod_inner - ra, rod_on_rocker));
    const T spring_arm = dot(axis, cross(pose.actuation.spring_end - ra, u_spring));
    const double size = value(norm(pose.actuation.rod_inner - ra)) + value(norm(pose.actuation.spring_end - ra));
    if (!(std::abs(value(spring_arm)) >= kSingularEquilibrium * size)) return Equilibrium::RockerSingular;
    const T spring = -rod_moment / spring_arm;
    set(Member::Spring, spring);
    out.rocker_reaction = -(rod_on_rocker + u_spring * spring);
    if (al.bar) set(Member::DropLink, constant<T>(0));
  }
  out.spring_force = -out[Member::Spring];
  return Equilibrium::Ok;
}

}  // namespace slasim
