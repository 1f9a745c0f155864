// The spring linkage: motion ratios of linkages known in closed form, the motion ratio and wheel
// rate against finite differences, the anti-roll bar in heave and roll, over-centre checks.
#include <cmath>

#include <ceres/jet.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/analysis.hpp"
#include "slasim/jet.hpp"
#include "slasim/rates.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

Design withRocker(Design d) {
  d.layout.actuation.kind = ActuationKind::Rocker;
  for (P p : {P::RodOuter, P::RodInner, P::RockerAxisA, P::RockerAxisB, P::SpringRocker, P::SpringChassis}) d.points.add(p);
  return d;
}

TEST(Actuation, DirectSpringAlongTheLowerJointsPathMovesAtItsVelocityRatio) {
  // A spring on the lower arm at the lower outer joint, pointing along the joint's path: its
  // length changes at the joint's speed, so the motion ratio is |dP/dangle| / (dtravel/dangle).
  Design d = test::example("fsae_baseline");
  const Corner<double> plain = makeCorner(d.hardpoints);
  const Circle<double>& lower = lowerCircle(plain);
  const Vec3<double> p = d.hardpoints[P::LowerOuter];
  const Vec3<double> tangent = normalized(cross(lower.normal, p - lower.centre));  // jounce-ward
  d.layout.actuation.kind = ActuationKind::Direct;
  d.layout.actuation.body = Body::LowerArm;
  d.hardpoints[P::SpringOuter] = p;
  d.hardpoints[P::SpringChassis] = p + tangent * 8.0;
  d.points.add(P::SpringOuter);
  d.points.add(P::SpringChassis);
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const Analysis a = analyze(d);
  const double speed = lower.radius;  // per radian of the arm
  EXPECT_NEAR(a.ride()[Metric::MotionRatio], speed / travelSlope(plain, a.heave().sweep.ride().pose()), 1e-12);
  EXPECT_NEAR(a.ride()[Metric::SpringLength], 8.0, 1e-12);
  EXPECT_FALSE(a.ride().has(Metric::RockerAngle));  // no rocker
  // ... which the JSON says with null, so that every design with a spring has the same keys.
  const nlohmann::json j = nlohmann::json::parse(io::analysisJson(d, a));
  ASSERT_TRUE(j["static"].contains("rocker_angle"));
  EXPECT_TRUE(j["static"]["rocker_angle"].is_null());
  EXPECT_TRUE(j["sweep"][0]["rocker_angle"].is_null());
  EXPECT_NEAR(j["static"]["spring_length"].get<double>(), 8.0, 1e-12);
}

// The parallelogram with a rocker whose arms are equal and perpendicular to a vertical rod on the
// knuckle and to a horizontal spring: the knuckle translates, so at ride height the rod moves
// with the wheel, the rocker turns by travel / arm, and the spring moves as much as the wheel.
Design equalArmRocker() {
  Design d = withRocker(test::parallelogram());
  auto& h = d.hardpoints;
  d.layout.actuation.body = Body::Upright;
  h[P::RodOuter] = {18, 6, -2};
  h[P::RodInner] = {18, 14, -2};
  h[P::RockerAxisA] = {16, 14, -3};
  h[P::RockerAxisB] = {16, 14, -1};
  h[P::SpringRocker] = {16, 16, -2};
  h[P::SpringChassis] = {10, 16, -2};
  d.layout.actuation.rate = 100.0;
  d.analysis.travel = 2.0;  // +-1 in: the 2 in rocker arms turn by some 30 deg
  return d;
}

TEST(Actuation, EqualArmRockerWithTheRodInLineHasRatioOne) {
  const Design d = equalArmRocker();
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.heave().complete());
  EXPECT_NEAR(a.ride()[Metric::MotionRatio], 1.0, 1e-12);
  EXPECT_NEAR(a.ride()[Metric::WheelRate], 100.0, 1e-9);  // rate x ratio^2 with no preload at ride height
  // In jounce the rocker turns positively about axis[0] -> axis[1] (+z) and the spring shortens.
  const SweepPosition& up = a.heave().sweep.positions.back();
  EXPECT_GT(up.metrics[Metric::RockerAngle], 0.0);
  EXPECT_GT(up.metrics[Metric::SpringTravel], 0.0);
}

// A pullrod from the upper arm down to a rocker low on the chassis, its spring horizontal.
Design upperArmPullrod() {
  Design d = withRocker(test::example("fsae_baseline"));
  auto& h = d.hardpoints;
  d.layout.actuation.body = Body::UpperArm;
  h[P::RodOuter] = {22.0, 14.5, -0.8};
  h[P::RodInner] = {9.5, 2.5, -0.8};
  h[P::RockerAxisA] = {8.5, 4.0, -1.8};
  h[P::RockerAxisB] = {8.5, 4.0, 0.2};
  h[P::SpringRocker] = {7.5, 1.0, -0.8};
  h[P::SpringChassis] = {14.0, 1.0, -0.8};
  d.layout.actuation.rate = 150.0;
  d.layout.actuation.preload = 40.0;
  return d;
}

// A coil-over straight from the upright to the chassis, leaning inboard.
Design uprightDirectSpring() {
  Design d = test::example("fsae_baseline");
  auto& h = d.hardpoints;
  d.layout.actuation.kind = ActuationKind::Direct;
  d.layout.actuation.body = Body::Upright;
  h[P::SpringOuter] = {22.5, 8.0, 1.0};
  h[P::SpringChassis] = {12.0, 16.0, 1.0};
  d.points.add(P::SpringOuter);
  d.points.add(P::SpringChassis);
  d.layout.actuation.rate = 120.0;
  d.layout.actuation.preload = 25.0;
  return d;
}

class ActuationSweep : public ::testing::TestWithParam<const char*> {
 protected:
  Design design() const {
    const std::string n = GetParam();
    if (n == "equal_arm_rocker") return equalArmRocker();
    if (n == "upper_arm_pullrod") return upperArmPullrod();
    if (n == "upright_direct_spring") return uprightDirectSpring();
    return test::example(n);
  }
};

TEST_P(ActuationSweep, MotionRatioAndWheelRateMatchFiniteDifferences) {
  // Sweeps with a fine step: the motion ratio is d spring_travel / d travel, the wheel rate
  // d/dtravel of (preload + rate spring_travel) x motion ratio (virtual work).
  Design d = design();
  d.analysis.travel = 2.0;
  d.analysis.steps = 1000;
  const double h = 1.0 / 1000;
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.heave().complete());
  // Every linkage here really drives its spring.
  EXPECT_GT(std::abs(a.ride()[Metric::MotionRatio]), 0.3);
  const auto& ps = a.heave().sweep.positions;
  const ActuationLayout& al = d.layout.actuation;
  for (std::size_t k = 100; k + 100 < ps.size(); k += 100) {
    SCOPED_TRACE(ps[k].at);
    const double ratio_fd = (ps[k + 1].metrics[Metric::SpringTravel] - ps[k - 1].metrics[Metric::SpringTravel]) / (2 * h);
    EXPECT_NEAR(ps[k].metrics[Metric::MotionRatio], ratio_fd, 1e-7);
    auto force_times_ratio = [&](const SweepPosition& p) {
      return (al.preload + *al.rate * p.metrics[Metric::SpringTravel]) * p.metrics[Metric::MotionRatio];
    };
    const double rate_fd = (force_times_ratio(ps[k + 1]) - force_times_ratio(ps[k - 1])) / (2 * h);
    EXPECT_NEAR(ps[k].metrics[Metric::WheelRate], rate_fd, 1e-6 * (1.0 + std::abs(rate_fd)));
    // With no preload at ride height the wheel rate is rate x ratio^2 only where the spring is
    // at its design length; elsewhere the spring force times the ratio's change adds to it.
    const double force = al.preload + *al.rate * ps[k].metrics[Metric::SpringTravel];
    const double ratio_change = (ps[k + 1].metrics[Metric::MotionRatio] - ps[k - 1].metrics[Metric::MotionRatio]) / (2 * h);
    EXPECT_NEAR(ps[k].metrics[Metric::WheelRate],
                *al.rate * std::pow(ps[k].metrics[Metric::MotionRatio], 2) + force * ratio_change,
                1e-6 * std::abs(ps[k].metrics[Metric::WheelRate]));
  }
}

TEST_P(ActuationSweep, VelocityAnalysisMatchesJets) {
  // The closed-form rates and second derivatives against a Jet over the lower-arm angle.
  const Design d = design();
  using J = ceres::Jet<double, 1>;
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  const Corner<J> cj = makeCorner(d.hardpoints.cast<J>(), d.layout);
  for (double angle : {-0.08, 0.0, 0.05}) {
    Pose<double> pose;
    Pose<J> pj;
    ASSERT_EQ(poseAt(c, Inputs<double>{angle, 0.0}, pose), Assembly::Ok);
    ASSERT_EQ(poseAt(cj, Inputs<J>{J(angle, 0), J(0.0)}, pj), Assembly::Ok);
    const PoseRates<double> r = armRates(c, pose);
    EXPECT_NEAR(travelRate(c, pose, r), pj.travel.v[0], 1e-10);
    EXPECT_NEAR(r.spring_rate, pj.spring_length.v[0], 1e-10);
    // Second derivatives: the Jet of the first-order analysis.
    const PoseRates<J> rj = armRates(cj, pj);
    const PoseAccelerations<double> acc = armAccelerations(c, pose, r);
    EXPECT_NEAR(acc.travel_acceleration, travelRate(cj, pj, rj).v[0], 1e-9);
    EXPECT_NEAR(acc.spring_acceleration, rj.spring_rate.v[0], 1e-9);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(acc.epsilon[i], rj.omega[i].v[0], 1e-10);
  }
}

INSTANTIATE_TEST_SUITE_P(Linkages, ActuationSweep, ::testing::Values("fsae_pushrod", "equal_arm_rocker", "upper_arm_pullrod", "upright_direct_spring"), test::ExampleName());

TEST(Actuation, BarTwistIsZeroInHeaveAndAntisymmetricInRoll) {
  const Design d = test::example("fsae_pushrod");
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.result(Motion::Roll) && a.result(Motion::Roll)->complete());
  // Pure heave: both sides at the same pose.
  const Corner<double>& c = a.corner;
  for (const SweepPosition& p : a.heave().sweep.positions)
    EXPECT_EQ(rollMetrics(c, p.pose(), p.pose(), 0.0)[Metric::BarTwist], 0.0);
  const auto& ps = a.result(Motion::Roll)->sweep.positions;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    EXPECT_NEAR(ps[k].metrics[Metric::BarTwist], -ps[ps.size() - 1 - k].metrics[Metric::BarTwist], 1e-9);
    EXPECT_NEAR(ps[k].metrics[Metric::SpringTravelLeft], ps[ps.size() - 1 - k].metrics[Metric::SpringTravelRight], 1e-9);
  }
  EXPECT_NE(ps.back().metrics[Metric::BarTwist], 0.0);
}

TEST(Actuation, RollStiffnessFollowsFromTheWheelRateAndTheBarsTwist) {
  const Design d = test::example("fsae_pushrod");
  const Analysis a = analyze(d);
  const double wheel_rate = a.ride()[Metric::WheelRate];
  const double travel = *a.result(Motion::Roll)->statistic(Metric::TravelLeft, Statistic::Gain);
  const double twist = *a.result(Motion::Roll)->statistic(Metric::BarTwist, Statistic::Gain);
  double springs = 0, bar = 0;
  for (const SummaryItem& i : summaryItems(d, a)) {
    if (i.name == "roll_stiffness_springs") springs = *i.value;
    if (i.name == "roll_stiffness_bar") bar = *i.value;
  }
  EXPECT_NEAR(springs, 2.0 * wheel_rate * travel * travel * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(bar, *d.layout.actuation.bar_rate * twist * twist, 1e-9);
  EXPECT_GT(springs, 100.0);
  EXPECT_GT(bar, 100.0);
}

TEST(Actuation, ASpringThatGoesOverCentreEndsTheSweepWhereItDoes) {
  // Turn the spring's rocker point so that the spring nearly lines up with the rocker's axis:
  // in jounce the spring's motion reverses.
  Design d = test::example("fsae_pushrod");
  const Vec3<double> pivot = d.hardpoints[P::RockerAxisA] * 0.5 + d.hardpoints[P::RockerAxisB] * 0.5;
  d.hardpoints[P::SpringRocker] = pivot + Vec3<double>{-2.6, 0.6, 0.0};
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const Analysis a = analyze(d);
  ASSERT_FALSE(a.heave().complete());
  const auto& limit = a.heave().sweep.high_limit ? a.heave().sweep.high_limit : a.heave().sweep.low_limit;
  ASSERT_TRUE(limit);
  EXPECT_EQ(limit->reach, Reach::SpringOverCentre);
  // At the reported travel the motion ratio is zero.
  const Corner<double>& c = a.corner;
  const TravelSolver solver(c);
  Pose<double> pose;
  const TravelSolution s = solver.solve(limit->reached, solver.rideHeight(), 0.0, &pose);
  ASSERT_EQ(s.reach, Reach::Ok);
  EXPECT_NEAR(armRates(c, pose).spring_rate, 0.0, 1e-6);
}

}  // namespace
}  // namespace slasim
