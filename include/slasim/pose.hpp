// Pose<T>: the solved state of a corner at its generalised inputs, and the closed-form solve.
//
// A corner has two generalised inputs (as Pinocchio's q): the lower-arm angle and the rack
// displacement. Everything else follows from them in closed form: the linkage places the
// knuckle (solveLinkage), the wheel rides on the knuckle, the rod, rocker, spring and bar follow.
// A pose is the linkage-neutral KnuckleState (all the metrics read) plus the linkage's own
// points and the spring linkage's. Motions (heave, steer, roll) are choices of which input to
// drive and which constraint to hold (motions.hpp).
#pragma once

#include <type_traits>
#include <variant>

#include "slasim/corner.hpp"

namespace slasim {

// Where the spring linkage is at a pose (present when the corner has one).
template <typename T>
struct ActuationPose {
  Vec3<T> outer;         // the rod's (or direct spring's) outer point
  Vec3<T> rod_inner;     // the rod's rocker end (rocker linkage)
  Vec3<T> spring_end;    // the spring's moving end (on the rocker, or the outer point)
  Vec3<T> bar_rocker;    // the drop link's ends (with an anti-roll bar)
  Vec3<T> bar_arm_end;
  T bar_cos, bar_sin;    // the bar arm's angle from design
};

// The linkage's own points at a pose: the state of the corner's linkage (corner.hpp's Linkage).
template <typename T>
using LinkageState = std::variant<DoubleWishboneState<T>, MacPhersonState<T>>;

template <typename T>
struct Pose : KnuckleState<T> {
  Inputs<T> inputs;
  LinkageState<T> linkage;    // the linkage's own points, of the corner's linkage
  ActuationPose<T> actuation; // with a spring linkage
};

// The state type of a linkage type.
template <typename L>
struct StateOf;
template <typename T>
struct StateOf<DoubleWishbone<T>> {
  using type = DoubleWishboneState<T>;
};
template <typename T>
struct StateOf<MacPherson<T>> {
  using type = MacPhersonState<T>;
};

// Calls f(linkage, state) with the corner's linkage and the pose's state of it as their own
// types (a pose solved for that corner holds its linkage's state).
template <typename T, typename F>
SLASIM_ALWAYS_INLINE decltype(auto) withLinkage(const Corner<T>& c, const Pose<T>& pose, F&& f) {
  if (const auto* strut = std::get_if<MacPherson<T>>(&c.linkage)) return f(*strut, *std::get_if<MacPhersonState<T>>(&pose.linkage));
  return f(*std::get_if<DoubleWishbone<T>>(&c.linkage), *std::get_if<DoubleWishboneState<T>>(&pose.linkage));
}

// The double wishbone's state at a pose of a double-wishbone corner (tests and drawings that
// ask for its upper joint).
template <typename T>
const DoubleWishboneState<T>& wishboneState(const Pose<T>& pose) {
  return std::get<DoubleWishboneState<T>>(pose.linkage);
}
template <typename T>
const MacPhersonState<T>& strutState(const Pose<T>& pose) {
  return std::get<MacPhersonState<T>>(pose.linkage);
}

// The knuckle's instant axis at a pose, as its linkage gives it (worked out where a metric
// needs it, not at every solve: a travel solve's iterations never read it).
template <typename T>
InstantAxis<T> instantAxisOf(const Corner<T>& c, const Pose<T>& pose) {
  return withLinkage(c, pose, [](const auto& l, const auto& s) { return instantAxis(l, s); });
}

// The linkage's drawing (its header's segments()): which points each segment joins.
template <typename T>
SegmentList linkageSegments(const Corner<T>& c) {
  return withLinkage(c, [](const auto& l) { return segments(l); });
}

// Where hard point `p` is at `pose`: one of the linkage's moving points, the wheel's centre or
// contact point, else a chassis point, where it was designed. Always inlined: called with a
// point known where it is written (the loads ask for a dozen at every position), the search
// over the moving points folds to one load; out of line it was a fifth of the loads' time.
template <typename T>
SLASIM_ALWAYS_INLINE Vec3<T> pointAt(const Corner<T>& c, const Pose<T>& pose, HardPoint p) {
  if (p == HardPoint::WheelCenter) return pose.wheel_center;
  if (p == HardPoint::ContactPatch) return pose.contact;
  return withLinkage(c, pose, [&](const auto&, const auto& s) SLASIM_ALWAYS_INLINE_LAMBDA {
    for (const auto& [name, x] : movingPoints(s))
      if (name == p) return x;
    return c.design[p];
  });
}

// The lowest point of a wheel with centre w, unit spin axis s and radius r, on a ground whose
// upward unit normal is n: from w along the wheel plane's steepest descent, unit(-n + (n.s) s).
template <typename T>
Vec3<T> lowestPoint(const Vec3<T>& w, const Vec3<T>& s, const T& radius, const Vec3<T>& n) {
  return w + normalized(s * dot(n, s) - n) * radius;
}

// The same on level ground (n = y), written out: the heave sweep's hottest line. With
// d = s s.y - y and |d| = sqrt(1 - s.y^2), the height is w.y - radius |d|: the travel, which the
// solver waits on, does not wait for the division.
template <typename T>
Vec3<T> lowestPointOnLevelGround(const Vec3<T>& w, const Vec3<T>& s, const T& radius) {
  using std::sqrt;
  const T level = sqrt(constant<T>(1) - s.y * s.y);
  const T across = s.y * (radius / level);
  return {w.x + s.x * across, w.y - radius * level, w.z + s.z * across};
}

namespace detail {

// The outer point of the rod (or direct spring) at a pose: on the lower arm it turns with
// the lower-arm angle; on the upper arm with the angle that takes upper_outer to its solved
// place; on the upright it moves with the knuckle.
template <typename T>
Vec3<T> actuationOuter(const Corner<T>& c, const Actuation<T>& a, const Pose<T>& pose) {
  switch (a.layout.body) {
    case Body::LowerArm: {
      const DoubleWishboneState<T>& s = *std::get_if<DoubleWishboneState<T>>(&pose.linkage);
      return a.outer_circle.atCosSin(s.arm_cos, s.arm_sin);
    }
    case Body::UpperArm: {
      T cu, su;
      upperArmCosSin(*std::get_if<DoubleWishbone<T>>(&c.linkage), *std::get_if<DoubleWishboneState<T>>(&pose.linkage), cu, su);
      return a.outer_circle.atCosSin(cu, su);
    }
    case Body::Upright: break;
  }
  return pose.frame.pointFromLocal(a.outer_local);
}

template <typename T>
Assembly solveActuation(const Corner<T>& c, Pose<T>& pose) {
  using std::sqrt;
  const Actuation<T>& a = *c.actuation;
  if (a.layout.kind == ActuationKind::Strut) {  // the spring is the strut
    pose.spring_length = pose.strut_length;
    return Assembly::Ok;
  }
  ActuationPose<T>& s = pose.actuation;
  s.outer = actuationOuter(c, a, pose);
  if (a.layout.kind == ActuationKind::Direct) {
    s.spring_end = s.outer;
  } else {
    if (!circleSphere(a.rocker_rod, s.outer, a.rod_length, a.rocker_branch, s.rod_inner)) return Assembly::RodCannotReach;
    a.rocker_rod.cosSinOf(s.rod_inner, pose.rocker_cos, pose.rocker_sin);
    s.spring_end = a.rocker_spring.atCosSin(pose.rocker_cos, pose.rocker_sin);
    if (a.layout.bar) {
      s.bar_rocker = a.rocker_bar.atCosSin(pose.rocker_cos, pose.rocker_sin);
      if (!circleSphere(a.bar_arm, s.bar_rocker, a.drop_link_length, a.bar_branch, s.bar_arm_end))
        return Assembly::DropLinkCannotReach;
      a.bar_arm.cosSinOf(s.bar_arm_end, s.bar_cos, s.bar_sin);
    }
  }
  pose.spring_length = norm(s.spring_end - a.spring_chassis);
  return Assembly::Ok;
}

}  // namespace detail

// Completes a pose solved with PoseParts::Wheel: the spring linkage, if the corner has one.
template <typename T>
Assembly completePose(const Corner<T>& c, Pose<T>& pose) {
  return c.actuation ? detail::solveActuation(c, pose) : Assembly::Ok;
}

// Which parts of the linkage a solve places: the wheel alone (all a travel solver's trial step
// needs: the travel) or everything, the spring linkage included.
enum class PoseParts { Wheel, All };

template <typename T>
Assembly poseAt(const Corner<T>& c, const Inputs<T>& inputs, Pose<T>& pose, PoseParts parts = PoseParts::All);

// The wheel on the knuckle's frame of a pose: its centre, spin axis, lowest point and travel.
template <typename T>
SLASIM_ALWAYS_INLINE void placeWheel(const Corner<T>& c, Pose<T>& pose) {
  pose.wheel_center = pose.frame.pointFromLocal(c.wheel_center_local);
  pose.spin_axis = pose.frame.directionFromLocal(c.spin_axis_local);
  pose.contact = lowestPointOnLevelGround(pose.wheel_center, pose.spin_axis, c.tyre_radius);
  pose.travel = pose.contact.y - c.ride_contact.y;
}

namespace detail {

// poseAt's solve, with `turned_by` passed to the linkage's solve (see poseNear): ignored for a
// state new to the pose.
template <typename T>
SLASIM_ALWAYS_INLINE Assembly solvePose(const Corner<T>& c, const Inputs<T>& inputs, Pose<T>& pose, PoseParts parts, const T* turned_by) {
  pose.inputs = inputs;
  const Assembly placed = withLinkage(c, [&](const auto& l) SLASIM_ALWAYS_INLINE_LAMBDA {
    using State = typename StateOf<std::decay_t<decltype(l)>>::type;
    State* s = std::get_if<State>(&pose.linkage);
    if (!s) {
      s = &pose.linkage.template emplace<State>();
      turned_by = nullptr;
    }
    return solveLinkage(l, inputs, *s, pose, turned_by);
  });
  if (placed != Assembly::Ok) return placed;
  placeWheel(c, pose);
  if (parts == PoseParts::All) return completePose(c, pose);
  return Assembly::Ok;
}

}  // namespace detail

// Solves the corner exactly at `inputs`: the linkage places the knuckle, the wheel follows the
// knuckle's rigid frame, and (PoseParts::All) the spring linkage follows.
template <typename T>
Assembly poseAt(const Corner<T>& c, const Inputs<T>& inputs, Pose<T>& pose, PoseParts parts) {
  return detail::solvePose(c, inputs, pose, parts, static_cast<const T*>(nullptr));
}

// poseAt at `inputs` for a pose last solved (with any parts) at the same rack and an arm angle
// within 1e-5 rad of the inputs': a travel solver's Newton step from its trial. The linkage's
// solve is told the turn since (solveLinkage's `turned_by`): a strut turns the state's cosine and
// sine of the arm angle by it (detail::placeStrut) instead of working them out anew, the same
// pose to the rounding; the double wishbone works them out anew. Double only: a Jet's carried
// derivative parts would be the last angle's.
template <typename T>
SLASIM_ALWAYS_INLINE Assembly poseNear(const Corner<T>& c, const Inputs<T>& inputs, Pose<T>& pose) {
  using std::abs;
  if constexpr (std::is_same_v<T, double>) {
    const T turned_by = inputs.arm_angle - pose.inputs.arm_angle;
    if (inputs.rack == pose.inputs.rack && abs(turned_by) <= 1e-5) return detail::solvePose(c, inputs, pose, PoseParts::All, &turned_by);
  }
  return poseAt(c, inputs, pose);
}

// The pose at a lower-arm angle with the rack centred.
template <typename T>
Assembly poseAtAngle(const Corner<T>& c, const T& angle, Pose<T>& pose) {
  return poseAt(c, Inputs<T>{angle, constant<T>(0)}, pose);
}

}  // namespace slasim
