// Analytic special cases, checked against formulas worked out by hand, and the instant
// centres and anti-features checked against an independent construction with Eigen.
#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "slasim/analysis.hpp"
#include "slasim/plausibility.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

using test::parallelogram;

TEST(AnalyticCases, EqualParallelArmsKeepCamberAndToeConstant) {
  const Design d = parallelogram();
  ASSERT_FALSE(checkGeometry(d.hardpoints));
  const Analysis a = test::analyzeDesign(d);
  ASSERT_TRUE(a.heave().sweep.complete());
  for (const SweepPosition& p : a.heave().sweep.positions) {
    EXPECT_NEAR(p.metrics[Metric::Camber], 0.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::Toe], 0.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::Caster], 0.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::KingpinInclination], 0.0, 1e-9);
  }
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::Gain), 0.0, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::MaxAbsChange), 0.0, 1e-9);
}

TEST(AnalyticCases, ParallelArmsRollCentreFollowsTheArmAngle) {
  // Arms at angle alpha: travel h = 15 sin(alpha), C.x = 7 + 15 cos(alpha). The FVIC is at
  // infinity along the arms, so the roll-centre line from C has slope tan(alpha) and crosses
  // the centreline at RCH = -C.x tan(alpha) above the ground through C.
  const Analysis a = test::analyzeDesign(parallelogram());
  for (const SweepPosition& p : a.heave().sweep.positions) {
    const double alpha = std::asin(p.at / 15.0);
    const double cx = 7.0 + 15.0 * std::cos(alpha);
    EXPECT_NEAR(p.pose().contact.x, cx, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::RollCenterHeight], -cx * std::tan(alpha), 1e-9);
    EXPECT_NEAR(p.metrics[Metric::TrackChange], 2.0 * (cx - 22.0), 1e-9);
    EXPECT_FALSE(p.metrics.has(Metric::FvsaLength));  // FVIC at infinity: no finite FVSA length
    EXPECT_NEAR(p.metrics[Metric::ScrubRadius], 2.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::SpindleLength], 2.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::MechanicalTrail], 0.0, 1e-9);
  }
  // Exact gain at ride height: d(-C.x tan(alpha))/dh = -22 / 15.
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, Statistic::Gain), -22.0 / 15.0, 1e-9);
}

// Independent instant axis: solve the two plane equations with Eigen for a point and direction.
struct Line {
  Eigen::Vector3d point, direction;
};

Line instantAxis(const HardPoints<double>& h, const Pose<double>& pose) {
  auto v = [](const Vec3<double>& p) { return Eigen::Vector3d(p.x, p.y, p.z); };
  const Eigen::Vector3d n1 = (v(h[P::UpperRearInner]) - v(h[P::UpperFrontInner])).cross(v(wishboneState(pose).upper_outer) - v(h[P::UpperFrontInner]));
  const Eigen::Vector3d n2 = (v(h[P::LowerRearInner]) - v(h[P::LowerFrontInner])).cross(v(wishboneState(pose).lower_outer) - v(h[P::LowerFrontInner]));
  Eigen::Matrix<double, 2, 3> A;
  A.row(0) = n1.transpose();
  A.row(1) = n2.transpose();
  const Eigen::Vector2d b(n1.dot(v(h[P::UpperFrontInner])), n2.dot(v(h[P::LowerFrontInner])));
  return {A.completeOrthogonalDecomposition().solve(b), n1.cross(n2).normalized()};
}

TEST(AnalyticCases, RearAntiSquatUsesTheWheelCentreAndAntiLiftTheContactPatch) {
  const Design d = test::example("rear_inboard_drive");
  ASSERT_EQ(d.vehicle.drive, Reaction::Inboard);
  ASSERT_EQ(d.vehicle.brakes, Reaction::Outboard);
  const Analysis a = test::analyzeDesign(d);
  for (const SweepPosition& p : a.heave().sweep.positions) {
    const Line axis = instantAxis(d.hardpoints, p.pose());
    const double t = (p.pose().contact.x - axis.point.x()) / axis.direction.x();
    const Eigen::Vector3d svic = axis.point + t * axis.direction;  // the axis meets x = C.x
    // SVIC ahead of the rear wheel and above: tan(theta) positive toward the front.
    const double tan_from_w = (svic.y() - p.pose().wheel_center.y) / (svic.z() - p.pose().wheel_center.z);
    const double tan_from_c = (svic.y() - p.pose().contact.y) / (svic.z() - p.pose().contact.z);
    const double ratio = d.vehicle.wheelbase / d.vehicle.cg_height;
    EXPECT_NEAR(p.metrics[Metric::AntiSquat], tan_from_w * 100.0 * ratio, 1e-8);
    EXPECT_NEAR(p.metrics[Metric::AntiLift], tan_from_c * (100.0 - d.vehicle.brake_bias_front) * ratio, 1e-8);
    EXPECT_FALSE(p.metrics.has(Metric::AntiDive));
    // And the front-view instant centre.
    const double tf = (p.pose().contact.z - axis.point.z()) / axis.direction.z();
    const Eigen::Vector3d fvic = axis.point + tf * axis.direction;
    EXPECT_NEAR(p.metrics[Metric::FvsaLength], p.pose().contact.x - fvic.x(), 1e-8);
    const double slope = (fvic.y() - p.pose().contact.y) / (fvic.x() - p.pose().contact.x);
    EXPECT_NEAR(p.metrics[Metric::RollCenterHeight], -p.pose().contact.x * slope, 1e-8);
  }
  EXPECT_GT(a.ride()[Metric::AntiSquat], 10.0);
  EXPECT_GT(a.ride()[Metric::AntiLift], 10.0);
}

TEST(AnalyticCases, InboardBrakesMoveTheAntiDiveReferenceToTheWheelCentre) {
  Design d = test::example("fsae_improved");
  const Analysis outboard = test::analyzeDesign(d);
  d.vehicle.brakes = Reaction::Inboard;
  const Analysis inboard = test::analyzeDesign(d);
  const Line axis = instantAxis(d.hardpoints, inboard.heave().sweep.ride().pose());
  const Vec3<double> w = d.hardpoints[P::WheelCenter];
  const double cx = d.hardpoints[P::ContactPatch].x;
  const Eigen::Vector3d svic = axis.point + ((cx - axis.point.x()) / axis.direction.x()) * axis.direction;
  const double tan_theta = (svic.y() - w.y) / -(svic.z() - w.z);  // behind a front wheel is -z
  EXPECT_NEAR(inboard.ride()[Metric::AntiDive], tan_theta * 60.0 * 75.0 / 12.0, 1e-8);
  EXPECT_LT(inboard.ride()[Metric::AntiDive], outboard.ride()[Metric::AntiDive]);
  d.vehicle.brakes = Reaction::None;
  EXPECT_FALSE(test::analyzeDesign(d).ride().has(Metric::AntiDive));
}

}  // namespace
}  // namespace slasim

namespace slasim {
namespace {

TEST(AnalyticCases, KinematicRollCentreIsTheGeometricOneForAPlanarLinkageWithoutBumpSteer) {
  // In a planar linkage that does not steer the contact point's knuckle point moves at right
  // angles to the line from C toward the instant centre: both constructions give one point.
  for (const Design& d : {test::parallelogram(), test::planarUnequalArms()}) {
    ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
    const Analysis a = analyze(d);
    ASSERT_TRUE(a.heave().complete());
    for (const SweepPosition& p : a.heave().sweep.positions) {
      EXPECT_NEAR(p.metrics[Metric::Toe], 0.0, 1e-12);  // no bump steer
      EXPECT_NEAR(p.metrics[Metric::KinematicRollCenterHeight], p.metrics[Metric::RollCenterHeight], 1e-9) << d.name << " " << p.at;
    }
    EXPECT_NEAR(*a.statistic(Metric::KinematicRollCenterHeight, Statistic::Gain), *a.statistic(Metric::RollCenterHeight, Statistic::Gain),
                1e-9);
  }
  // With bump steer (the seed's baseline) they part.
  const Analysis b = analyze(test::example("fsae_baseline"));
  EXPECT_GT(std::abs(b.ride()[Metric::KinematicRollCenterHeight] - b.ride()[Metric::RollCenterHeight]), 0.1);
}

}  // namespace
}  // namespace slasim

namespace slasim {
namespace {

TEST(AnalyticCases, AWheelCentreInboardOfTheSteeringAxisHasANegativeSpindleLength) {
  // The parallelogram's vertical kingpin at x = 20 with the wheel 0.5 in inboard of it (a hub
  // motor, a wide kingpin): a warning, not an error, and the knuckle translates without turning,
  // so spindle length and scrub radius are -0.5 at every position.
  Design d = test::parallelogram();
  d.hardpoints[P::WheelCenter] = {19.5, 8, 0};
  d.hardpoints[P::ContactPatch] = {19.5, 0, 0};
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const std::vector<Finding> findings = checkPlausibility(d);
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_FALSE(findings[0].error);
  EXPECT_EQ(findings[0].field, "hardpoints.wheel_center");
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.heave().complete() && a.result(Motion::Roll) && a.result(Motion::Roll)->complete());
  for (const SweepPosition& p : a.heave().sweep.positions) {
    EXPECT_NEAR(p.metrics[Metric::SpindleLength], -0.5, 1e-9) << p.at;
    EXPECT_NEAR(p.metrics[Metric::ScrubRadius], -0.5, 1e-9) << p.at;
    EXPECT_NEAR(p.metrics[Metric::KingpinInclination], 0.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::MechanicalTrail], 0.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::Camber], 0.0, 1e-9);
  }
  // The same corner with the wheel outboard: the opposite sign, the same size.
  d.hardpoints[P::WheelCenter].x = d.hardpoints[P::ContactPatch].x = 20.5;
  EXPECT_TRUE(checkPlausibility(d).empty());
  EXPECT_NEAR(analyze(d).ride()[Metric::SpindleLength], 0.5, 1e-12);

  // Steered about the vertical kingpin, the wheel centre circles it at radius 0.5: still inboard,
  // by 0.5 cos(steer).
  Design s = test::steeringCorner(3.0, 0.0, -1.0, 15.0);
  s.hardpoints[P::WheelCenter] = {19.5, 8, 0};
  s.hardpoints[P::ContactPatch] = {19.5, 0, 0};
  const Analysis sa = analyze(s);
  ASSERT_TRUE(sa.result(Motion::Steer) && sa.result(Motion::Steer)->complete());
  for (const SweepPosition& p : sa.result(Motion::Steer)->sweep.positions) {
    const double steer = p.metrics[Metric::SteerLeft] * M_PI / 180.0;
    EXPECT_NEAR(p.metrics[Metric::SpindleLength], -0.5 * std::cos(steer), 1e-9) << p.at;
    EXPECT_NEAR(p.metrics[Metric::ScrubRadius], -0.5 * std::cos(steer), 1e-9) << p.at;
  }
}

}  // namespace
}  // namespace slasim
