// Packaging constraints as functions of the design, for any scalar (the optimizer takes their
// exact derivatives): each constraint is one or more rows g <= 0 (on_plane: g = 0), in the
// constraint's own unit.
#pragma once

#include <cmath>
#include <vector>

#include "slasim/metrics.hpp"
#include "slasim/targets.hpp"

namespace slasim {

namespace detail {

// v turned by the angle whose cosine and sine are c and s about the unit axis n, backwards
// (by -angle): Rodrigues' formula.
template <typename T>
Vec3<T> turnedBack(const Vec3<T>& n, const T& c, const T& s, const Vec3<T>& v) {
  return v * c - cross(n, v) * s + n * (dot(n, v) * (constant<T>(1) - c));
}

}  // namespace detail

// The distance of a knuckle point from the wheel's spin axis at ride height (the line through the
// wheel centre along s0); knuckle points keep it at every pose.
template <typename T>
T distanceFromSpinAxis(const Corner<T>& c, const Vec3<T>& x) {
  return norm(cross(x - c.design[HardPoint::WheelCenter], c.ride_spin_axis));
}

// The direction whose turning a ball joint's articulation measures, in the frame of the body it
// turns against: the kingpin in the arm's frame (an A-arm's ball joint; turning about the
// kingpin is the stud spinning, not articulation), the tie rod in the knuckle's frame (its
// outer joint) or the chassis's (its inner joint).
template <typename T>
Vec3<T> jointDirection(const Corner<T>& c, const Pose<T>& pose, HardPoint joint) {
  using std::cos;
  using std::sin;
  const Vec3<T> kingpin = (pose.linkage.upper_outer - pose.linkage.lower_outer) * c.linkage.inverse_kingpin_length;
  const Vec3<T> tie_rod = (pose.linkage.tie_rod_inner - pose.linkage.tie_rod_outer) / c.linkage.tie_rod_length;
  switch (joint) {
    case HardPoint::UpperOuter: {
      T ca, sa;
      c.linkage.upper_circle.cosSinOf(pose.linkage.upper_outer, ca, sa);
      return detail::turnedBack(c.linkage.upper_circle.normal, ca, sa, kingpin);
    }
    case HardPoint::LowerOuter:
      return detail::turnedBack(c.linkage.lower_circle.normal, cos(pose.inputs.arm_angle), sin(pose.inputs.arm_angle), kingpin);
    case HardPoint::TieRodOuter: return pose.frame.directionToLocal(tie_rod);
    default: break;
  }
  return tie_rod;  // TieRodInner: in the chassis's axes
}

// The cosine of a joint's articulation at `pose` from its ride-height direction `ride`.
template <typename T>
T jointCosine(const Corner<T>& c, const Pose<T>& pose, HardPoint joint, const Vec3<T>& ride) {
  return dot(jointDirection(c, pose, joint), ride);
}

// The rows of a ride-height constraint (not joint_angle) at hard points h with corner c.
template <typename T>
std::vector<T> rideConstraintRows(const Constraint& k, const Corner<T>& c, const HardPoints<T>& h, const Vehicle& v) {
  std::vector<T> rows;
  switch (k.type) {
    case ConstraintType::InsideWheel:
      for (HardPoint p : k.points) rows.push_back(distanceFromSpinAxis(c, h[p]) - constant<T>(*v.rim_radius - k.value));
      break;
    case ConstraintType::MinDistance: rows.push_back(constant<T>(k.value) - norm(h[k.points[0]] - h[k.points[1]])); break;
    case ConstraintType::MaxDistance: rows.push_back(norm(h[k.points[0]] - h[k.points[1]]) - constant<T>(k.value)); break;
    case ConstraintType::OnPlane:
      for (HardPoint p : k.points) rows.push_back(dot(h[p] - k.origin.template valuesAs<T>(), k.normal.template valuesAs<T>()));
      break;
    case ConstraintType::JointAngle: break;
  }
  return rows;
}

}  // namespace slasim
