// Pose<T>: the solved state of a corner at one lower-arm angle, and the closed-form solve.
#pragma once

#include "slasim/corner.hpp"

namespace slasim {

template <typename T>
struct Pose {
  Vec3<T> lower_outer;    // P
  Vec3<T> upper_outer;    // Q
  Vec3<T> tie_rod_outer;
  Vec3<T> wheel_center;   // W
  Vec3<T> contact;        // C: lowest point of the wheel's centre-plane circle
  Vec3<T> spin_axis;      // s: unit, outboard
  T travel;               // C.y - C.y at ride height, positive in jounce
};

enum class Assembly {
  Ok,
  UpperArmCannotReach,  // the upper outer joint's circle no longer meets the kingpin sphere
  TieRodCannotReach,    // the tie rod cannot reach the knuckle's steering arm
};

// Solves the linkage exactly at lower-arm angle `angle` (radians, 0 = design, > 0 jounce-ward).
// The lower outer joint follows its circle; the upper outer joint is the circle-sphere
// intersection (its arm's circle, the kingpin's sphere about the lower joint) on the design's
// branch; the tie rod outer joint likewise (the steering arm's circle about the steering axis,
// the tie rod's sphere about its inner joint); the wheel follows the knuckle's rigid frame.
template <typename T>
Assembly poseAtAngle(const Corner<T>& c, const T& angle, Pose<T>& pose) {
  pose.lower_outer = c.lower_circle.at(angle);
  if (!circleSphere(c.upper_circle, pose.lower_outer, c.kingpin_length, c.upper_branch, pose.upper_outer))
    return Assembly::UpperArmCannotReach;
  KnuckleFrame<T> frame;
  frame.origin = pose.lower_outer;
  frame.e1 = (pose.upper_outer - pose.lower_outer) / c.kingpin_length;
  const Circle<T> arm = steeringArmCircle(c, pose.lower_outer, frame.e1);
  if (!circleSphere(arm, c.design[HardPoint::TieRodInner], c.tie_rod_length, c.tie_rod_branch, pose.tie_rod_outer))
    return Assembly::TieRodCannotReach;
  frame.e2 = (pose.tie_rod_outer - arm.centre) / c.steering_arm_radius;
  frame.e3 = cross(frame.e1, frame.e2);
  pose.wheel_center = frame.pointFromLocal(c.wheel_center_local);
  pose.spin_axis = frame.directionFromLocal(c.spin_axis_local);
  // Lowest point of the wheel circle: from W along the wheel plane's steepest-descent direction.
  const Vec3<T> down = Vec3<T>::of(0, -1, 0) + pose.spin_axis * pose.spin_axis.y;
  pose.contact = pose.wheel_center + normalized(down) * c.tyre_radius;
  pose.travel = pose.contact.y - c.ride_contact.y;
  return Assembly::Ok;
}

}  // namespace slasim
