// The roll sweep: both wheels on one ground at every position, camber to the ground of an
// equal-parallel-arm axle, the roll centre at no roll, left/right symmetry, binding.
#include <cmath>

#include <gtest/gtest.h>

#include "slasim/analysis.hpp"
#include "slasim/roll.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

class RollSweep : public ::testing::TestWithParam<const char*> {
 protected:
  Design design() const {
    const std::string name = GetParam();
    return name == "parallelogram" ? test::parallelogram() : test::example(name);
  }
};

TEST_P(RollSweep, BothWheelsTouchTheGroundWithEqualAndOppositeTravel) {
  const Design d = design();
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.result(Motion::Roll) && a.result(Motion::Roll)->complete());
  const Sweep& s = a.result(Motion::Roll)->sweep;
  ASSERT_EQ(s.positions.size(), 2u * d.analysis.roll_steps + 1);
  for (const SweepPosition& p : s.positions) {
    SCOPED_TRACE(p.at);
    const Vec3<double> n = groundNormal(p.at, false);
    const Vec3<double> c_left = lowestPoint(p.state.left.wheel_center, p.state.left.spin_axis, a.corner.tyre_radius, n);
    const Vec3<double> c_right =
        mirrored(lowestPoint(p.state.right.wheel_center, p.state.right.spin_axis, a.corner.tyre_radius, groundNormal(p.at, true)));
    // One plane with normal n through both lowest points, each the lowest point of its wheel
    // along -n (the wheel plane's tangent there is perpendicular to n).
    EXPECT_NEAR(dot(n, c_left - c_right), 0.0, 1e-10);
    EXPECT_NEAR(dot(n, cross(p.state.left.spin_axis, c_left - p.state.left.wheel_center)), 0.0, 1e-10);
    EXPECT_NEAR(p.metrics[Metric::TravelLeft] + p.metrics[Metric::TravelRight], 0.0, 1e-10);
    // For phi > 0 (left side up) the left wheel is in rebound.
    if (p.at > 0) { EXPECT_LT(p.metrics[Metric::TravelLeft], 0.0); }
  }
}

TEST_P(RollSweep, PlusRollIsMinusRollMirrored) {
  const Analysis a = analyze(design());
  const Sweep& s = a.result(Motion::Roll)->sweep;
  const std::size_t n = s.positions.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Metrics<double>& plus = s.positions[k].metrics;
    const Metrics<double>& minus = s.positions[n - 1 - k].metrics;
    SCOPED_TRACE(s.positions[k].at);
    EXPECT_NEAR(s.positions[k].at, -s.positions[n - 1 - k].at, 1e-12);
    EXPECT_NEAR(plus[Metric::CamberGroundLeft], minus[Metric::CamberGroundRight], 1e-9);
    EXPECT_NEAR(plus[Metric::ToeLeft], minus[Metric::ToeRight], 1e-9);
    EXPECT_NEAR(plus[Metric::TravelLeft], minus[Metric::TravelRight], 1e-9);
    EXPECT_NEAR(plus[Metric::TrackChangeLeft], minus[Metric::TrackChangeRight], 1e-9);
    EXPECT_NEAR(plus[Metric::RollCenterLateral], -minus[Metric::RollCenterLateral], 1e-9);
    EXPECT_NEAR(plus[Metric::RollCenterHeight], minus[Metric::RollCenterHeight], 1e-9);
  }
}

TEST_P(RollSweep, WithoutRollTheRollCentreIsTheHeaveRollCentreOnTheCentreline) {
  const Analysis a = analyze(design());
  const Metrics<double>& none = a.result(Motion::Roll)->sweep.ride().metrics;
  EXPECT_NEAR(none[Metric::RollCenterLateral], 0.0, 1e-9);
  EXPECT_NEAR(none[Metric::RollCenterHeight], a.ride()[Metric::RollCenterHeight], 1e-9);
  EXPECT_NEAR(none[Metric::CamberGroundLeft], a.ride()[Metric::Camber], 1e-12);
  EXPECT_NEAR(none[Metric::ToeLeft], a.ride()[Metric::Toe], 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Axles, RollSweep, ::testing::Values("parallelogram", "fsae_baseline", "fsae_improved", "rear_inboard_drive"), test::ExampleName());

TEST(Roll, EqualParallelArmsLeanWithTheBodyOneForOne) {
  // The knuckle keeps its camber relative to the body, so relative to the ground each wheel
  // leans with the body: the left (inner, for phi > 0) wheel's top toward the centreline.
  const Analysis a = analyze(test::parallelogram());
  for (const SweepPosition& p : a.result(Motion::Roll)->sweep.positions) {
    EXPECT_NEAR(p.metrics[Metric::CamberGroundLeft], -p.at, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::CamberGroundRight], p.at, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::ToeLeft], 0.0, 1e-9);
  }
  EXPECT_NEAR(*a.result(Motion::Roll)->statistic(Metric::CamberGroundLeft, Statistic::Gain), -1.0, 1e-9);
  EXPECT_NEAR(*a.result(Motion::Roll)->statistic(Metric::ToeLeft, Statistic::Gain), 0.0, 1e-9);
}

TEST(Roll, BaselineCoefficientsFollowFromTheHeaveGainsToFirstOrder) {
  // For small roll each wheel travels -/+ (C.x) tan(phi): roll camber ~ camber gain * dh/dphi - 1,
  // roll steer ~ toe gain * dh/dphi (dh/dphi = -C.x pi/180 for the left wheel). Close, not
  // equal: the contact points also move sideways and the ground tilts under them.
  const Analysis a = analyze(test::example("fsae_baseline"));
  const double dh = -25.0 * M_PI / 180.0;
  const double roll_camber = *a.result(Motion::Roll)->statistic(Metric::CamberGroundLeft, Statistic::Gain);
  const double roll_steer = *a.result(Motion::Roll)->statistic(Metric::ToeLeft, Statistic::Gain);
  EXPECT_NEAR(roll_camber, *a.statistic(Metric::Camber, Statistic::Gain) * dh - 1.0, 0.01);
  EXPECT_NEAR(roll_steer, *a.statistic(Metric::Toe, Statistic::Gain) * dh, 0.01);
  EXPECT_NEAR(*a.result(Motion::Roll)->statistic(Metric::TravelLeft, Statistic::Gain), dh, 0.005);
}

TEST(Roll, ARollTheAxleCannotReachEndsTheSweepNamingTheSide) {
  // The pushrod's rocker goes over centre (or its drop link does) long before 44 deg of roll.
  Design d = test::example("fsae_pushrod");
  d.analysis.roll = 44.0;
  d.analysis.roll_steps = 22;
  const Analysis a = analyze(d);
  ASSERT_FALSE(a.result(Motion::Roll)->complete());
  ASSERT_TRUE(a.result(Motion::Roll)->sweep.high_limit && a.result(Motion::Roll)->sweep.low_limit);
  // Rolling left side up puts the left wheel in rebound: one corner binds before 44 deg.
  const SweepLimit& up = *a.result(Motion::Roll)->sweep.high_limit;
  EXPECT_NE(up.reach, Reach::Ok);
  EXPECT_GT(up.reached, 3.0);
  EXPECT_LT(up.reached, 44.0);
  EXPECT_LE(a.result(Motion::Roll)->sweep.positions.back().at, up.reached + 1e-9);
  // The mirror image binds at the mirrored angle, on the other side.
  const SweepLimit& down = *a.result(Motion::Roll)->sweep.low_limit;
  EXPECT_NEAR(down.reached, -up.reached, 1e-6);
  EXPECT_NE(down.right, up.right);
}

}  // namespace
}  // namespace slasim
