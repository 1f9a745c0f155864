#include "slasim/body_motion.hpp"

#include <algorithm>
#include <cmath>

#include "slasim/rates.hpp"

namespace slasim {

WheelGround wheelGround(const BodyStep& step, Wheel wheel, const VehicleParameters& vehicle) {
  const double theta = step.pitch * kRadiansPerDegree, phi = step.roll * kRadiansPerDegree;
  Vec3<double> n{std::sin(phi) * std::cos(theta), std::cos(phi) * std::cos(theta), -std::sin(theta)};
  // The axle's origin lies a ahead of (front) or b behind (rear) the CG along body z.
  const double offset = axleOf(wheel) == Axle::Front ? -vehicle.a() * n.z : vehicle.b() * n.z;
  const bool right = isRight(wheel);
  if (right) n.x = -n.x;
  const double rack = axleOf(wheel) == Axle::Front ? (right ? -step.rack : step.rack) : 0.0;
  return {n, step.heave + offset, rack};
}

Reach solveOnGround(const Corner<double>& corner, const WheelGround& ground, double& angle, Pose<double>& pose) {
  const Vec3<double>& n = ground.normal;
  double x = angle, last_good = angle;
  bool have_good = false;
  Reach reach = Reach::TravelReverses;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Assembly a = poseAt(corner, Inputs<double>{x, ground.rack}, pose);
    if (a != Assembly::Ok) {
      reach = reachOf(a);
      if (!have_good) return reach;
      x = 0.5 * (x + last_good);  // step back toward the last point that assembled
      continue;
    }
    const double f = dot(n, lowestPoint(pose.wheel_center, pose.spin_axis, corner.tyre_radius, n)) - ground.height;
    if (std::abs(f) <= kSolveTolerance) {
      angle = x;
      return Reach::Ok;
    }
    const double slope = dot(n, contactVelocity(corner, pose, armRates(corner, pose), n));
    const double step = f / slope;
    if (!std::isfinite(step) || slope == 0.0) return Reach::TravelReverses;
    last_good = x;
    have_good = true;
    x -= std::clamp(step, -kMaxAngleStep, kMaxAngleStep);
  }
  return reach;
}

}  // namespace slasim
