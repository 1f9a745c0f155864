// The optimizer's constraint plan (src/optimize/constraint_plan.hpp): for every kind of target
// (value, max, min, both) on every kind of statistic (static, gain, slope, max_abs_change, min,
// max) the rows it becomes, their sign, bound, scale and weight; the margins; windows; the
// packaging rows; the order; the values of the rows on test::parallelogram(), whose metrics are
// known in closed form. (The robust shifts of the rows are in robust_test.cpp.)
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "optimize/constraint_plan.hpp"
#include "slasim/objective.hpp"
#include "plan_support.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using optimizer::ConstraintPlan;
using optimizer::PlanEntry;
using P = HardPoint;

// The parallelogram's heave positions: h = 0.1 k, k = -30 .. 30 (travel 6 in, 30 steps each way).
constexpr int kPositions = 61;
double travelAt(int k) { return 0.1 * (k - 30); }

// Its metrics at travel h (arm angle alpha = asin(h / 15)), from analytic_cases_test: track
// change 2 (15 cos(alpha) - 15), roll-centre height -(7 + 15 cos(alpha)) tan(alpha), camber 0;
// the roll-centre gain at ride height -22 / 15.
double trackChange(double h) { return 30.0 * (std::sqrt(1.0 - h * h / 225.0) - 1.0); }
double rollCentre(double h) {
  const double a = std::asin(h / 15.0);
  return -(7.0 + 15.0 * std::cos(a)) * std::tan(a);
}

Target target(Metric m, Statistic s) {
  Target t;
  t.metric = m;
  t.statistic = s;
  return t;
}
Target valueTarget(Metric m, Statistic s, double value, double tolerance) {
  Target t = target(m, s);
  t.value = value;
  t.tolerance = tolerance;
  return t;
}
Target boundTarget(Metric m, Statistic s, std::optional<double> min, std::optional<double> max, double tolerance = 0.0) {
  Target t = target(m, s);
  t.min = min;
  t.max = max;
  t.tolerance = tolerance;
  return t;
}

// The values of the plan's rows at the start design.
std::vector<double> rowValues(const Problem& p, const ConstraintPlan& plan, TargetValues<double>* out = nullptr) {
  TargetValues<double> v;
  const std::vector<double> x = p.start();
  EXPECT_EQ(evaluateTargets(p, x.data(), v), Feasibility::Ok);
  std::vector<double> c;
  for (const PlanEntry& e : plan.entries) c.push_back(optimizer::planValue(e, v));
  if (out) *out = v;
  return c;
}

TEST(Margins, ATargetsToleranceElseTenPercentOfItsBoundAtLeastOneThousandth) {
  Target t = boundTarget(Metric::Toe, Statistic::MaxAbsChange, std::nullopt, 0.05);
  EXPECT_DOUBLE_EQ(optimizer::inequalityMargin(t, 0.05), 0.005);
  EXPECT_DOUBLE_EQ(optimizer::inequalityMargin(t, -3.0), 0.3);
  EXPECT_DOUBLE_EQ(optimizer::inequalityMargin(t, 0.004), 1e-3);  // 10 % would be 4e-4
  EXPECT_DOUBLE_EQ(optimizer::inequalityMargin(t, 0.0), 1e-3);
  t.tolerance = 0.02;
  EXPECT_DOUBLE_EQ(optimizer::inequalityMargin(t, 0.05), 0.02);
  EXPECT_DOUBLE_EQ(optimizer::inequalityMargin(t, 100.0), 0.02);
  // Shortfalls add up on a value target's tolerance, an inequality's margin (of its max if any).
  EXPECT_DOUBLE_EQ(optimizer::shortfallScale(valueTarget(Metric::Camber, Statistic::Static, -1.5, 0.02)), 0.02);
  EXPECT_DOUBLE_EQ(optimizer::shortfallScale(boundTarget(Metric::Camber, Statistic::Static, 2.0, 40.0)), 4.0);
  EXPECT_DOUBLE_EQ(optimizer::shortfallScale(boundTarget(Metric::Camber, Statistic::Static, 2.0, std::nullopt)), 0.2);
  EXPECT_DOUBLE_EQ(optimizer::shortfallScale(boundTarget(Metric::Camber, Statistic::Static, 2.0, std::nullopt, 0.5)), 0.5);
  // Packaging rows: 1e-3 in of length (0.0254 mm), 1e-5 of a joint angle's cosine.
  Constraint k;
  k.type = ConstraintType::MinDistance;
  EXPECT_DOUBLE_EQ(optimizer::constraintMargin(k, Units::Inch), 1e-3);
  EXPECT_DOUBLE_EQ(optimizer::constraintMargin(k, Units::Millimetre), 0.0254);
  k.type = ConstraintType::JointAngle;
  EXPECT_DOUBLE_EQ(optimizer::constraintMargin(k, Units::Inch), 1e-5);
  EXPECT_DOUBLE_EQ(optimizer::constraintMargin(k, Units::Millimetre), 1e-5);
}

TEST(ConstraintPlan, ValueTargetsOnSmoothStatisticsAreOneEqualityEach) {
  Target gain = valueTarget(Metric::RollCenterHeight, Statistic::Gain, -0.5, 0.05);
  gain.weight = 9.0;
  const Problem p = test::problemWith({valueTarget(Metric::Camber, Statistic::Static, -1.0, 0.01), gain,
                                 valueTarget(Metric::TrackChange, Statistic::Slope, 0.1, 0.01)});
  const ConstraintPlan plan = optimizer::makePlan(p);
  ASSERT_EQ(plan.entries.size(), 3u);
  EXPECT_EQ(plan.equalities, 3);
  EXPECT_EQ(plan.inequalities, 0);
  EXPECT_TRUE(test::isEntry(plan.entries[0], 0, -1, false, 1.0, -1.0, 0.01, true));
  EXPECT_TRUE(test::isEntry(plan.entries[1], 1, -1, false, 1.0, -0.5, 0.05, true));
  EXPECT_TRUE(test::isEntry(plan.entries[2], 2, -1, false, 1.0, 0.1, 0.01, true));
  EXPECT_EQ(plan.entries[0].weight, 1.0);
  EXPECT_EQ(plan.entries[1].weight, 9.0);
  // Values: (statistic - value) / tolerance. Camber is 0, the roll-centre gain -22/15, the
  // track change's slope over a symmetric sweep 0 (it is even in travel).
  const std::vector<double> c = rowValues(p, plan);
  EXPECT_NEAR(c[0], (0.0 + 1.0) / 0.01, 1e-7);
  EXPECT_NEAR(c[1], (-22.0 / 15.0 + 0.5) / 0.05, 1e-7);
  EXPECT_NEAR(c[2], (0.0 - 0.1) / 0.01, 1e-7);
  // Least squares: equalities as they are, times sqrt(weight) = 3.
  std::vector<double> r(plan.entries.size());
  TargetValues<double> v;
  rowValues(p, plan, &v);
  optimizer::residualValues(plan, v, r.data());
  EXPECT_NEAR(r[0], c[0], 1e-12);
  EXPECT_NEAR(r[1], 3.0 * c[1], 1e-12);
  EXPECT_NEAR(r[2], c[2], 1e-12);
}

TEST(ConstraintPlan, BoundsOnSmoothStatisticsAreOneInequalityPerSide) {
  // min and max on a static: two rows, each tightened by 10 % of its own bound.
  const Problem p = test::problemWith({boundTarget(Metric::Camber, Statistic::Static, -0.5, 2.0),
                                 boundTarget(Metric::RollCenterHeight, Statistic::Gain, std::nullopt, -2.0, 0.1),
                                 boundTarget(Metric::TrackChange, Statistic::Slope, 0.3, std::nullopt)});
  const ConstraintPlan plan = optimizer::makePlan(p);
  ASSERT_EQ(plan.entries.size(), 4u);
  EXPECT_EQ(plan.equalities, 0);
  EXPECT_EQ(plan.inequalities, 4);
  // c = (s - (max - margin)) / margin <= 0, and c = (-s + (min + margin)) / margin <= 0.
  EXPECT_TRUE(test::isEntry(plan.entries[0], 0, -1, false, 1.0, 2.0 - 0.2, 0.2, false));
  EXPECT_TRUE(test::isEntry(plan.entries[1], 0, -1, false, -1.0, -(-0.5 + 0.05), 0.05, false));
  EXPECT_TRUE(test::isEntry(plan.entries[2], 1, -1, false, 1.0, -2.0 - 0.1, 0.1, false));
  EXPECT_TRUE(test::isEntry(plan.entries[3], 2, -1, false, -1.0, -(0.3 + 0.03), 0.03, false));
  const std::vector<double> c = rowValues(p, plan);
  EXPECT_NEAR(c[0], (0.0 - 1.8) / 0.2, 1e-9);    // camber 0: inside its max
  EXPECT_NEAR(c[1], (-0.0 - 0.45) / 0.05, 1e-9);  // ... and above min + margin
  EXPECT_NEAR(c[2], (-22.0 / 15.0 + 2.1) / 0.1, 1e-7);
  EXPECT_NEAR(c[3], (-0.0 + 0.33) / 0.03, 1e-7);
}

TEST(ConstraintPlan, AnUpperBoundOnAMaximumIsOneRowPerPosition) {
  Target t = boundTarget(Metric::RollCenterHeight, Statistic::Max, std::nullopt, 0.3, 0.02);
  t.weight = 4.0;
  const Problem p = test::problemWith({t});
  const ConstraintPlan plan = optimizer::makePlan(p);
  ASSERT_EQ(plan.entries.size(), std::size_t(kPositions));
  EXPECT_EQ(plan.inequalities, kPositions);
  TargetValues<double> v;
  const std::vector<double> c = rowValues(p, plan, &v);
  ASSERT_EQ(v.curves[0].size(), std::size_t(kPositions));
  std::vector<double> r(plan.entries.size());
  optimizer::residualValues(plan, v, r.data());
  for (int k = 0; k < kPositions; ++k) {
    SCOPED_TRACE(k);
    EXPECT_TRUE(test::isEntry(plan.entries[k], 0, k, false, 1.0, 0.28, 0.02, false));
    EXPECT_EQ(plan.entries[k].weight, 4.0);
    const double expected = (rollCentre(travelAt(k)) - 0.28) / 0.02;
    EXPECT_NEAR(c[k], expected, 1e-6);
    // A hinge, times sqrt(4): the rebound half (roll centre above 0.28) pushes, the rest is 0.
    EXPECT_NEAR(r[k], expected > 0.0 ? 2.0 * expected : 0.0, 1e-6);
  }
  EXPECT_NEAR(c.front(), (rollCentre(-3.0) - 0.28) / 0.02, 1e-6);  // 4.429 in at -3 in
  EXPECT_GT(c.front(), 200.0);
  EXPECT_EQ(r[30], 0.0);  // ride height: 0 <= 0.28
  // Inequalities only: constraintValues writes them all after (no) equalities.
  std::vector<double> in(plan.entries.size());
  optimizer::constraintValues(plan, v, static_cast<double*>(nullptr), in.data());
  for (int k = 0; k < kPositions; ++k) EXPECT_EQ(in[k], c[k]);
}

TEST(ConstraintPlan, MaxAbsChangeIsTwoRowsPerPositionRelativeToRide) {
  const Problem p = test::problemWith({boundTarget(Metric::TrackChange, Statistic::MaxAbsChange, std::nullopt, 0.5),
                                 boundTarget(Metric::RollCenterHeight, Statistic::MaxAbsChange, 0.2, 1.0, 0.05)});
  const ConstraintPlan plan = optimizer::makePlan(p);
  // Track change: 2 x 61 rows (margin 0.05); roll centre: 2 x 61 rows for the max, and its min
  // (not an every-position side) one row on the statistic.
  ASSERT_EQ(plan.entries.size(), std::size_t(4 * kPositions + 1));
  EXPECT_EQ(plan.inequalities, 4 * kPositions + 1);
  TargetValues<double> v;
  const std::vector<double> c = rowValues(p, plan, &v);
  for (int k = 0; k < kPositions; ++k) {
    SCOPED_TRACE(k);
    EXPECT_TRUE(test::isEntry(plan.entries[2 * k], 0, k, true, 1.0, 0.45, 0.05, false));
    EXPECT_TRUE(test::isEntry(plan.entries[2 * k + 1], 0, k, true, -1.0, 0.45, 0.05, false));
    const double change = trackChange(travelAt(k)) - trackChange(0.0);
    EXPECT_NEAR(c[2 * k], (change - 0.45) / 0.05, 1e-6);
    EXPECT_NEAR(c[2 * k + 1], (-change - 0.45) / 0.05, 1e-6);
    const int j = 2 * kPositions + 2 * k;
    EXPECT_TRUE(test::isEntry(plan.entries[j], 1, k, true, 1.0, 0.95, 0.05, false));
    EXPECT_TRUE(test::isEntry(plan.entries[j + 1], 1, k, true, -1.0, 0.95, 0.05, false));
    const double rc = rollCentre(travelAt(k)) - rollCentre(0.0);
    EXPECT_NEAR(c[j], (rc - 0.95) / 0.05, 1e-6);
    EXPECT_NEAR(c[j + 1], (-rc - 0.95) / 0.05, 1e-6);
  }
  EXPECT_TRUE(test::isEntry(plan.entries.back(), 1, -1, false, -1.0, -(0.2 + 0.05), 0.05, false));
  // The statistic is the largest |change|: 4.429 in at either end.
  EXPECT_NEAR(c.back(), (-std::abs(rollCentre(3.0)) + 0.25) / 0.05, 1e-6);
}

TEST(ConstraintPlan, ALowerBoundOnAMinimumIsPerPositionItsOtherSideOnTheStatistic) {
  const Problem p = test::problemWith({boundTarget(Metric::TrackChange, Statistic::Min, -0.7, std::nullopt),
                                 boundTarget(Metric::TrackChange, Statistic::Min, std::nullopt, 0.2),
                                 boundTarget(Metric::RollCenterHeight, Statistic::Max, -0.1, std::nullopt)});
  const ConstraintPlan plan = optimizer::makePlan(p);
  ASSERT_EQ(plan.entries.size(), std::size_t(kPositions + 2));
  TargetValues<double> v;
  const std::vector<double> c = rowValues(p, plan, &v);
  for (int k = 0; k < kPositions; ++k) {
    // -TC + (min + margin) <= 0, margin 10 % of 0.7.
    EXPECT_TRUE(test::isEntry(plan.entries[k], 0, k, false, -1.0, 0.63, 0.07, false)) << k;
    EXPECT_NEAR(c[k], (-trackChange(travelAt(k)) - 0.63) / 0.07, 1e-6) << k;
  }
  // The least track change, at either end: 30 (cos(asin 0.2) - 1) = -0.606 in.
  EXPECT_NEAR(v.statistics[0], trackChange(3.0), 1e-9);
  EXPECT_NEAR(trackChange(3.0), -0.6061, 1e-4);
  // A max on a minimum, a min on a maximum: on the statistic (its non-smooth side).
  EXPECT_TRUE(test::isEntry(plan.entries[kPositions], 1, -1, false, 1.0, 0.2 - 0.02, 0.02, false));
  EXPECT_NEAR(c[kPositions], (trackChange(3.0) - 0.18) / 0.02, 1e-6);
  EXPECT_TRUE(test::isEntry(plan.entries[kPositions + 1], 2, -1, false, -1.0, -(-0.1 + 0.01), 0.01, false));
  EXPECT_NEAR(c[kPositions + 1], (-rollCentre(-3.0) - 0.09) / 0.01, 1e-5);
}

TEST(ConstraintPlan, ValueTargetsOnExtremesSplitTheBandInHalves) {
  // value +- tol on max / max_abs_change: every position under value + tol/2 (margin tol/2),
  // the statistic above value - tol/2; on min the other way round. Windows count positions.
  const Problem p = test::problemWith({valueTarget(Metric::RollCenterHeight, Statistic::Max, 0.4, 0.1),
                                 valueTarget(Metric::TrackChange, Statistic::Min, -0.2, 0.1),
                                 valueTarget(Metric::RollCenterHeight, Statistic::MaxAbsChange, 0.5, 0.1)});
  Problem windowed = p;
  windowed.targets[0].window = Window{-1.0, 1.0};  // 21 positions
  windowed.targets[2].window = Window{0.0, 3.0};   // 31 positions
  for (const Problem* q : {static_cast<const Problem*>(&p), static_cast<const Problem*>(&windowed)}) {
    const bool w = q == &windowed;
    SCOPED_TRACE(w ? "windowed" : "whole sweep");
    const int n0 = w ? 21 : kPositions, n2 = w ? 31 : kPositions, first0 = w ? 20 : 0, first2 = w ? 30 : 0;
    const ConstraintPlan plan = optimizer::makePlan(*q);
    ASSERT_EQ(plan.entries.size(), std::size_t(n0 + 1 + kPositions + 1 + 2 * n2 + 1));
    EXPECT_EQ(plan.equalities, 0);
    TargetValues<double> v;
    const std::vector<double> c = rowValues(*q, plan, &v);
    ASSERT_EQ(v.curves[0].size(), std::size_t(n0));
    std::size_t i = 0;
    for (int k = 0; k < n0; ++k, ++i) {
      ASSERT_TRUE(test::isEntry(plan.entries[i], 0, k, false, 1.0, 0.45, 0.05, false)) << k;
      EXPECT_NEAR(c[i], (rollCentre(travelAt(first0 + k)) - 0.45) / 0.05, 1e-6) << k;
    }
    EXPECT_TRUE(test::isEntry(plan.entries[i], 0, -1, false, -1.0, -0.35, 0.05, false));
    EXPECT_NEAR(c[i++], (-rollCentre(travelAt(first0)) + 0.35) / 0.05, 1e-6);  // the max is at the window's low end
    for (int k = 0; k < kPositions; ++k, ++i) {
      ASSERT_TRUE(test::isEntry(plan.entries[i], 1, k, false, -1.0, 0.25, 0.05, false)) << k;
      EXPECT_NEAR(c[i], (-trackChange(travelAt(k)) - 0.25) / 0.05, 1e-6) << k;
    }
    EXPECT_TRUE(test::isEntry(plan.entries[i], 1, -1, false, 1.0, -0.15, 0.05, false));
    EXPECT_NEAR(c[i++], (trackChange(3.0) + 0.15) / 0.05, 1e-6);
    for (int k = 0; k < n2; ++k, i += 2) {
      ASSERT_TRUE(test::isEntry(plan.entries[i], 2, k, true, 1.0, 0.55, 0.05, false)) << k;
      ASSERT_TRUE(test::isEntry(plan.entries[i + 1], 2, k, true, -1.0, 0.55, 0.05, false)) << k;
      const double change = rollCentre(travelAt(first2 + k));
      EXPECT_NEAR(c[i], (change - 0.55) / 0.05, 1e-6) << k;
      EXPECT_NEAR(c[i + 1], (-change - 0.55) / 0.05, 1e-6) << k;
    }
    EXPECT_TRUE(test::isEntry(plan.entries[i], 2, -1, false, -1.0, -0.45, 0.05, false));
    EXPECT_NEAR(c[i], (-std::abs(rollCentre(3.0)) + 0.45) / 0.05, 1e-6);
  }
}

TEST(ConstraintPlan, PackagingRowsCountsBoundsAndTheEqualitiesFirst) {
  Problem p;
  p.design = test::steeringCorner(4.0, 0.0, 1.0, 15.0);  // steers: rack 2 in, 20 steps each way
  p.design.units = Units::Millimetre;
  p.variables = {{P::ContactPatch, 0, 19.0, 21.0, "contact_patch.x", {}}};
  p.targets = {boundTarget(Metric::Camber, Statistic::Static, std::nullopt, 1.0),
               valueTarget(Metric::Toe, Statistic::Static, 0.0, 0.01)};
  Constraint wheel;
  wheel.type = ConstraintType::InsideWheel;
  wheel.points = {P::UpperOuter, P::LowerOuter};
  Constraint plane;
  plane.type = ConstraintType::OnPlane;
  plane.points = {P::UpperFrontInner, P::UpperRearInner, P::LowerFrontInner};
  Constraint apart;
  apart.type = ConstraintType::MaxDistance;
  apart.points = {P::TieRodInner, P::LowerFrontInner};
  Constraint joint;
  joint.type = ConstraintType::JointAngle;
  joint.points = {P::TieRodOuter};
  p.constraints = {wheel, plane, apart, joint};
  const ConstraintPlan plan = optimizer::makePlan(p);
  // 1 + 1 target rows; 2 + 3 + 1 packaging rows at ride height, and a joint row at each of the
  // 61 heave and 41 steer positions.
  ASSERT_EQ(plan.entries.size(), std::size_t(2 + 6 + 61 + 41));
  EXPECT_EQ(plan.equalities, 1 + 3);
  EXPECT_EQ(plan.inequalities, 1 + 2 + 1 + 102);
  // Equalities first (the toe value, then the three on_plane rows), the rest in order.
  EXPECT_EQ(plan.entries[0].target, 1);
  for (int r = 0; r < 3; ++r) {
    const PlanEntry& e = plan.entries[1 + r];
    EXPECT_EQ(e.constraint, 1);
    EXPECT_EQ(e.target, -1);
    EXPECT_EQ(e.position, r);
    EXPECT_TRUE(e.equality);
    EXPECT_EQ(e.bound, 0.0);
    EXPECT_DOUBLE_EQ(e.scale, 0.0254);  // 1e-3 in, in mm
  }
  EXPECT_EQ(plan.entries[4].target, 0);
  for (int r = 0; r < 2; ++r) {
    EXPECT_EQ(plan.entries[5 + r].constraint, 0);
    EXPECT_EQ(plan.entries[5 + r].position, r);
    EXPECT_DOUBLE_EQ(plan.entries[5 + r].bound, -0.0254);
  }
  EXPECT_EQ(plan.entries[7].constraint, 2);
  for (int r = 0; r < 102; ++r) {
    const PlanEntry& e = plan.entries[8 + r];
    EXPECT_EQ(e.constraint, 3);
    EXPECT_EQ(e.position, r);
    EXPECT_FALSE(e.equality);
    EXPECT_DOUBLE_EQ(e.bound, -1e-5);
    EXPECT_DOUBLE_EQ(e.scale, 1e-5);
  }
  // A packaging row's value: (g + margin) / margin, from its row g.
  TargetValues<double> v;
  v.constraints = {{0.5, -2.0}};
  PlanEntry e;
  e.constraint = 0;
  e.position = 1;
  e.bound = -1e-3;
  e.scale = 1e-3;
  EXPECT_NEAR(optimizer::planValue(e, v), (-2.0 + 1e-3) / 1e-3, 1e-9);
  // Without a steering block the joint is checked over the heave only.
  Problem heave_only = p;
  heave_only.design.steering.reset();
  heave_only.constraints = {joint};
  EXPECT_EQ(optimizer::makePlan(heave_only).entries.size(), std::size_t(2 + 61));
}

TEST(ConstraintPlan, SkippedTargetsLeaveNoRowsAndTheRestKeepTheirIndices) {
  const Problem p = test::problemWith({valueTarget(Metric::Camber, Statistic::Static, -1.0, 0.01),
                                 boundTarget(Metric::TrackChange, Statistic::Min, -0.7, std::nullopt),
                                 boundTarget(Metric::RollCenterHeight, Statistic::Gain, std::nullopt, 0.0)});
  const ConstraintPlan all = optimizer::makePlan(p);
  EXPECT_EQ(all.entries.size(), std::size_t(1 + kPositions + 1));
  const ConstraintPlan some = optimizer::makePlan(p, {0, 1});
  ASSERT_EQ(some.entries.size(), 1u);
  EXPECT_EQ(some.equalities, 0);
  EXPECT_EQ(some.inequalities, 1);
  EXPECT_TRUE(test::isEntry(some.entries[0], 2, -1, false, 1.0, -1e-3, 1e-3, false));
  EXPECT_TRUE(optimizer::makePlan(p, {0, 1, 2}).entries.empty());
}

TEST(ConstraintPlan, PlanValuesOfHandMadeSources) {
  // c = (sign * source + shift - bound) / scale; relative rows subtract the ride value.
  TargetValues<double> v;
  v.statistics = {2.0, -1.0};
  v.rides = {0.5, 0.25};
  v.curves = {{}, {3.0, -4.0}};
  PlanEntry stat;
  stat.target = 0;
  stat.sign = -1.0;
  stat.bound = 1.0;
  stat.scale = 0.5;
  stat.shift = 0.25;
  EXPECT_DOUBLE_EQ(optimizer::planValue(stat, v), (-2.0 + 0.25 - 1.0) / 0.5);
  PlanEntry curve;
  curve.target = 1;
  curve.position = 1;
  curve.relative_to_ride = true;
  curve.bound = 0.5;
  curve.scale = 2.0;
  EXPECT_DOUBLE_EQ(optimizer::planValue(curve, v), (-4.0 - 0.25 - 0.5) / 2.0);
  curve.relative_to_ride = false;
  EXPECT_DOUBLE_EQ(optimizer::planValue(curve, v), (-4.0 - 0.5) / 2.0);
  // residuals: an inequality inside (c < 0) is 0; an equality keeps its sign.
  ConstraintPlan plan;
  PlanEntry eq = curve;
  eq.equality = true;
  eq.weight = 0.25;
  plan.entries = {eq, curve, stat};
  std::vector<double> r(3);
  optimizer::residualValues(plan, v, r.data());
  EXPECT_DOUBLE_EQ(r[0], 0.5 * (-4.5 / 2.0));
  EXPECT_EQ(r[1], 0.0);
  EXPECT_EQ(r[2], 0.0);
  stat.sign = 1.0;
  plan.entries = {stat};
  optimizer::residualValues(plan, v, r.data());
  EXPECT_DOUBLE_EQ(r[0], (2.0 + 0.25 - 1.0) / 0.5);
}

}  // namespace
}  // namespace slasim
