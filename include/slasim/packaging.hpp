// Packaging constraints as functions of the design, for any scalar (the optimizer takes their
// exact derivatives): each constraint is one or more rows g <= 0 (on_plane: g = 0), in the
// constraint's own unit.
#pragma once

#include <cmath>
#include <vector>

#include "slasim/metrics.hpp"
#include "slasim/targets.hpp"

namespace slasim {

// The distance of a knuckle point from the wheel's spin axis at ride height (the line through the
// wheel centre along s0); knuckle points keep it at every pose.
template <typename T>
T distanceFromSpinAxis(const Corner<T>& c, const Vec3<T>& x) {
  return norm(cross(x - c.design[HardPoint::WheelCenter], c.ride_spin_axis));
}

// The direction whose turning a ball joint's articulation measures, as the corner's linkage
// gives it (jointDirection in its header).
template <typename T>
Vec3<T> jointDirection(const Corner<T>& c, const Pose<T>& pose, HardPoint joint) {
  return withLinkage(c, pose, [&](const auto& l, const auto& s) { return jointDirection(l, s, pose.frame, joint); });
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
