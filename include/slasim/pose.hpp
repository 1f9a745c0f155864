// Pose<T>: the solved state of a corner at its generalised inputs, and the closed-form solve.
//
// A corner has two generalised inputs (as Pinocchio's q): the lower-arm angle and the rack
// displacement. Everything else (the upper arm, the knuckle, the wheel, the rod, rocker, spring
// and bar) follows from them in closed form: poseAt(corner, inputs, pose). Motions (heave,
// steer, roll) are choices of which input to drive and which constraint to hold (sweep.hpp).
#pragma once

#include "slasim/corner.hpp"

namespace slasim {

// The generalised coordinates of one corner.
template <typename T>
struct Inputs {
  T arm_angle;  // lower-arm angle, radians, 0 at the design position, > 0 jounce-ward
  T rack;       // rack displacement, design length unit, > 0 moves the tie rod inner joint outboard (+X)
};

// Where the spring linkage is at a pose (present when the corner has one).
template <typename T>
struct ActuationPose {
  Vec3<T> outer;         // the rod's (or direct spring's) outer point
  Vec3<T> rod_inner;     // the rod's rocker end (rocker linkage)
  Vec3<T> spring_end;    // the spring's moving end (on the rocker, or the outer point)
  T rocker_cos, rocker_sin;  // the rocker's angle from design (rocker linkage)
  T spring_length;
  Vec3<T> bar_rocker;    // the drop link's ends (with an anti-roll bar)
  Vec3<T> bar_arm_end;
  T bar_cos, bar_sin;    // the bar arm's angle from design
};

template <typename T>
struct Pose {
  Inputs<T> inputs;
  T arm_cos, arm_sin;     // of inputs.arm_angle: every point of the lower arm turns by it
  Vec3<T> lower_outer;    // P
  Vec3<T> upper_outer;    // Q
  Vec3<T> tie_rod_outer;
  Vec3<T> tie_rod_inner;  // moved by the rack
  Vec3<T> wheel_center;   // W
  Vec3<T> spin_axis;      // s: unit, outboard
  Vec3<T> contact;        // C: lowest point of the wheel's centre-plane circle, level ground
  T travel;               // C.y - C.y at ride height, positive in jounce
  ActuationPose<T> actuation;
  KnuckleFrame<T> frame;  // the knuckle's frame (origin at P)
};

enum class Assembly {
  Ok,
  UpperArmCannotReach,  // the upper outer joint's circle no longer meets the kingpin sphere
  TieRodCannotReach,    // the tie rod cannot reach the knuckle's steering arm
  RodCannotReach,       // the rod cannot reach the rocker: it has gone over centre
  DropLinkCannotReach,  // the anti-roll bar's drop link cannot reach the bar arm
};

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
    case Body::LowerArm: return a.outer_circle.atCosSin(pose.arm_cos, pose.arm_sin);
    case Body::UpperArm: {
      T cu, su;
      c.upper_circle.cosSinOf(pose.upper_outer, cu, su);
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
  ActuationPose<T>& s = pose.actuation;
  s.outer = actuationOuter(c, a, pose);
  if (a.layout.kind == ActuationKind::Direct) {
    s.spring_end = s.outer;
  } else {
    if (!circleSphere(a.rocker_rod, s.outer, a.rod_length, a.rocker_branch, s.rod_inner)) return Assembly::RodCannotReach;
    a.rocker_rod.cosSinOf(s.rod_inner, s.rocker_cos, s.rocker_sin);
    s.spring_end = a.rocker_spring.atCosSin(s.rocker_cos, s.rocker_sin);
    if (a.layout.bar) {
      s.bar_rocker = a.rocker_bar.atCosSin(s.rocker_cos, s.rocker_sin);
      if (!circleSphere(a.bar_arm, s.bar_rocker, a.drop_link_length, a.bar_branch, s.bar_arm_end))
        return Assembly::DropLinkCannotReach;
      a.bar_arm.cosSinOf(s.bar_arm_end, s.bar_cos, s.bar_sin);
    }
  }
  s.spring_length = norm(s.spring_end - a.spring_chassis);
  return Assembly::Ok;
}

}  // namespace detail

// Which parts of the linkage a solve places: the wheel alone (all a travel solver's trial step
// needs: the travel) or everything, the spring linkage included.
enum class PoseParts { Wheel, All };

// Solves the linkage exactly at `inputs`. The lower outer joint follows its circle; the upper
// outer joint is the circle-sphere intersection (its arm's circle, the kingpin's sphere about
// the lower joint) on the design's branch; the tie rod outer joint likewise (the steering arm's
// circle about the steering axis, the tie rod's sphere about its rack-displaced inner joint);
// the wheel follows the knuckle's rigid frame; the rod, rocker, spring and bar follow.
template <typename T>
Assembly poseAt(const Corner<T>& c, const Inputs<T>& inputs, Pose<T>& pose, PoseParts parts = PoseParts::All) {
  using std::cos;
  using std::sin;
  pose.inputs = inputs;
  pose.arm_cos = cos(inputs.arm_angle);
  pose.arm_sin = sin(inputs.arm_angle);
  pose.lower_outer = c.lower_circle.atCosSin(pose.arm_cos, pose.arm_sin);
  if (!circleSphere(c.upper_circle, pose.lower_outer, c.kingpin_length, c.upper_branch, pose.upper_outer))
    return Assembly::UpperArmCannotReach;
  KnuckleFrame<T>& frame = pose.frame;
  frame.origin = pose.lower_outer;
  frame.e1 = (pose.upper_outer - pose.lower_outer) * c.inverse_kingpin_length;
  const Circle<T> arm = steeringArmCircle(c, pose.lower_outer, frame.e1);
  pose.tie_rod_inner = c.design[HardPoint::TieRodInner];
  pose.tie_rod_inner.x += inputs.rack;
  if (!circleSphere(arm, pose.tie_rod_inner, c.tie_rod_length, c.tie_rod_branch, pose.tie_rod_outer))
    return Assembly::TieRodCannotReach;
  frame.e2 = (pose.tie_rod_outer - arm.centre) * c.inverse_steering_arm_radius;
  frame.e3 = cross(frame.e1, frame.e2);
  pose.wheel_center = frame.pointFromLocal(c.wheel_center_local);
  pose.spin_axis = frame.directionFromLocal(c.spin_axis_local);
  pose.contact = lowestPointOnLevelGround(pose.wheel_center, pose.spin_axis, c.tyre_radius);
  pose.travel = pose.contact.y - c.ride_contact.y;
  if (c.actuation && parts == PoseParts::All) return detail::solveActuation(c, pose);
  return Assembly::Ok;
}

// Completes a pose solved with PoseParts::Wheel: the spring linkage, if the corner has one.
template <typename T>
Assembly completePose(const Corner<T>& c, Pose<T>& pose) {
  return c.actuation ? detail::solveActuation(c, pose) : Assembly::Ok;
}

// The pose at a lower-arm angle with the rack centred.
template <typename T>
Assembly poseAtAngle(const Corner<T>& c, const T& angle, Pose<T>& pose) {
  return poseAt(c, Inputs<T>{angle, constant<T>(0)}, pose);
}

}  // namespace slasim
