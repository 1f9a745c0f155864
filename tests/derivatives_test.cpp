// Exact derivatives: the gain against a central difference over travel; double and Jet giving
// the same values; Jet derivatives with respect to hard points (through the travel inversion)
// against central differences of re-solved designs.
#include <cmath>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "slasim/gains.hpp"
#include "slasim/jet.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

constexpr int kCoordinates = 3 * kHardPointCount;
using Jet30 = ceres::Jet<double, kCoordinates>;

HardPoints<Jet30> seeded(const HardPoints<double>& h) {
  HardPoints<Jet30> out;
  for (int i = 0; i < kHardPointCount; ++i)
    for (int axis = 0; axis < 3; ++axis)
      out.points[i][axis] = Jet30(h.points[i][axis], 3 * i + axis);
  return out;
}

// The metrics at an exact travel, for any scalar: solve in double, one Newton step in T.
template <typename T>
Metrics<T> metricsAtTravel(const HardPoints<T>& h, const Vehicle& v, double travel) {
  const Corner<double> cd = makeCorner(h.template valuesAs<double>());
  const TravelSolver solver(cd);
  const TravelSolution s = solver.solve(travel, solver.rideHeight(), 0.0);
  EXPECT_EQ(s.reach, Reach::Ok);
  const Corner<T> c = makeCorner(h);
  Pose<T> pose;
  EXPECT_EQ(poseAtTravel(c, s.angle, *solver.exactSlope(s.angle), travel, pose), Assembly::Ok);
  return computeMetrics(c, v, pose);
}

class Derivatives : public ::testing::TestWithParam<const char*> {};

TEST_P(Derivatives, GainMatchesACentralDifferenceOverTravel) {
  const Design d = test::example(GetParam());
  const Metrics<double> gains = rideHeightGains(d.hardpoints, d.vehicle);
  const double h = 1e-4 * (d.units == Units::Millimetre ? 25.4 : 1.0);
  const Metrics<double> up = metricsAtTravel(d.hardpoints, d.vehicle, h);
  const Metrics<double> down = metricsAtTravel(d.hardpoints, d.vehicle, -h);
  for (int i = 0; i < kMetricCount; ++i) {
    if (!gains.defined[i]) continue;
    const double fd = (up.values[i] - down.values[i]) / (2 * h);
    EXPECT_NEAR(gains.values[i], fd, 1e-6 * (1.0 + std::abs(fd))) << kMetricInfo[i].name;
  }
}

TEST_P(Derivatives, DoubleAndJetGiveTheSameValues) {
  const Design d = test::example(GetParam());
  const HardPoints<Jet30> hj = seeded(d.hardpoints);
  for (double travel : {-1.5, 0.0, 0.7, 1.5}) {
    const double t = travel * (d.units == Units::Millimetre ? 25.4 : 1.0);
    const Metrics<double> md = metricsAtTravel(d.hardpoints, d.vehicle, t);
    const Metrics<Jet30> mj = metricsAtTravel(hj, d.vehicle, t);
    for (int i = 0; i < kMetricCount; ++i) {
      ASSERT_EQ(md.defined[i], mj.defined[i]);
      if (md.defined[i]) {
        EXPECT_NEAR(mj.values[i].a, md.values[i], 1e-10 * (1 + std::abs(md.values[i])));
      }
    }
  }
  const Metrics<double> gd = rideHeightGains(d.hardpoints, d.vehicle);
  const Metrics<Jet30> gj = rideHeightGains(hj, d.vehicle);
  for (int i = 0; i < kMetricCount; ++i)
    if (gd.defined[i]) {
      EXPECT_NEAR(gj.values[i].a, gd.values[i], 1e-10 * (1 + std::abs(gd.values[i])));
    }
}

TEST_P(Derivatives, JetDerivativesWithRespectToHardPointsMatchCentralDifferences) {
  const Design d = test::example(GetParam());
  const double unit = d.units == Units::Millimetre ? 25.4 : 1.0;
  const double travel = 1.2 * unit;
  const HardPoints<Jet30> hj = seeded(d.hardpoints);
  const Metrics<Jet30> mj = metricsAtTravel(hj, d.vehicle, travel);
  const Metrics<Jet30> gj = rideHeightGains(hj, d.vehicle);
  const double step = 1e-5 * unit;
  for (int c = 0; c < kCoordinates; ++c) {
    HardPoints<double> plus = d.hardpoints, minus = d.hardpoints;
    plus.points[c / 3][c % 3] += step;
    minus.points[c / 3][c % 3] -= step;
    const Metrics<double> mp = metricsAtTravel(plus, d.vehicle, travel);
    const Metrics<double> mm = metricsAtTravel(minus, d.vehicle, travel);
    const Metrics<double> gp = rideHeightGains(plus, d.vehicle);
    const Metrics<double> gm = rideHeightGains(minus, d.vehicle);
    for (int i = 0; i < kMetricCount; ++i) {
      if (!mj.defined[i]) continue;
      const double fd = (mp.values[i] - mm.values[i]) / (2 * step);
      EXPECT_NEAR(mj.values[i].v[c], fd, 2e-5 * (1.0 + std::abs(fd))) << kMetricInfo[i].name << " d/d coordinate " << c;
      const double fd_gain = (gp.values[i] - gm.values[i]) / (2 * step);
      EXPECT_NEAR(gj.values[i].v[c], fd_gain, 2e-5 * (1.0 + std::abs(fd_gain)))
          << kMetricInfo[i].name << " gain d/d coordinate " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, Derivatives,
                         ::testing::Values("fsae_baseline", "fsae_improved", "rear_inboard_drive", "fsae_baseline_iso_mm"));

}  // namespace
}  // namespace slasim
