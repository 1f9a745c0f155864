// The corner's trail and scrub in the steered wheel's own ground axes and its camber in the
// front view (mechanical_trail_wheel, scrub_radius_wheel, camber_front_view): worked out here
// from a solved pose's points, by construction, at a steered position of a shipped example;
// equal to their chassis-axis twins without toe; and a target on one of them read and evaluated.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/targets_reader.hpp"
#include "slasim/objective.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

struct Point {
  double x, y, z;
};
Point operator-(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dotOf(const Point& a, const Point& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point crossOf(const Point& a, const Point& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Point unit(const Point& a) {
  const double n = std::sqrt(dotOf(a, a));
  return {a.x / n, a.y / n, a.z / n};
}
Point pointOf(const Vec3<double>& v) { return {v.x, v.y, v.z}; }

struct WheelAxes {
  double trail, scrub, camber;  // length, length, deg
};

// By construction from a pose's points, in the slasim frame of the left corner (x outboard, y up,
// z forward): the steering axis through the two ball joints cut by the level ground through the
// contact point; the tyre's heading as the line the wheel plane and the ground share, pointed
// forward; its lateral axis square to that on the ground, pointed outboard; the wheel plane cut
// by the transverse plane through the wheel centre, that line's lean from vertical.
WheelAxes byConstruction(const Pose<double>& pose) {
  const Point lower = pointOf(wishboneState(pose).lower_outer), upper = pointOf(wishboneState(pose).upper_outer);
  const Point contact = pointOf(pose.contact), spin = pointOf(pose.spin_axis);
  const Point up{0, 1, 0}, forward{0, 0, 1};
  // The steering axis's ground point: lower + t (upper - lower) at the contact point's height.
  const double t = (contact.y - lower.y) / (upper.y - lower.y);
  const Point ground{lower.x + t * (upper.x - lower.x), contact.y, lower.z + t * (upper.z - lower.z)};
  // The wheel plane (normal `spin`) meets the ground (normal `up`) along spin x up; forward is
  // the sense with a positive z (every wheel here points within 90 degrees of straight ahead).
  Point heading = unit(crossOf(spin, up));
  if (heading.z < 0) heading = {-heading.x, -heading.y, -heading.z};
  Point lateral = unit(crossOf(heading, up));  // on the ground, square to the heading
  if (dotOf(lateral, spin) < 0) lateral = {-lateral.x, -lateral.y, -lateral.z};
  const Point offset = ground - contact;  // contact patch to the axis's ground point
  // The wheel plane in the transverse plane: along spin x forward; its upward sense, and how far
  // it leans outboard (+x) from vertical.
  Point trace = unit(crossOf(spin, forward));
  if (trace.y < 0) trace = {-trace.x, -trace.y, -trace.z};
  return {dotOf(offset, heading), -dotOf(offset, lateral), std::atan2(trace.x, trace.y) * 180.0 / M_PI};
}

// The baseline with 3 in of rack each way: about 25 degrees of lock on the left wheel at the
// rack's positive end (its steering arm is shorter than the seed's rack travel makes use of).
Design steeredBaseline() {
  Design d = test::example("fsae_baseline");
  d.steering->rack_travel = 3.0;
  d.steering->steps = 12;
  return d;
}

TEST(WheelAxesMetrics, AtASteeredPositionTheyAreTheirConstructions) {
  const Design d = steeredBaseline();
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.result(Motion::Steer) && a.result(Motion::Steer)->complete());
  const Sweep& steer = a.result(Motion::Steer)->sweep;
  int checked = 0;
  for (double rack : {1.5, 1.25, -1.25, -1.5}) {
    SCOPED_TRACE(rack);
    const SweepPosition& p = test::at(steer, rack);
    const Metrics<double>& m = p.metrics;
    // A wheel well steered, 20 to 30 degrees each way.
    EXPECT_GE(std::abs(m[Metric::SteerLeft]), 20.0);
    EXPECT_LE(std::abs(m[Metric::SteerLeft]), 30.0);
    const WheelAxes w = byConstruction(p.state.left);
    ASSERT_TRUE(m.has(Metric::MechanicalTrailWheel) && m.has(Metric::ScrubRadiusWheel) && m.has(Metric::CamberFrontView));
    EXPECT_NEAR(m[Metric::MechanicalTrailWheel], w.trail, 1e-9);
    EXPECT_NEAR(m[Metric::ScrubRadiusWheel], w.scrub, 1e-9);
    EXPECT_NEAR(m[Metric::CamberFrontView], w.camber, 1e-9);
    // Not their chassis-axis twins there: the steer turns the offset and tilts the front view.
    EXPECT_GT(std::abs(m[Metric::MechanicalTrailWheel] - m[Metric::MechanicalTrail]), 0.05);
    EXPECT_GT(std::abs(m[Metric::ScrubRadiusWheel] - m[Metric::ScrubRadius]), 0.01);
    EXPECT_GT(std::abs(m[Metric::CamberFrontView] - m[Metric::Camber]), 0.05);
    // A rotation on the ground keeps the offset's length; the front view stretches camber's
    // tangent by 1 / cos(toe) (the spin axis is (cos c cos t, -sin c, cos c sin t)).
    EXPECT_NEAR(std::hypot(m[Metric::MechanicalTrailWheel], m[Metric::ScrubRadiusWheel]),
                std::hypot(m[Metric::MechanicalTrail], m[Metric::ScrubRadius]), 1e-9);
    const double deg = M_PI / 180.0;
    EXPECT_NEAR(std::tan(m[Metric::CamberFrontView] * deg), std::tan(m[Metric::Camber] * deg) / std::cos(m[Metric::Toe] * deg),
                1e-12);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
  // The left wheel toed in by 26 degrees: the steering axis meets the ground behind the contact
  // point in chassis axes but ahead of it along the tyre.
  const Metrics<double>& lock = test::at(steer, -1.5).metrics;
  EXPECT_LT(lock[Metric::MechanicalTrail], -0.1);
  EXPECT_GT(lock[Metric::MechanicalTrailWheel], 0.05);
  // In heave at the rack's centre too (the baseline's bump steer turns the wheel a little).
  for (const SweepPosition& p : a.heave().sweep.positions) {
    const WheelAxes w = byConstruction(p.pose());
    EXPECT_NEAR(p.metrics[Metric::MechanicalTrailWheel], w.trail, 1e-9) << p.at;
    EXPECT_NEAR(p.metrics[Metric::ScrubRadiusWheel], w.scrub, 1e-9) << p.at;
    EXPECT_NEAR(p.metrics[Metric::CamberFrontView], w.camber, 1e-9) << p.at;
  }
}

TEST(WheelAxesMetrics, WithoutToeTheyAreTheirChassisAxisTwins) {
  // The planar unequal arms with the upper ball joint 1 in rearward (caster, so trail): the
  // knuckle turns only about the fore-aft axis (its lower ball joint and tie rod end move as one
  // arm), so toe stays 0 while camber, trail and scrub change over the travel.
  Design d = test::planarUnequalArms();
  d.hardpoints[P::UpperOuter].z = -1.0;
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.heave().complete());
  double largest_camber = 0.0;
  for (const SweepPosition& p : a.heave().sweep.positions) {
    SCOPED_TRACE(p.at);
    const Metrics<double>& m = p.metrics;
    ASSERT_NEAR(m[Metric::Toe], 0.0, 1e-12);
    EXPECT_GT(m[Metric::MechanicalTrail], 0.1);
    EXPECT_GT(m[Metric::ScrubRadius], 0.1);
    EXPECT_NEAR(m[Metric::MechanicalTrailWheel], m[Metric::MechanicalTrail], 1e-12);
    EXPECT_NEAR(m[Metric::ScrubRadiusWheel], m[Metric::ScrubRadius], 1e-12);
    EXPECT_NEAR(m[Metric::CamberFrontView], m[Metric::Camber], 1e-12);
    largest_camber = std::max(largest_camber, std::abs(m[Metric::Camber]));
  }
  EXPECT_GT(largest_camber, 1.0);
  // The baseline at its design position: no steer, its static toe and camber 0.
  const Design b = test::example("fsae_baseline");
  const Metrics<double>& ride = analyze(b).heave().sweep.ride().metrics;
  ASSERT_NEAR(ride[Metric::Toe], 0.0, 1e-12);
  EXPECT_NEAR(ride[Metric::MechanicalTrailWheel], ride[Metric::MechanicalTrail], 1e-12);
  EXPECT_NEAR(ride[Metric::ScrubRadiusWheel], ride[Metric::ScrubRadius], 1e-12);
  EXPECT_NEAR(ride[Metric::CamberFrontView], ride[Metric::Camber], 1e-12);
}

TEST(WheelAxesMetrics, TargetsOnThemAreReadAndEvaluated) {
  const Design d = steeredBaseline();
  const nlohmann::json j = nlohmann::json::parse(R"({
    "units": "in", "frame": "slasim",
    "variables": [ { "point": "upper_outer", "axis": "z", "range": 0.5 } ],
    "targets": [
      { "motion": "steer", "metric": "mechanical_trail_wheel", "statistic": "min", "window": [1.0, 1.5], "min": 0.2 },
      { "motion": "steer", "metric": "scrub_radius_wheel", "statistic": "max", "max": 1.0 },
      { "motion": "steer", "metric": "camber_front_view", "statistic": "slope", "window": [0.5, 1.5], "value": -1.0, "tolerance": 0.1 },
      { "metric": "camber_front_view", "statistic": "gain", "value": -1.2, "tolerance": 0.05 } ] })");
  const Problem p = io::parseProblem(d, j.dump(), "t.json");
  ASSERT_EQ(p.targets.size(), 4u);
  EXPECT_EQ(p.targets[0].motion, Motion::Steer);
  EXPECT_EQ(p.targets[0].metric, Metric::MechanicalTrailWheel);
  EXPECT_EQ(p.targets[0].label(), "steer.mechanical_trail_wheel.min [1, 1.5]");
  EXPECT_EQ(p.targets[1].metric, Metric::ScrubRadiusWheel);
  EXPECT_EQ(p.targets[2].metric, Metric::CamberFrontView);
  EXPECT_EQ(p.targets[3].motion, Motion::Heave);
  EXPECT_EQ(p.targets[3].ref().unit(Units::Inch), "deg/in");
  // Evaluated at the design: the statistics of the analysis's curves.
  const std::vector<double> x = p.start();
  TargetValues<double> v;
  ASSERT_EQ(evaluateTargets(p, x.data(), v), Feasibility::Ok);
  ASSERT_EQ(v.statistics.size(), 4u);
  const Analysis a = analyze(d);
  const MotionResult& steer = *a.result(Motion::Steer);
  double lowest = 1e300, highest = -1e300;
  for (const SweepPosition& q : steer.sweep.positions) {
    if (q.at >= 1.0 - 1e-12) lowest = std::min(lowest, q.metrics[Metric::MechanicalTrailWheel]);
    highest = std::max(highest, q.metrics[Metric::ScrubRadiusWheel]);
  }
  EXPECT_NEAR(v.statistics[0], lowest, 1e-9);
  EXPECT_NEAR(v.statistics[1], highest, 1e-9);
  EXPECT_NEAR(v.statistics[2], *steer.statistic(Metric::CamberFrontView, Statistic::Slope, Window{0.5, 1.5}), 1e-9);
  EXPECT_NEAR(v.statistics[3], *a.statistic(Metric::CamberFrontView, Statistic::Gain), 1e-9);
  // At ride height without toe the heave gain of the front-view camber is camber's own.
  EXPECT_NEAR(v.statistics[3], *a.statistic(Metric::Camber, Statistic::Gain), 1e-9);
}

}  // namespace
}  // namespace slasim
