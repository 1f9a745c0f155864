// Invariants of the exact solve: every rigid-link length and every knuckle-fixed distance holds
// at every position to 1e-9, every position sits at its travel exactly, and the branch is
// continuous. Unreachable travel ends the sweep with the binding travel, never NaN.
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;
using V = Vec3<double>;

double dist(const V& a, const V& b) { return norm(a - b); }

// The metrics defined at every heave position of each example, by hand: the corner's fifteen
// (the FVIC is finite in all of them) and the anti-features of its axle: anti-dive for a braked
// front axle; anti-lift and anti-squat for a braked, driven rear axle.
std::set<Metric> definedInHeave(const std::string& example) {
  using M = Metric;
  std::set<M> m = {M::Camber,      M::Toe,         M::Caster,          M::KingpinInclination, M::MechanicalTrail,
                   M::ScrubRadius, M::SpindleLength, M::TrackChange,   M::WheelbaseChange,    M::FvsaLength,
                   M::RollCenterHeight, M::KinematicRollCenterHeight, M::MechanicalTrailWheel, M::ScrubRadiusWheel,
                   M::CamberFrontView};
  if (example == "rear_inboard_drive") {
    m.insert(M::AntiLift);
    m.insert(M::AntiSquat);
  } else {
    m.insert(M::AntiDive);
  }
  return m;
}

class Invariants : public ::testing::TestWithParam<const char*> {};

TEST_P(Invariants, RigidLinksAndKnuckleHoldAtEveryPosition) {
  const Design d = test::example(GetParam());
  const Analysis a = test::analyzeDesign(d);
  const HardPoints<double>& h = d.hardpoints;
  const double tol = 1e-9 * (d.units == Units::Millimetre ? 25.4 : 1.0);
  ASSERT_TRUE(a.heave().sweep.complete());
  for (const SweepPosition& s : a.heave().sweep.positions) {
    const Pose<double>& p = s.pose();
    SCOPED_TRACE(s.at);
    // Arms: outer joints keep their distances to both inner pivots.
    EXPECT_NEAR(dist(wishboneState(p).upper_outer, h[P::UpperFrontInner]), dist(h[P::UpperOuter], h[P::UpperFrontInner]), tol);
    EXPECT_NEAR(dist(wishboneState(p).upper_outer, h[P::UpperRearInner]), dist(h[P::UpperOuter], h[P::UpperRearInner]), tol);
    EXPECT_NEAR(dist(wishboneState(p).lower_outer, h[P::LowerFrontInner]), dist(h[P::LowerOuter], h[P::LowerFrontInner]), tol);
    EXPECT_NEAR(dist(wishboneState(p).lower_outer, h[P::LowerRearInner]), dist(h[P::LowerOuter], h[P::LowerRearInner]), tol);
    EXPECT_NEAR(dist(wishboneState(p).tie_rod_outer, h[P::TieRodInner]), dist(h[P::TieRodOuter], h[P::TieRodInner]), tol);
    // Knuckle: rigid body through the three outer joints, carrying the wheel centre.
    EXPECT_NEAR(dist(wishboneState(p).upper_outer, wishboneState(p).lower_outer), dist(h[P::UpperOuter], h[P::LowerOuter]), tol);
    EXPECT_NEAR(dist(wishboneState(p).tie_rod_outer, wishboneState(p).lower_outer), dist(h[P::TieRodOuter], h[P::LowerOuter]), tol);
    EXPECT_NEAR(dist(wishboneState(p).tie_rod_outer, wishboneState(p).upper_outer), dist(h[P::TieRodOuter], h[P::UpperOuter]), tol);
    for (P joint : {P::LowerOuter, P::UpperOuter, P::TieRodOuter}) {
      const V& now = joint == P::LowerOuter ? wishboneState(p).lower_outer : joint == P::UpperOuter ? wishboneState(p).upper_outer : wishboneState(p).tie_rod_outer;
      EXPECT_NEAR(dist(p.wheel_center, now), dist(h[P::WheelCenter], h[joint]), tol);
      // The spin axis turns with the knuckle: its angle to each knuckle direction is fixed.
      EXPECT_NEAR(dot(p.spin_axis, now - p.wheel_center), dot(a.corner.ride_spin_axis, h[joint] - h[P::WheelCenter]), tol);
    }
    EXPECT_NEAR(norm(p.spin_axis), 1.0, 1e-12);
    // The contact point is on the wheel's centre-plane circle, at its lowest point.
    EXPECT_NEAR(dist(p.contact, p.wheel_center), dist(h[P::ContactPatch], h[P::WheelCenter]), tol);
    EXPECT_NEAR(dot(p.contact - p.wheel_center, p.spin_axis), 0.0, tol);
    // Lowest point: the circle's tangent there is horizontal.
    const V tangent = cross(p.spin_axis, normalized(p.contact - p.wheel_center));
    EXPECT_NEAR(tangent.y, 0.0, 1e-12);
    // Exactly at its travel.
    EXPECT_NEAR(p.contact.y - h[P::ContactPatch].y, s.at, tol);
    EXPECT_NEAR(p.travel, s.at, tol);
    // Exactly the corner's metrics that apply to this vehicle are defined at every heave
    // position (no spring linkage, no steering or roll metrics in heave).
    const std::set<Metric> expected = definedInHeave(GetParam());
    for (int i = 0; i < kMetricCount; ++i) {
      const Metric m = static_cast<Metric>(i);
      EXPECT_EQ(s.metrics.has(m), expected.count(m) == 1) << info(m).name;
    }
    // The simplest metrics straight from the pose, by their definitions: track change twice the
    // contact point's lateral move, wheelbase change the wheel centre's fore-aft move, camber
    // and toe from the spin axis, caster and kingpin inclination from the kingpin in side and
    // front view (degrees, signs as the seed prints them).
    const Pose<double>& ride = a.heave().sweep.ride().pose();
    const double deg = 180.0 / M_PI;
    EXPECT_NEAR(s.metrics[Metric::TrackChange], 2.0 * (p.contact.x - ride.contact.x), tol);
    EXPECT_NEAR(s.metrics[Metric::WheelbaseChange], p.wheel_center.z - h[P::WheelCenter].z, tol);
    EXPECT_NEAR(s.metrics[Metric::Camber], -std::asin(p.spin_axis.y) * deg, 1e-9);
    EXPECT_NEAR(s.metrics[Metric::Toe], std::atan2(p.spin_axis.z, p.spin_axis.x) * deg, 1e-9);
    const V kingpin = wishboneState(p).upper_outer - wishboneState(p).lower_outer;
    EXPECT_NEAR(s.metrics[Metric::Caster], std::atan2(-kingpin.z, kingpin.y) * deg, 1e-9);
    EXPECT_NEAR(s.metrics[Metric::KingpinInclination], std::atan2(-kingpin.x, kingpin.y) * deg, 1e-9);
  }
}

TEST_P(Invariants, BranchIsContinuousWithTheDesign) {
  const Analysis a = test::analyzeDesign(test::example(GetParam()));
  const auto& ps = a.heave().sweep.positions;
  const double step = ps[1].at - ps[0].at;
  for (std::size_t i = 1; i < ps.size(); ++i) {
    EXPECT_LT(dist(wishboneState(ps[i].pose()).upper_outer, wishboneState(ps[i - 1].pose()).upper_outer), 3.0 * step);
    EXPECT_LT(dist(wishboneState(ps[i].pose()).tie_rod_outer, wishboneState(ps[i - 1].pose()).tie_rod_outer), 3.0 * step);
  }
  EXPECT_NEAR(dist(wishboneState(ps[a.heave().sweep.ride_index].pose()).upper_outer, a.corner.design[P::UpperOuter]), 0.0, 1e-12 * 600);
}

INSTANTIATE_TEST_SUITE_P(Examples, Invariants,
                         ::testing::Values("fsae_baseline", "fsae_improved", "fsae_baseline_iso_mm", "rear_inboard_drive"), test::ExampleName());

}  // namespace
}  // namespace slasim

namespace slasim {
namespace {

// The baseline with every coordinate of every point moved by up to +-4 in (a fixed stream of
// pseudo-random numbers; trial t is the t-th design of the stream), its contact patch put back
// on the ground below the wheel centre.
Design scatteredDesign(int trial) {
  const Design base = test::example("fsae_baseline");
  std::uint64_t state = 12345;
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  };
  for (int skip = 0; skip < trial * 3 * kHardPointCount; ++skip) uniform();
  Design d = base;
  for (int i = 0; i < kHardPointCount; ++i)
    for (int axis = 0; axis < 3; ++axis) d.hardpoints.points[i][axis] += 4.0 * uniform();
  d.hardpoints[HardPoint::ContactPatch].y = 0.0;
  d.hardpoints[HardPoint::ContactPatch].z = d.hardpoints[HardPoint::WheelCenter].z;
  return d;
}

constexpr int kScatterTrials = 400;

// Scattered designs: each is rejected by the geometry check (naming the point at fault; none of
// these 400 is), or analyses to a sweep that is complete (51 positions) or ends at a named
// limit beyond its last position. Every position kept sits on the sweep's grid without gaps, at
// its travel, with its links at their lengths, and has the metrics every assembled pose has
// (camber to kingpin inclination, track and wheelbase change) defined.
TEST(Robustness, ScatteredDesignsAreRejectedOrSolvedOrBindAtANamedTravel) {
  const Metric always[] = {Metric::Camber, Metric::Toe, Metric::Caster, Metric::KingpinInclination, Metric::TrackChange,
                           Metric::WheelbaseChange};
  int complete = 0, bound = 0;
  for (int trial = 0; trial < kScatterTrials; ++trial) {
    SCOPED_TRACE(trial);
    const Design d = scatteredDesign(trial);
    if (const std::optional<GeometryProblem> problem = checkGeometry(d.hardpoints)) {
      EXPECT_FALSE(problem->message.empty());
      continue;
    }
    const Analysis a = test::analyzeDesign(d);
    const HardPoints<double>& h = d.hardpoints;
    const Sweep& sweep = a.heave().sweep;
    ASSERT_FALSE(sweep.positions.empty());
    EXPECT_EQ(sweep.ride().at, 0.0);
    const int first = static_cast<int>(std::lround(sweep.positions.front().at / 0.08));
    for (std::size_t k = 0; k < sweep.positions.size(); ++k) {
      const SweepPosition& s = sweep.positions[k];
      const Pose<double>& p = s.pose();
      EXPECT_NEAR(s.at, 0.08 * (first + static_cast<int>(k)), 1e-12);
      EXPECT_NEAR(p.travel, s.at, 1e-9);
      EXPECT_NEAR(dist(wishboneState(p).upper_outer, h[P::UpperFrontInner]), dist(h[P::UpperOuter], h[P::UpperFrontInner]), 1e-9);
      EXPECT_NEAR(dist(wishboneState(p).lower_outer, h[P::LowerRearInner]), dist(h[P::LowerOuter], h[P::LowerRearInner]), 1e-9);
      EXPECT_NEAR(dist(wishboneState(p).upper_outer, wishboneState(p).lower_outer), dist(h[P::UpperOuter], h[P::LowerOuter]), 1e-9);
      EXPECT_NEAR(dist(wishboneState(p).tie_rod_outer, h[P::TieRodInner]), dist(h[P::TieRodOuter], h[P::TieRodInner]), 1e-9);
      for (Metric m : always) EXPECT_TRUE(s.metrics.has(m)) << info(m).name << " at " << s.at;
    }
    if (sweep.complete()) {
      ++complete;
      EXPECT_EQ(sweep.positions.size(), 51u);
      EXPECT_TRUE(a.heave().gains.has(Metric::Camber));
      continue;
    }
    ++bound;
    for (const std::optional<SweepLimit>* limit : {&sweep.low_limit, &sweep.high_limit}) {
      if (!*limit) continue;
      const SweepLimit& l = **limit;
      const bool up = limit == &sweep.high_limit;
      EXPECT_EQ(l.requested, up ? 2.0 : -2.0);
      EXPECT_NE(l.reach, Reach::Ok);
      // Beyond the last position kept that way (to a rounding), short of the end asked for.
      const double last = up ? sweep.positions.back().at : sweep.positions.front().at;
      EXPECT_TRUE(up ? (l.reached >= last - 1e-9 && l.reached < 2.0) : (l.reached <= last + 1e-9 && l.reached > -2.0))
          << l.reached << " after " << last;
    }
  }
  // The scatter reaches both cases (301 complete and 99 that bind, today).
  EXPECT_GT(complete, 100);
  EXPECT_GT(bound, 20);
}

// Near a binding the slope d travel / d angle grows fast; the sweep's quadratic prediction of
// the slope at the next target, 1 / (1 / slope + curvature dh), could change sign, and the
// solver, which takes the way the angle must move from that sign, reported the travel reversing
// at the last position kept: 22 of the scatter's binding sweeps ended so, where a solve straight
// from ride height goes on to the real limit or the whole travel (trial 88: the travel rises
// monotonically to 2 in, the sweep stopped at 0.08 in). A sweep must end where a direct solve
// ends, to the binding's precision (the travel goes as the square root of the angle there).
TEST(Binding, ASweepEndsWhereASolveFromRideHeightEnds) {
  for (int trial = 0; trial < kScatterTrials; ++trial) {
    SCOPED_TRACE(trial);
    const Design d = scatteredDesign(trial);
    if (checkGeometry(d.hardpoints)) continue;
    const Analysis a = test::analyzeDesign(d);
    const TravelSolver solver(a.corner);
    for (const std::optional<SweepLimit>* limit : {&a.heave().sweep.low_limit, &a.heave().sweep.high_limit}) {
      if (!*limit) continue;
      const TravelSolution direct = solver.solve((*limit)->requested, solver.rideHeight(), 0.0);
      EXPECT_EQ(direct.reach, (*limit)->reach);
      EXPECT_NEAR(direct.travel, (*limit)->reached, 1e-6);
    }
  }
}

TEST(Binding, AMonotonicTravelIsNotAReversal) {
  const Design d = scatteredDesign(88);
  ASSERT_FALSE(checkGeometry(d.hardpoints));
  const Analysis a = test::analyzeDesign(d);
  const TravelSolver solver(a.corner);
  const TravelSolution top = solver.solve(2.0, solver.rideHeight(), 0.0);
  ASSERT_EQ(top.reach, Reach::Ok);
  // Independently: the travel rises at every one of 2000 angles from ride height to there.
  double previous = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    Pose<double> pose;
    ASSERT_EQ(poseAtAngle(a.corner, top.angle * i / 2000, pose), Assembly::Ok);
    ASSERT_GT(pose.travel, previous) << i;
    previous = pose.travel;
  }
  EXPECT_FALSE(a.heave().sweep.high_limit) << "ends at " << a.heave().sweep.high_limit->reached;
}

}  // namespace
}  // namespace slasim
