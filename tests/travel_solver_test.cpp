// The travel solver (include/slasim/travel_solver.hpp) on linkages whose travel, binding and
// reversal are known in closed form: a travel reached normally (Reach::Ok, at the angle
// asin(h / 15) of a parallelogram), a tie rod and an upper arm that cannot reach (the binding
// angle from the link geometry, by an independent bisection or a formula), travels that reverse
// (the parallelogram's arms passing the vertical; unequal arms whose wheel stops falling just
// before the upper arm binds, found by a golden-section search of a hand-written front-view
// solution), the ride-height solve with the rack displaced, and the exact slope against a
// central difference.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "slasim/pose.hpp"
#include "slasim/travel_solver.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

// The parallelogram with its kingpin inclined: the upper arm's pivots and outer joint 2 in
// inboard of the lower's (kingpin (-2, 8) in the front view), arms equal and parallel, and a
// tie rod that is a copy of the lower arm 3 in forward. The knuckle still translates without
// turning, so travel h = 15 sin(alpha) for lower-arm angle alpha; the arms are vertical at
// alpha = 90 deg, where the travel peaks at 15. The upper arm only touches its limit where it is
// parallel to the kingpin (alpha = atan2(8, -2) = 104 deg, and -76 deg in rebound).
Design inclinedParallelogram() {
  Design d = test::parallelogram();
  auto& h = d.hardpoints;
  h[P::UpperFrontInner] = {3, 12, 6};
  h[P::UpperRearInner] = {3, 12, -6};
  h[P::UpperOuter] = {18, 12, 0};
  h[P::TieRodInner] = {5, 4, 3};
  h[P::TieRodOuter] = {20, 4, 3};
  return d;
}

// Unequal arms with fore-aft pivot axes: the lower arm 15 long about (5, 4), the upper 10 long
// about (10, 12), the kingpin 8 long and vertical at design; the tie rod a copy of the lower arm
// 3 in forward (the knuckle only turns in the front view). The upper joint is on a circle of
// radius 10 about (10, 12) and on one of radius 8 about the lower joint P = (5 + 15 cos a,
// 4 + 15 sin a): they part when |P - (10, 12)| = 18, i.e. 314 - 150 cos a - 240 sin a = 324.
Design unequalArms() {
  Design d = test::planarUnequalArms();
  auto& h = d.hardpoints;
  h[P::UpperFrontInner] = {10, 12, 6};
  h[P::UpperRearInner] = {10, 12, -6};
  h[P::UpperOuter] = {20, 12, 0};
  return d;
}

// The rebound angle at which unequalArms() binds: 150 cos a + 240 sin a = R cos(a - phi) = -10.
double unequalArmsBindingAngle() {
  const double r = std::hypot(150.0, 240.0), phi = std::atan2(240.0, 150.0);
  return phi - std::acos(-10.0 / r);
}

// The travel of unequalArms() at lower-arm angle a, in the front view by hand: the upper joint Q
// where the circles of radius 10 about the upper pivot O = (10, 12) and of radius 8 about P
// meet, on the design's side of the line OP; the knuckle turned by the angle of Q - P from the
// vertical; the wheel centre (2, 4) from P in the knuckle; the lowest point of a wheel of radius
// 8 turned by theta is 8 cos(theta) below its centre.
double unequalArmsTravel(double a) {
  const double px = 5 + 15 * std::cos(a), py = 4 + 15 * std::sin(a);
  const double dx = px - 10, dy = py - 12, d = std::hypot(dx, dy);
  const double along = (100 - 64 + d * d) / (2 * d), across = std::sqrt(std::max(0.0, 100 - along * along));
  const double ux = dx / d, uy = dy / d;
  const double qx = 10 + ux * along - uy * across, qy = 12 + uy * along + ux * across;
  const double theta = std::atan2(qy - py, qx - px) - M_PI / 2;  // knuckle turn, counter-clockwise
  const double wy = py + 2 * std::sin(theta) + 4 * std::cos(theta);
  return wy - 8 * std::cos(theta);
}

// Where unequalArmsTravel has its minimum in [lo, hi], by golden-section search.
double unequalArmsLowestAngle(double lo, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 200; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (unequalArmsTravel(a) < unequalArmsTravel(b)) hi = b; else lo = a;
  }
  return 0.5 * (lo + hi);
}

// The parallelogram with the tie rod's inner joint at (12, 8, 3): 8 long instead of 15, so the
// knuckle steers as it rises. It steers about the vertical kingpin, which never moves the wheel
// up or down: travel is still 15 sin(alpha). The tie rod's outer joint turns on a circle of
// radius 3 about the kingpin, in the plane 15 sin(alpha) above the inner joint's; the tie rod
// reaches it while sqrt((15 cos(alpha) - 7)^2 + 3^2) <= 3 + sqrt(8^2 - (15 sin(alpha))^2).
Design shortTieRod() {
  Design d = test::parallelogram();
  d.hardpoints[P::TieRodInner] = {12, 8, 3};
  return d;
}

double shortTieRodGap(double a) {
  const double s = 15 * std::sin(a);
  return std::hypot(15 * std::cos(a) - 7, 3.0) - 3 - std::sqrt(64 - s * s);
}

// The root of shortTieRodGap in (lo, hi), by bisection (independent of the solver).
double shortTieRodBindingAngle() {
  double lo = 0.0, hi = 0.55;
  EXPECT_LT(shortTieRodGap(lo), 0.0);
  EXPECT_GT(shortTieRodGap(hi), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shortTieRodGap(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(TravelSolver, RideHeightOfADesignIsAngleZero) {
  const Design d = test::parallelogram();
  const Corner<double> c = makeCorner(d.hardpoints);
  const TravelSolver solver(c);
  Pose<double> pose;
  const TravelSolution ride = solver.rideHeight(&pose);
  EXPECT_EQ(ride.reach, Reach::Ok);
  EXPECT_EQ(ride.angle, 0.0);
  EXPECT_NEAR(ride.travel, 0.0, 1e-12);
  EXPECT_NEAR(ride.slope, 15.0, 1e-12);  // dh/dalpha = 15 cos(0)
  EXPECT_TRUE(test::near(pose.contact, d.hardpoints[P::ContactPatch], 1e-12));
}

TEST(TravelSolver, ATravelWithinReachIsSolvedExactlyAtItsClosedFormAngle) {
  const Design d = test::parallelogram();
  ASSERT_FALSE(checkGeometry(d.hardpoints));
  const Corner<double> c = makeCorner(d.hardpoints);
  const TravelSolver solver(c);
  const TravelSolution ride = solver.rideHeight();
  for (double h : {3.0, -3.0, 0.5, 10.0, -12.0}) {
    SCOPED_TRACE(h);
    Pose<double> pose;
    PoseRates<double> rates;
    const TravelSolution s = solver.solve(h, ride, 0.0, &pose, &rates);
    EXPECT_EQ(s.reach, Reach::Ok);
    EXPECT_NEAR(s.travel, h, kSolveTolerance);
    EXPECT_NEAR(s.angle, std::asin(h / 15.0), 1e-11);
    EXPECT_NEAR(s.slope, 15.0 * std::cos(s.angle), 1e-9);
    // The pose written is the solution's: the lower joint on its circle at that angle, the
    // contact point h above its ride height and 7 + 15 cos(alpha) out.
    EXPECT_NEAR(pose.travel, h, kSolveTolerance);
    EXPECT_NEAR(wishboneState(pose).lower_outer.y, 4.0 + h, 1e-10);
    EXPECT_NEAR(pose.contact.x, 7.0 + 15.0 * std::cos(s.angle), 1e-10);
    EXPECT_NEAR(travelRate(c, pose, rates), s.slope, 1e-12);
  }
  // From a solution already at the target: that solution, with its exact slope.
  const TravelSolution at3 = solver.solve(3.0, ride, 0.0);
  const TravelSolution again = solver.solve(3.0, at3, at3.angle);
  EXPECT_EQ(again.reach, Reach::Ok);
  EXPECT_EQ(again.angle, at3.angle);
  EXPECT_NEAR(again.slope, 15.0 * std::cos(at3.angle), 1e-9);
  // Stepping on from a previous position (as a sweep does), with a predicted guess.
  const TravelSolution at4 = solver.solve(4.0, at3, at3.angle + 1.0 / at3.slope);
  EXPECT_EQ(at4.reach, Reach::Ok);
  EXPECT_NEAR(at4.angle, std::asin(4.0 / 15.0), 1e-11);
  // Close under the peak, where the slope is small (15 cos(alpha) = 0.55).
  const TravelSolution high = solver.solve(14.99, ride, 0.0);
  EXPECT_EQ(high.reach, Reach::Ok);
  EXPECT_NEAR(high.angle, std::asin(14.99 / 15.0), 1e-9);
}

TEST(TravelSolver, ATieRodThatCannotReachBindsAtTheAngleWhereItPartsFromTheSteeringArm) {
  const Design d = shortTieRod();
  ASSERT_FALSE(checkGeometry(d.hardpoints));
  const Corner<double> c = makeCorner(d.hardpoints);
  const TravelSolver solver(c);
  const double limit_angle = shortTieRodBindingAngle();  // about 0.48 rad
  const double limit = 15.0 * std::sin(limit_angle);     // about 6.9 in
  ASSERT_GT(limit_angle, 0.4);
  ASSERT_LT(limit_angle, 0.5);
  const TravelSolution ride = solver.rideHeight();
  ASSERT_EQ(ride.reach, Reach::Ok);
  // Short of the limit: reached, still at asin(h / 15) (the steering does not lift the wheel).
  const TravelSolution before = solver.solve(limit - 0.01, ride, 0.0);
  EXPECT_EQ(before.reach, Reach::Ok);
  EXPECT_NEAR(before.angle, std::asin((limit - 0.01) / 15.0), 1e-11);
  // Beyond it: the tie rod binds at the limit, angle and travel to the bisection's precision.
  const TravelSolution s = solver.solve(limit + 1.0, ride, 0.0);
  EXPECT_EQ(s.reach, Reach::TieRodCannotReach);
  EXPECT_NEAR(s.angle, limit_angle, 1e-9);
  EXPECT_NEAR(s.travel, limit, 1e-8);
  EXPECT_LE(s.angle, limit_angle + 1e-12);  // the last angle that assembles
  EXPECT_NEAR(s.slope, 15.0 * std::cos(s.angle), 1e-6);
  Pose<double> pose;
  EXPECT_EQ(poseAtAngle(c, s.angle, pose), Assembly::Ok);
  EXPECT_EQ(poseAtAngle(c, limit_angle + 1e-6, pose), Assembly::TieRodCannotReach);
  // Rebound is symmetric (the gap depends on sin^2 and cos): it binds at -limit.
  const TravelSolution down = solver.solve(-limit - 1.0, ride, 0.0);
  EXPECT_EQ(down.reach, Reach::TieRodCannotReach);
  EXPECT_NEAR(down.travel, -limit, 1e-8);
}

TEST(TravelSolver, UnequalArmsReachTheirLowestPointBeforeTheUpperArmBinds) {
  // Near the binding the upper arm and the kingpin come into line and the knuckle turns fast:
  // the wheel's lowest point stops falling at a = -0.5814 (travel -7.414), just before the upper
  // arm parts from the kingpin's sphere at a = -0.5939 (travel -7.212).
  const Design d = unequalArms();
  ASSERT_FALSE(checkGeometry(d.hardpoints));
  const Corner<double> c = makeCorner(d.hardpoints);
  const TravelSolver solver(c);
  const double limit_angle = unequalArmsBindingAngle();
  const double lowest_angle = unequalArmsLowestAngle(-0.59, -0.57);
  ASSERT_NEAR(limit_angle, -0.5939, 1e-4);
  ASSERT_NEAR(lowest_angle, -0.5814, 1e-4);
  // The hand formula is the solver's pose: at a few angles, and the design at 0.
  for (double a : {0.0, -0.3, -0.58, 0.4}) {
    Pose<double> pose;
    ASSERT_EQ(poseAtAngle(c, a, pose), Assembly::Ok);
    EXPECT_NEAR(pose.travel, unequalArmsTravel(a), 1e-12) << a;
  }
  const TravelSolution ride = solver.rideHeight();
  ASSERT_EQ(ride.reach, Reach::Ok);
  // Down from ride height: a travel above the lowest point is reached; below it, the reversal.
  const double lowest = unequalArmsTravel(lowest_angle);
  EXPECT_NEAR(lowest, -7.4144, 1e-4);
  const TravelSolution above = solver.solve(lowest + 0.1, ride, 0.0);
  EXPECT_EQ(above.reach, Reach::Ok);
  EXPECT_NEAR(unequalArmsTravel(above.angle), lowest + 0.1, 1e-10);
  const TravelSolution s = solver.solve(-9.0, ride, 0.0);
  EXPECT_EQ(s.reach, Reach::TravelReverses);
  EXPECT_NEAR(s.angle, lowest_angle, 1e-6);
  EXPECT_NEAR(s.travel, lowest, 1e-10);
  EXPECT_NEAR(s.slope, 0.0, 1e-5);
  // Beyond the lowest point the travel rises again until the upper arm binds: stepping on from
  // a position there toward a higher travel, the solver names the upper arm, at its limit.
  const double past = -0.588;
  TravelSolution from;
  from.angle = past;
  from.travel = unequalArmsTravel(past);
  from.slope = *solver.exactSlope(past);
  ASSERT_LT(from.slope, 0.0);  // the travel rises as the angle falls
  const TravelSolution bound = solver.solve(-7.0, from, past);
  EXPECT_EQ(bound.reach, Reach::UpperArmCannotReach);
  EXPECT_NEAR(bound.angle, limit_angle, 1e-9);
  EXPECT_GE(bound.angle, limit_angle - 1e-12);  // the last angle that assembles
  // Near the limit the upper joint moves as the square root of the angle left: the travel is
  // good to about sqrt(1e-13) of the arm's length.
  EXPECT_NEAR(bound.travel, unequalArmsTravel(limit_angle), 1e-5);
  EXPECT_NEAR(unequalArmsTravel(limit_angle), -7.212, 1e-3);
  // A travel short of the limit on that side is reached, at the angle the hand formula gives it.
  const TravelSolution short_of = solver.solve(-7.3, from, past);
  EXPECT_EQ(short_of.reach, Reach::Ok);
  EXPECT_LT(short_of.angle, past);
  EXPECT_NEAR(unequalArmsTravel(short_of.angle), -7.3, 1e-10);
  Pose<double> pose;
  EXPECT_EQ(poseAtAngle(c, limit_angle - 1e-6, pose), Assembly::UpperArmCannotReach);
  EXPECT_FALSE(solver.exactSlope(limit_angle - 1e-3).has_value());
}

TEST(TravelSolver, ATravelPastTheWheelsHighestPointReportsTheReversal) {
  const Design d = inclinedParallelogram();
  ASSERT_FALSE(checkGeometry(d.hardpoints));
  const Corner<double> c = makeCorner(d.hardpoints);
  const TravelSolver solver(c);
  const TravelSolution ride = solver.rideHeight();
  ASSERT_EQ(ride.reach, Reach::Ok);
  EXPECT_NEAR(ride.slope, 15.0, 1e-12);
  // Below the peak: reached.
  const TravelSolution high = solver.solve(14.9, ride, 0.0);
  EXPECT_EQ(high.reach, Reach::Ok);
  EXPECT_NEAR(high.angle, std::asin(14.9 / 15.0), 1e-10);
  // Past it: the travel reverses at alpha = 90 deg, where it is 15 and its slope 0.
  const TravelSolution s = solver.solve(16.0, ride, 0.0);
  EXPECT_EQ(s.reach, Reach::TravelReverses);
  EXPECT_NEAR(s.angle, M_PI / 2, 1e-6);
  EXPECT_NEAR(s.travel, 15.0, 1e-10);
  EXPECT_NEAR(s.slope, 0.0, 1e-5);
  EXPECT_GE(s.slope, 0.0);  // on the rising side of the peak
  // The same from a position part-way (as a sweep steps).
  const TravelSolution from = solver.solve(12.0, ride, 0.0);
  const TravelSolution again = solver.solve(15.5, from, from.angle + 3.5 / from.slope);
  EXPECT_EQ(again.reach, Reach::TravelReverses);
  EXPECT_NEAR(again.travel, 15.0, 1e-10);
}

TEST(TravelSolver, RideHeightWithTheRackDisplacedPutsTheWheelBackOnTheGround) {
  // Steering about the inclined kingpin lifts the wheel; the ride-height solve moves the arm
  // until the travel is 0 again.
  const Design d = inclinedParallelogram();
  const Corner<double> c = makeCorner(d.hardpoints);
  Pose<double> at_design;
  ASSERT_EQ(poseAt(c, Inputs<double>{0.0, 1.0}, at_design), Assembly::Ok);
  ASSERT_GT(std::abs(at_design.travel), 1e-3);  // the rack alone moves the wheel off the ground
  const TravelSolver solver(c, 1.0);
  EXPECT_EQ(solver.rack(), 1.0);
  Pose<double> pose;
  const TravelSolution ride = solver.rideHeight(&pose);
  EXPECT_EQ(ride.reach, Reach::Ok);
  EXPECT_NEAR(ride.travel, 0.0, kSolveTolerance);
  EXPECT_NE(ride.angle, 0.0);
  EXPECT_NEAR(pose.travel, 0.0, kSolveTolerance);
  Pose<double> check;
  ASSERT_EQ(poseAt(c, Inputs<double>{ride.angle, 1.0}, check), Assembly::Ok);
  EXPECT_NEAR(check.travel, 0.0, kSolveTolerance);
  EXPECT_NEAR(wishboneState(check).tie_rod_inner.x, d.hardpoints[P::TieRodInner].x + 1.0, 1e-15);
  // A rack the tie rod cannot follow: the ride position itself cannot be assembled.
  const TravelSolver far(c, 100.0);
  EXPECT_EQ(far.rideHeight().reach, Reach::TieRodCannotReach);
}

TEST(TravelSolver, ExactSlopeMatchesACentralDifferenceOfTheTravel) {
  const Design d = unequalArms();
  const Corner<double> c = makeCorner(d.hardpoints);
  const TravelSolver solver(c);
  auto travel = [&](double a) {
    Pose<double> p;
    EXPECT_EQ(poseAtAngle(c, a, p), Assembly::Ok);
    return p.travel;
  };
  for (double a : {-0.5, -0.2, 0.0, 0.3, 0.6}) {
    const std::optional<double> slope = solver.exactSlope(a);
    ASSERT_TRUE(slope) << a;
    const double h = 1e-6;
    EXPECT_NEAR(*slope, (travel(a + h) - travel(a - h)) / (2 * h), 1e-6) << a;
  }
}

TEST(TravelSolver, ReachNamesTheLinkThatCannotAssemble) {
  EXPECT_EQ(reachOf(Assembly::Ok), Reach::Ok);
  EXPECT_EQ(reachOf(Assembly::UpperArmCannotReach), Reach::UpperArmCannotReach);
  EXPECT_EQ(reachOf(Assembly::TieRodCannotReach), Reach::TieRodCannotReach);
  EXPECT_EQ(reachOf(Assembly::RodCannotReach), Reach::RodCannotReach);
  EXPECT_EQ(reachOf(Assembly::DropLinkCannotReach), Reach::DropLinkCannotReach);
}

}  // namespace
}  // namespace slasim
