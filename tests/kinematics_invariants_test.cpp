// Invariants of the exact solve: every rigid-link length and every knuckle-fixed distance holds
// at every position to 1e-9, every position sits at its travel exactly, and the branch is
// continuous. Unreachable travel ends the sweep with the binding travel, never NaN.
#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;
using V = Vec3<double>;

double dist(const V& a, const V& b) { return norm(a - b); }

class Invariants : public ::testing::TestWithParam<const char*> {};

TEST_P(Invariants, RigidLinksAndKnuckleHoldAtEveryPosition) {
  const Design d = test::example(GetParam());
  const Analysis a = test::analyzeDesign(d);
  const HardPoints<double>& h = d.hardpoints;
  const double tol = 1e-9 * (d.units == Units::Millimetre ? 25.4 : 1.0);
  ASSERT_TRUE(a.heave.sweep.complete());
  for (const SweepPosition& s : a.heave.sweep.positions) {
    const Pose<double>& p = s.pose();
    SCOPED_TRACE(s.at);
    // Arms: outer joints keep their distances to both inner pivots.
    EXPECT_NEAR(dist(p.upper_outer, h[P::UpperFrontInner]), dist(h[P::UpperOuter], h[P::UpperFrontInner]), tol);
    EXPECT_NEAR(dist(p.upper_outer, h[P::UpperRearInner]), dist(h[P::UpperOuter], h[P::UpperRearInner]), tol);
    EXPECT_NEAR(dist(p.lower_outer, h[P::LowerFrontInner]), dist(h[P::LowerOuter], h[P::LowerFrontInner]), tol);
    EXPECT_NEAR(dist(p.lower_outer, h[P::LowerRearInner]), dist(h[P::LowerOuter], h[P::LowerRearInner]), tol);
    EXPECT_NEAR(dist(p.tie_rod_outer, h[P::TieRodInner]), dist(h[P::TieRodOuter], h[P::TieRodInner]), tol);
    // Knuckle: rigid body through the three outer joints, carrying the wheel centre.
    EXPECT_NEAR(dist(p.upper_outer, p.lower_outer), dist(h[P::UpperOuter], h[P::LowerOuter]), tol);
    EXPECT_NEAR(dist(p.tie_rod_outer, p.lower_outer), dist(h[P::TieRodOuter], h[P::LowerOuter]), tol);
    EXPECT_NEAR(dist(p.tie_rod_outer, p.upper_outer), dist(h[P::TieRodOuter], h[P::UpperOuter]), tol);
    for (P joint : {P::LowerOuter, P::UpperOuter, P::TieRodOuter}) {
      const V& now = joint == P::LowerOuter ? p.lower_outer : joint == P::UpperOuter ? p.upper_outer : p.tie_rod_outer;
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
    for (int i = 0; i < kMetricCount; ++i)
      if (s.metrics.defined[i]) {
        EXPECT_TRUE(std::isfinite(s.metrics.values[i]));
      }
  }
}

TEST_P(Invariants, BranchIsContinuousWithTheDesign) {
  const Analysis a = test::analyzeDesign(test::example(GetParam()));
  const auto& ps = a.heave.sweep.positions;
  const double step = ps[1].at - ps[0].at;
  for (std::size_t i = 1; i < ps.size(); ++i) {
    EXPECT_LT(dist(ps[i].pose().upper_outer, ps[i - 1].pose().upper_outer), 3.0 * step);
    EXPECT_LT(dist(ps[i].pose().tie_rod_outer, ps[i - 1].pose().tie_rod_outer), 3.0 * step);
  }
  EXPECT_NEAR(dist(ps[a.heave.sweep.ride_index].pose().upper_outer, a.corner.design[P::UpperOuter]), 0.0, 1e-12 * 600);
}

INSTANTIATE_TEST_SUITE_P(Examples, Invariants,
                         ::testing::Values("fsae_baseline", "fsae_improved", "fsae_baseline_iso_mm", "rear_inboard_drive"));

TEST(Binding, UnreachableTravelEndsTheSweepAtTheBindingTravel) {
  Design d = test::example("fsae_baseline");
  d.analysis.travel = 20000.0;  // the seed's "10,000 inches of travel" each way
  d.analysis.steps = 25;
  const Analysis a = test::analyzeDesign(d);
  ASSERT_FALSE(a.heave.sweep.complete());
  ASSERT_TRUE(a.heave.sweep.high_limit && a.heave.sweep.low_limit);
  const SweepLimit& up = *a.heave.sweep.high_limit;
  const SweepLimit& down = *a.heave.sweep.low_limit;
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
  EXPECT_EQ(a.heave.sweep.positions.size(), 1u);  // the first step (400 in) is already out of reach
  // Just short of the binding travel the linkage still assembles; just beyond it does not.
  const TravelSolver solver(a.corner);
  const double limit = up.reached;
  EXPECT_EQ(solver.solve(limit - 1e-3, solver.rideHeight(), 0.0).reach, Reach::Ok);
  EXPECT_NE(solver.solve(limit + 1e-3, solver.rideHeight(), 0.0).reach, Reach::Ok);
}

TEST(Binding, ASweepThatBindsPartWayKeepsThePositionsThatAssemble) {
  Design d = test::example("fsae_baseline");
  const TravelSolver solver(makeCorner(d.hardpoints));
  const double limit = solver.solve(1000.0, solver.rideHeight(), 0.0).travel;
  d.analysis.travel = 2.0 * (limit + 0.5);
  d.analysis.steps = 40;
  const Analysis a = test::analyzeDesign(d);
  ASSERT_TRUE(a.heave.sweep.high_limit);
  EXPECT_NEAR(a.heave.sweep.high_limit->reached, limit, 1e-6);
  EXPECT_GT(a.heave.sweep.positions.size(), 41u);
  EXPECT_LE(a.heave.sweep.positions.back().at, limit);
}

}  // namespace
}  // namespace slasim

namespace slasim {
namespace {

// Hard points scattered far from any sensible design: each is rejected by the geometry check,
// or analyses to a sweep that is complete or ends at a named binding travel, and no defined
// metric is ever NaN.
TEST(Robustness, ScatteredDesignsNeverYieldNaN) {
  const Design base = test::example("fsae_baseline");
  std::uint64_t state = 12345;
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 2.0 - 1.0;
  };
  int rejected = 0, complete = 0, bound = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Design d = base;
    for (int i = 0; i < kHardPointCount; ++i)
      for (int axis = 0; axis < 3; ++axis) d.hardpoints.points[i][axis] += 4.0 * uniform();
    d.hardpoints[HardPoint::ContactPatch].y = 0.0;
    d.hardpoints[HardPoint::ContactPatch].z = d.hardpoints[HardPoint::WheelCenter].z;
    if (checkGeometry(d.hardpoints)) {
      ++rejected;
      continue;
    }
    const Analysis a = test::analyzeDesign(d);
    if (a.heave.sweep.complete()) ++complete; else ++bound;
    for (const auto* limit : {&a.heave.sweep.low_limit, &a.heave.sweep.high_limit})
      if (*limit) {
        EXPECT_TRUE(std::isfinite((*limit)->reached));
      }
    for (const SweepPosition& p : a.heave.sweep.positions)
      for (int i = 0; i < kMetricCount; ++i)
        if (p.metrics.defined[i]) {
          EXPECT_TRUE(std::isfinite(p.metrics.values[i]));
        }
    for (int i = 0; i < kMetricCount; ++i)
      if (a.heave.gains.defined[i]) {
        EXPECT_TRUE(std::isfinite(a.heave.gains.values[i]));
      }
  }
  EXPECT_GT(complete, 0);
  EXPECT_GT(rejected + bound, 0);  // the scatter does reach the edge cases
  EXPECT_EQ(rejected + complete + bound, 400);
}

}  // namespace
}  // namespace slasim
