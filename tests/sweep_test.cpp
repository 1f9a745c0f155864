// The sweeps (include/slasim/sweep.hpp): sweepValues; runHeaveSweep, runSteerSweep and
// runRollSweep with their positions sorted, the ride position at 0, every position at its
// requested value of the motion variable (by the pose's travel, and independently by metrics
// that are known in closed form), and the limit recorded where a linkage binds, at the value a
// closed form or a direct solve gives; corneringRollCenters against the seed's construction
// redone from each position's roll-centre height and track change.
//
// Only the public result of a sweep is read (at, metrics, the pose's travel, the limits): the
// linkage's internals are the kinematics tests' business.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "slasim/analysis.hpp"
#include "slasim/sweep.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

Corner<double> cornerOf(const Design& d) { return makeCorner(d.hardpoints, d.layout); }

// The closed-form steered corner of test_support.hpp: a 3 in arm pointing forward, a 14 in tie rod.
Design closedFormSteering() { return test::steeringCorner(3.0, 0.0, 1.0, 14.0); }

Design named(const std::string& name) {
  if (name == "parallelogram") return test::parallelogram();
  if (name == "steering_corner") return closedFormSteering();
  if (name == "planar_unequal_arms") return test::planarUnequalArms();
  return test::example(name);
}

TEST(SweepValues, HalfTheRangeInEqualStepsEachWay) {
  const std::vector<double> v = sweepValues(2.0, 4);
  const std::vector<double> expected = {-2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0};
  EXPECT_EQ(v, expected);
  EXPECT_EQ(sweepValues(3.0, 1), (std::vector<double>{-3.0, 0.0, 3.0}));
  // Any range and count: 2 steps + 1 values, symmetric to the last bit, 0 in the middle, the
  // ends at the range.
  for (int steps : {1, 7, 25, 30}) {
    const double half = 0.1 * steps + 0.0254;
    const std::vector<double> w = sweepValues(half, steps);
    ASSERT_EQ(w.size(), 2u * steps + 1);
    EXPECT_EQ(w[steps], 0.0);
    EXPECT_DOUBLE_EQ(w.front(), -half);  // half * steps / steps: to a rounding
    EXPECT_DOUBLE_EQ(w.back(), half);
    for (int k = 0; k <= 2 * steps; ++k) {
      EXPECT_EQ(w[k], -w[2 * steps - k]);
      if (k > 0) {
        EXPECT_NEAR(w[k] - w[k - 1], half / steps, 1e-14);
      }
    }
  }
}

// Every sweep: sorted strictly, its ride position at exactly 0, each position at its value of
// sweepValues (all of them when complete).
void expectOnItsGrid(const Sweep& s, double half, int steps) {
  ASSERT_FALSE(s.positions.empty());
  ASSERT_LT(s.ride_index, s.positions.size());
  EXPECT_EQ(s.ride().at, 0.0);
  const std::vector<double> grid = sweepValues(half, steps);
  const std::size_t first = static_cast<std::size_t>(steps) - s.ride_index;  // grid index of positions[0]
  ASSERT_LE(first + s.positions.size(), grid.size());
  for (std::size_t k = 0; k < s.positions.size(); ++k) {
    EXPECT_NEAR(s.positions[k].at, grid[first + k], 1e-12) << k;
    if (k > 0) {
      EXPECT_GT(s.positions[k].at, s.positions[k - 1].at);
    }
  }
  if (s.complete()) {
    EXPECT_EQ(s.positions.size(), grid.size());
  }
}

class HeaveSweep : public ::testing::TestWithParam<const char*> {};

TEST_P(HeaveSweep, SortedWithTheRideAtZeroAndEachPositionAtItsTravel) {
  const Design d = named(GetParam());
  const Corner<double> c = cornerOf(d);
  const Sweep s = runHeaveSweep(c, motionParams(d), d.analysis.travel, d.analysis.steps);
  EXPECT_EQ(s.motion, Motion::Heave);
  ASSERT_TRUE(s.complete());
  expectOnItsGrid(s, 0.5 * d.analysis.travel, d.analysis.steps);
  const double tol = 1e-9 * (d.units == Units::Millimetre ? 25.4 : 1.0);
  for (const SweepPosition& p : s.positions) EXPECT_NEAR(p.pose().travel, p.at, tol) << p.at;
  // The ride position is the design itself: no track change there, the wheel centre where it is.
  EXPECT_NEAR(s.ride().metrics[Metric::TrackChange], 0.0, 1e-12);
  EXPECT_NEAR(s.ride().metrics[Metric::WheelbaseChange], 0.0, 1e-12);
  // What analyze() runs is this sweep.
  const Analysis a = test::analyzeDesign(d);
  ASSERT_EQ(a.heave().sweep.positions.size(), s.positions.size());
  for (std::size_t k = 0; k < s.positions.size(); ++k)
    for (int i = 0; i < kMetricCount; ++i) EXPECT_EQ(a.heave().sweep.positions[k].metrics.values[i], s.positions[k].metrics.values[i]);
}

INSTANTIATE_TEST_SUITE_P(Designs, HeaveSweep,
                         ::testing::Values("parallelogram", "planar_unequal_arms", "fsae_baseline", "fsae_baseline_iso_mm",
                                           "fsae_pushrod", "rear_inboard_drive"),
                         test::ExampleName());

TEST(HeaveSweep, TheParallelogramIsAtEachTravelByItsTrackChange) {
  // Independently of the pose's own travel: the contact point of the parallelogram moves on a
  // circle of radius 15, so at travel h the track changes by 2 (15 cos(asin(h / 15)) - 15).
  const Design d = test::parallelogram();
  const Sweep s = runHeaveSweep(cornerOf(d), motionParams(d), d.analysis.travel, d.analysis.steps);
  ASSERT_EQ(s.positions.size(), 61u);
  for (const SweepPosition& p : s.positions)
    EXPECT_NEAR(p.metrics[Metric::TrackChange], 30.0 * (std::sqrt(1.0 - p.at * p.at / 225.0) - 1.0), 1e-10) << p.at;
}

TEST(HeaveSweep, ARackThatCannotAssembleAtRideHeightGivesAnEmptySweepThatSaysWhy) {
  const Design d = test::example("fsae_baseline");
  MotionParams params = motionParams(d);
  params.rack = 30.0;  // far beyond the steering arm
  const Sweep s = runHeaveSweep(cornerOf(d), params, d.analysis.travel, d.analysis.steps);
  EXPECT_TRUE(s.positions.empty());
  EXPECT_FALSE(s.complete());
  ASSERT_TRUE(s.high_limit);
  EXPECT_NE(s.high_limit->reach, Reach::Ok);
  EXPECT_EQ(s.high_limit->reached, 0.0);
  EXPECT_FALSE(s.low_limit);
  // ... and so no cornering roll centre.
  EXPECT_TRUE(corneringRollCenters(cornerOf(d), s).empty());
}

TEST(HeaveSweep, TheParallelogramBindsWhereItsArmsStandUpright) {
  // The arms are 15 in long: the wheel rises at most 15 in and falls at most 15 in. Asked for
  // +-20 in, each direction ends at +-15 in, with the positions up to there kept.
  Design d = test::parallelogram();
  const Sweep s = runHeaveSweep(cornerOf(d), motionParams(d), 40.0, 20);
  ASSERT_TRUE(s.high_limit && s.low_limit);
  EXPECT_EQ(s.high_limit->requested, 20.0);
  EXPECT_EQ(s.low_limit->requested, -20.0);
  EXPECT_EQ(s.high_limit->reach, Reach::TravelReverses);
  EXPECT_EQ(s.low_limit->reach, Reach::TravelReverses);
  EXPECT_NEAR(s.high_limit->reached, 15.0, 1e-6);
  EXPECT_NEAR(s.low_limit->reached, -15.0, 1e-6);
  EXPECT_FALSE(s.high_limit->right);
  expectOnItsGrid(s, 20.0, 20);
  EXPECT_GE(s.positions.back().at, 14.0);
  EXPECT_LE(s.positions.back().at, 15.0);
  EXPECT_LE(s.positions.front().at, -14.0);
  EXPECT_EQ(s.ride_index, static_cast<std::size_t>(std::lround(-s.positions.front().at)));
  for (const SweepPosition& p : s.positions) EXPECT_NEAR(p.pose().travel, p.at, 1e-9);
  // Short of the limit the sweep is complete.
  EXPECT_TRUE(runHeaveSweep(cornerOf(d), motionParams(d), 2.0 * 14.999, 3).complete());
}

// Moved from kinematics_invariants_test.cpp.
TEST(HeaveSweep, UnreachableTravelEndsTheSweepAtTheBindingTravel) {
  Design d = test::example("fsae_baseline");
  d.analysis.travel = 20000.0;  // the seed's "10,000 inches of travel" each way
  d.analysis.steps = 25;
  const Analysis a = test::analyzeDesign(d);
  ASSERT_FALSE(a.heave().sweep.complete());
  ASSERT_TRUE(a.heave().sweep.high_limit && a.heave().sweep.low_limit);
  const SweepLimit& up = *a.heave().sweep.high_limit;
  const SweepLimit& down = *a.heave().sweep.low_limit;
  EXPECT_EQ(up.requested, 10000.0);  // the end asked for
  EXPECT_EQ(down.requested, -10000.0);
  EXPECT_NE(up.reach, Reach::Ok);
  // The binding travels are real numbers of sensible size, beyond every position kept.
  EXPECT_TRUE(std::isfinite(up.reached));
  EXPECT_TRUE(std::isfinite(down.reached));
  EXPECT_GT(up.reached, 0.5);
  EXPECT_LT(up.reached, 30.0);
  EXPECT_LT(down.reached, -0.5);
  EXPECT_GT(down.reached, -30.0);
  EXPECT_EQ(a.heave().sweep.positions.size(), 1u);  // the first step (400 in) is already out of reach
  // Just short of the binding travel the linkage still assembles; just beyond it does not.
  const TravelSolver solver(a.corner);
  const double limit = up.reached;
  EXPECT_EQ(solver.solve(limit - 1e-3, solver.rideHeight(), 0.0).reach, Reach::Ok);
  EXPECT_NE(solver.solve(limit + 1e-3, solver.rideHeight(), 0.0).reach, Reach::Ok);
}

// Moved from kinematics_invariants_test.cpp.
TEST(HeaveSweep, ASweepThatBindsPartWayKeepsThePositionsThatAssemble) {
  Design d = test::example("fsae_baseline");
  const TravelSolver solver(makeCorner(d.hardpoints));
  const double limit = solver.solve(1000.0, solver.rideHeight(), 0.0).travel;
  d.analysis.travel = 2.0 * (limit + 0.5);
  d.analysis.steps = 40;
  const Analysis a = test::analyzeDesign(d);
  ASSERT_TRUE(a.heave().sweep.high_limit);
  EXPECT_NEAR(a.heave().sweep.high_limit->reached, limit, 1e-6);
  EXPECT_GT(a.heave().sweep.positions.size(), 41u);
  EXPECT_LE(a.heave().sweep.positions.back().at, limit);
}

class SteerSweep : public ::testing::TestWithParam<const char*> {};

TEST_P(SteerSweep, SortedWithTheCentreAtZeroAndBothWheelsOnTheGround) {
  const Design d = named(GetParam());
  ASSERT_TRUE(d.steering);
  const SteeringSettings& st = *d.steering;
  const Sweep s = runSteerSweep(cornerOf(d), motionParams(d), st.rack_travel, st.steps, st.c_factor, false);
  EXPECT_EQ(s.motion, Motion::Steer);
  ASSERT_TRUE(s.complete());
  expectOnItsGrid(s, 0.5 * st.rack_travel, st.steps);
  const std::size_t n = s.positions.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Metrics<double>& m = s.positions[k].metrics;
    SCOPED_TRACE(s.positions[k].at);
    // The left corner at rack r on the ride-height ground; the right wheel is the left corner
    // at -r, so its ground holds by the same positions read backwards.
    EXPECT_NEAR(s.positions[k].pose().travel, 0.0, 1e-9);
    EXPECT_EQ(m[Metric::SteerRight], -s.positions[n - 1 - k].metrics[Metric::SteerLeft]);
    EXPECT_NEAR(m[Metric::MeanSteer], 0.5 * (m[Metric::SteerLeft] + m[Metric::SteerRight]), 1e-12);
  }
  // At the centre: no steer, and no Ackermann (there is no inner wheel).
  const Metrics<double>& centre = s.ride().metrics;
  EXPECT_NEAR(centre[Metric::SteerLeft], 0.0, 1e-12);
  EXPECT_NEAR(centre[Metric::SteerRight], 0.0, 1e-12);
  EXPECT_FALSE(centre.has(Metric::Ackermann));
  EXPECT_TRUE(s.positions.back().metrics.has(Metric::Ackermann));
  // The steer grows with the rack one way (positive rack: left turn for these corners).
  for (std::size_t k = 1; k < n; ++k)
    EXPECT_GT(s.positions[k].metrics[Metric::MeanSteer] * s.params.steer.wheel_sign,
              s.positions[k - 1].metrics[Metric::MeanSteer] * s.params.steer.wheel_sign);
}

INSTANTIATE_TEST_SUITE_P(Designs, SteerSweep, ::testing::Values("fsae_baseline", "fsae_pushrod", "steering_corner"),
                         test::ExampleName());

TEST(SteerSweep, OneWayBindingEndsBothWaysAtTheRackTheOtherWheelReaches) {
  // The closed-form corner: kingpin vertical at x = 20, z = 0; a 3 in arm forward at the tie
  // rod's height to (20, 8, 3); a 14 in tie rod along x, its inner joint at (6 + r, 8, 3) at rack
  // r. The tie rod reaches the arm's circle while the inner joint lies within 11 to 17 in of the
  // kingpin, sqrt((14 - r)^2 + 9): the rack binds at 14 - sqrt(280) = -2.733 and at
  // 14 - sqrt(112) = 3.417. Asked for +-3, the left corner binds at -2.733; the right wheel, the
  // left corner at -r, binds there for r = +2.733: both ends stop at +-2.7.
  Design d = closedFormSteering();
  const Sweep s = runSteerSweep(cornerOf(d), motionParams(d), 6.0, 30, std::nullopt, false);
  ASSERT_TRUE(s.low_limit && s.high_limit);
  const double bind = 14.0 - std::sqrt(280.0);
  EXPECT_EQ(s.low_limit->requested, -3.0);
  EXPECT_NEAR(s.low_limit->reached, bind, 1e-9);
  EXPECT_FALSE(s.low_limit->right);
  EXPECT_NE(s.low_limit->reach, Reach::Ok);
  EXPECT_EQ(s.high_limit->requested, 3.0);
  EXPECT_NEAR(s.high_limit->reached, -bind, 1e-9);
  EXPECT_TRUE(s.high_limit->right);
  EXPECT_EQ(s.high_limit->reach, s.low_limit->reach);
  // The positions solved both ways: -2.7 .. 2.7 in steps of 0.1.
  expectOnItsGrid(s, 3.0, 30);
  ASSERT_EQ(s.positions.size(), 55u);
  EXPECT_NEAR(s.positions.front().at, -2.7, 1e-12);
  EXPECT_NEAR(s.positions.back().at, 2.7, 1e-12);
  // Just inside the binding rack the sweep is complete; just outside, not.
  EXPECT_TRUE(runSteerSweep(cornerOf(d), motionParams(d), 2.0 * (-bind - 1e-6), 1, std::nullopt, false).complete());
  EXPECT_FALSE(runSteerSweep(cornerOf(d), motionParams(d), 2.0 * (-bind + 1e-6), 1, std::nullopt, false).complete());
  // Through the far binding at 3.417 as well: both directions bind on the left corner.
  const Sweep far = runSteerSweep(cornerOf(d), motionParams(d), 8.0, 8, std::nullopt, false);
  ASSERT_TRUE(far.low_limit && far.high_limit);
  EXPECT_NEAR(far.low_limit->reached, bind, 1e-9);
  EXPECT_FALSE(far.low_limit->right);
  EXPECT_NEAR(far.high_limit->reached, 14.0 - std::sqrt(112.0), 1e-9);
  EXPECT_FALSE(far.high_limit->right);
}

TEST(SteerSweep, TheSteeringWheelAngleIsTheRackOverTheCFactor) {
  // 3.5 in of rack per pinion turn: 360 / 3.5 deg of steering wheel per inch of rack.
  const Design d = test::example("fsae_baseline");
  const Sweep s = runSteerSweep(cornerOf(d), motionParams(d), d.steering->rack_travel, d.steering->steps, 3.5, false);
  for (const SweepPosition& p : s.positions)
    EXPECT_NEAR(std::abs(p.metrics[Metric::SteeringWheelAngle]), std::abs(p.at) * 360.0 / 3.5, 1e-9) << p.at;
  // Without a c_factor there is neither angle nor ratio.
  const Sweep none = runSteerSweep(cornerOf(d), motionParams(d), d.steering->rack_travel, d.steering->steps, std::nullopt, false);
  EXPECT_FALSE(none.ride().metrics.has(Metric::SteeringWheelAngle));
  EXPECT_FALSE(none.ride().metrics.has(Metric::SteeringRatio));
}

class RollSweepUnit : public ::testing::TestWithParam<const char*> {};

TEST_P(RollSweepUnit, SortedWithNoRollAtZeroAndEqualAndOppositeTravel) {
  const Design d = named(GetParam());
  const Sweep s = runRollSweep(cornerOf(d), motionParams(d), d.analysis.roll, d.analysis.roll_steps);
  EXPECT_EQ(s.motion, Motion::Roll);
  ASSERT_TRUE(s.complete());
  expectOnItsGrid(s, d.analysis.roll, d.analysis.roll_steps);
  const double tol = 1e-9 * (d.units == Units::Millimetre ? 25.4 : 1.0);
  for (const SweepPosition& p : s.positions) {
    EXPECT_NEAR(p.metrics[Metric::TravelLeft] + p.metrics[Metric::TravelRight], 0.0, tol) << p.at;
    EXPECT_NEAR(p.pose().travel, p.metrics[Metric::TravelLeft], tol) << p.at;
  }
  EXPECT_NEAR(s.ride().metrics[Metric::TravelLeft], 0.0, tol);
  EXPECT_NEAR(s.ride().metrics[Metric::RollCenterLateral], 0.0, tol);
}

INSTANTIATE_TEST_SUITE_P(Designs, RollSweepUnit,
                         ::testing::Values("parallelogram", "fsae_baseline", "fsae_baseline_iso_mm", "fsae_pushrod",
                                           "rear_inboard_drive"),
                         test::ExampleName());

TEST(RollSweepUnit, TheParallelogramsGroundIsAtEachRollAngle) {
  // The parallelogram's wheel stays upright in the body, so its lowest point on any ground is
  // straight below the wheel centre: the contact points (22 + track change, travel) of the two
  // wheels (the right one mirrored) lie on a line of slope -tan(roll) in body axes.
  Design d = test::parallelogram();
  d.analysis.roll = 6.0;
  d.analysis.roll_steps = 6;
  const Sweep s = runRollSweep(cornerOf(d), motionParams(d), d.analysis.roll, d.analysis.roll_steps);
  ASSERT_TRUE(s.complete());
  ASSERT_EQ(s.positions.size(), 13u);
  for (const SweepPosition& p : s.positions) {
    const Metrics<double>& m = p.metrics;
    const double width = (22.0 + m[Metric::TrackChangeLeft]) + (22.0 + m[Metric::TrackChangeRight]);
    const double rise = m[Metric::TravelLeft] - m[Metric::TravelRight];
    EXPECT_NEAR(rise / width, -std::tan(p.at * M_PI / 180.0), 1e-10) << p.at;
    // Upright wheels: camber to the ground is the roll itself, of the opposite sign on the left.
    EXPECT_NEAR(m[Metric::CamberGroundLeft], -p.at, 1e-9);
  }
}

TEST(RollSweepUnit, TheParallelogramRollsByItsArmsAngleInClosedForm) {
  // The parallelogram rolls by its arms' angle alpha, one wheel in jounce and one in rebound by
  // 15 sin(alpha): the contact points lie 2 (7 + 15 cos(alpha)) apart, so
  // tan(roll) = 15 sin(alpha) / (7 + 15 cos(alpha)), up to the arms upright at atan(15 / 7) = 65.02 deg.
  Design d = test::parallelogram();
  const Sweep s = runRollSweep(cornerOf(d), motionParams(d), 64.0, 8);
  ASSERT_TRUE(s.complete());
  for (const SweepPosition& p : s.positions) {
    const double target = std::tan(std::abs(p.at) * M_PI / 180.0);
    double lo = 0.0, hi = M_PI / 2;  // the ratio rises with alpha on [0, 90 deg]
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (15.0 * std::sin(mid) / (7.0 + 15.0 * std::cos(mid)) < target ? lo : hi) = mid;
    }
    const double travel = 15.0 * std::sin(0.5 * (lo + hi));
    // Left side up (roll > 0): the left wheel in rebound.
    EXPECT_NEAR(p.metrics[Metric::TravelLeft], p.at > 0 ? -travel : travel, 1e-9) << p.at;
  }
}

TEST(RollSweepUnit, ARollBeyondReachIsRecordedOnEachSide) {
  // The pushrod's rocker linkage cannot follow 44 deg of roll: each direction ends at a recorded
  // limit, the mirror image of the other, beyond the positions kept; just short of it the sweep
  // is complete, just beyond it is not.
  const Design d = test::example("fsae_pushrod");
  const Sweep s = runRollSweep(cornerOf(d), motionParams(d), 44.0, 22);
  ASSERT_TRUE(s.low_limit && s.high_limit);
  EXPECT_EQ(s.high_limit->requested, 44.0);
  EXPECT_EQ(s.low_limit->requested, -44.0);
  EXPECT_NE(s.high_limit->reach, Reach::Ok);
  EXPECT_GE(s.high_limit->reached, s.positions.back().at);
  EXPECT_LT(s.high_limit->reached, s.positions.back().at + 2.0);  // within a step of the last kept
  EXPECT_NEAR(s.low_limit->reached, -s.high_limit->reached, 1e-6);
  EXPECT_NE(s.low_limit->right, s.high_limit->right);
  expectOnItsGrid(s, 44.0, 22);
  const double bind = s.high_limit->reached;
  EXPECT_TRUE(runRollSweep(cornerOf(d), motionParams(d), bind - 1e-3, 22).complete());
  const Sweep beyond = runRollSweep(cornerOf(d), motionParams(d), bind + 1e-3, 22);
  ASSERT_TRUE(beyond.high_limit);
  EXPECT_NEAR(beyond.high_limit->reached, bind, 1e-6);
}

// The seed's cornering roll centre, redone from the metrics alone: the line from a contact point
// toward its FVIC crosses the centreline RCH above the contact point, and the contact point sits
// at (X0 + track change / 2, h) for the ride contact's X0. The left corner at jounce h gives
// y = h + R_l - (R_l / x_l) x; the right at rebound h, mirrored, y = -h + R_r + (R_r / x_r) x.
struct Crossing {
  double lateral, height;
};

Crossing seedConstruction(const SweepPosition& jounce, const SweepPosition& rebound, double x0) {
  const double h = jounce.at;
  const double rl = jounce.metrics[Metric::RollCenterHeight], rr = rebound.metrics[Metric::RollCenterHeight];
  const double xl = x0 + 0.5 * jounce.metrics[Metric::TrackChange], xr = x0 + 0.5 * rebound.metrics[Metric::TrackChange];
  const double x = (2.0 * h + rl - rr) / (rl / xl + rr / xr);
  return {x, h + rl - rl / xl * x};
}

class CorneringRollCentre : public ::testing::TestWithParam<const char*> {};

TEST_P(CorneringRollCentre, IsTheSeedsConstructionAtEachTravel) {
  const Design d = named(GetParam());
  const Corner<double> c = cornerOf(d);
  const Sweep s = runHeaveSweep(c, motionParams(d), d.analysis.travel, d.analysis.steps);
  const std::vector<CorneringRollCenter> rc = corneringRollCenters(c, s);
  const double x0 = d.hardpoints[P::ContactPatch].x;
  ASSERT_EQ(rc.size(), static_cast<std::size_t>(d.analysis.steps) + 1);
  for (std::size_t k = 0; k < rc.size(); ++k) {
    const SweepPosition& up = s.positions[s.ride_index + k];
    const SweepPosition& down = s.positions[s.ride_index - k];
    SCOPED_TRACE(up.at);
    EXPECT_EQ(rc[k].travel, up.at);
    EXPECT_NEAR(rc[k].roll_angle, std::atan(up.at / x0) * 180.0 / M_PI, 1e-12);
    ASSERT_TRUE(rc[k].defined);
    const Crossing expected = seedConstruction(up, down, x0);
    EXPECT_NEAR(rc[k].lateral, expected.lateral, 1e-9);
    EXPECT_NEAR(rc[k].height, expected.height, 1e-9);
  }
  // No travel: both lines are mirror images and cross on the centreline at the roll centre.
  EXPECT_NEAR(rc.front().lateral, 0.0, 1e-12);
  EXPECT_NEAR(rc.front().height, s.ride().metrics[Metric::RollCenterHeight], 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Designs, CorneringRollCentre,
                         ::testing::Values("planar_unequal_arms", "fsae_baseline", "fsae_improved", "rear_inboard_drive"),
                         test::ExampleName());

TEST(CorneringRollCentre, ParallelArmsGiveParallelLinesAndNoCentre) {
  // Both lines run along the arms: the left at angle alpha from (22 + ..., h), the mirrored
  // right one at alpha too from (-22 - ..., -h). Parallel (or, with no travel, one line).
  const Design d = test::parallelogram();
  const Corner<double> c = cornerOf(d);
  const std::vector<CorneringRollCenter> rc = corneringRollCenters(c, runHeaveSweep(c, motionParams(d), 6.0, 30));
  ASSERT_EQ(rc.size(), 31u);
  for (const CorneringRollCenter& r : rc) EXPECT_FALSE(r.defined) << r.travel;
  EXPECT_NEAR(rc.back().travel, 3.0, 1e-12);
  EXPECT_NEAR(rc.back().roll_angle, std::atan(3.0 / 22.0) * 180.0 / M_PI, 1e-12);
}

TEST(CorneringRollCentre, OnlyTheTravelsReachedBothWays) {
  // Asked for +-30 in, the unequal arms bind both ways: the construction pairs jounce h with
  // rebound h, so it stops at the travel reached both ways.
  Design d = test::planarUnequalArms();
  const Corner<double> c = cornerOf(d);
  const Sweep s = runHeaveSweep(c, motionParams(d), 60.0, 30);  // +-30 in: both ways bind
  ASSERT_FALSE(s.complete());
  const std::size_t both = std::min(s.ride_index, s.positions.size() - 1 - s.ride_index);
  const std::vector<CorneringRollCenter> rc = corneringRollCenters(c, s);
  ASSERT_EQ(rc.size(), both + 1);
  EXPECT_EQ(rc.back().travel, s.positions[s.ride_index + both].at);
}

}  // namespace
}  // namespace slasim
