// Exact derivatives of every metric with respect to wheel travel at ride height.
//
// d metric / d travel = (d metric / d angle) / (d travel / d angle) at the design angle 0,
// with both derivatives by a one-component Jet over the lower-arm angle. For T = Jet this
// nests (Jet<Jet<double, N>, 1>), so the gains carry exact derivatives with respect to the
// hard points too.
#pragma once

#include <ceres/jet.h>

#include "slasim/jet.hpp"
#include "slasim/metrics.hpp"

namespace slasim {

template <typename T>
Metrics<T> rideHeightGains(const HardPoints<T>& hardpoints, const Vehicle& vehicle) {
  using D = ceres::Jet<T, 1>;
  HardPoints<D> lifted;
  for (int i = 0; i < kHardPointCount; ++i) {
    const Vec3<T>& p = hardpoints.points[i];
    lifted.points[i] = {D(p.x), D(p.y), D(p.z)};
  }
  const Corner<D> corner = makeCorner(lifted);
  Pose<D> pose;
  Metrics<T> gains;
  if (poseAtAngle(corner, D(constant<T>(0), 0), pose) != Assembly::Ok) return gains;  // all undefined
  const Metrics<D> m = computeMetrics(corner, vehicle, pose);
  const T dtravel = pose.travel.v[0];
  for (int i = 0; i < kMetricCount; ++i) gains.set(static_cast<Metric>(i), m.values[i].v[0] / dtravel, m.defined[i]);
  return gains;
}

}  // namespace slasim
