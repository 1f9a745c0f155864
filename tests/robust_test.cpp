// Robust targets (src/optimize/robust.*): the normal quantile; the shifts z_q sigma of a robust
// target's plan rows, sigma from the exact Jacobian, against the closed form and against central
// differences; the Monte Carlo check against the exact quantile of the distribution it samples;
// the shortfall of a check; and a robust optimum checked by an independent Monte Carlo.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/targets_reader.hpp"
#include "optimize/constraint_plan.hpp"
#include "optimize/robust.hpp"
#include "slasim/objective.hpp"
#include "slasim/optimize.hpp"
#include "slasim/studies.hpp"
#include "plan_support.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using optimizer::ConstraintPlan;
using optimizer::PlanEntry;
using test::boundTarget;
using test::valueTarget;
using P = HardPoint;

// The values of the plan's rows at the start design.
std::vector<double> rowValues(const Problem& p, const ConstraintPlan& plan) {
  TargetValues<double> v;
  const std::vector<double> x = p.start();
  EXPECT_EQ(evaluateTargets(p, x.data(), v), Feasibility::Ok);
  std::vector<double> c;
  for (const PlanEntry& e : plan.entries) c.push_back(optimizer::planValue(e, v));
  return c;
}

// Moved from constraint_plan_test.cpp (RobustShifts.NormalQuantiles), with the symmetry and the
// CDF round trip.
TEST(NormalQuantile, KnownValuesSymmetryAndTheCdfRoundTrip) {
  EXPECT_NEAR(optimizer::normalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(optimizer::normalQuantile(0.95), 1.6448536269514722, 1e-12);
  EXPECT_NEAR(optimizer::normalQuantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(optimizer::normalQuantile(0.1), -1.2815515655446004, 1e-12);
  for (double q : {1e-6, 0.01, 0.3, 0.77, 0.999}) {
    const double z = optimizer::normalQuantile(q);
    EXPECT_NEAR(optimizer::normalQuantile(1.0 - q), -z, 1e-9) << q;
    EXPECT_NEAR(0.5 * std::erfc(-z / std::sqrt(2.0)), q, 1e-12 * (1.0 + 1.0 / q)) << q;
  }
}

// Moved from constraint_plan_test.cpp.
TEST(RobustShifts, ARobustValueTargetIsABandShiftedByZSigmaOnBothSides) {
  // Static camber of the contact-patch form is asin((W.x - C.x) / |W - C|): 180/pi / 8 deg per
  // in of W.x, minus that of C.x, nothing else to first order. Uniform +-0.03 in on every
  // coordinate: sigma = 0.03 / sqrt(3) each, so the camber's sigma is sqrt(2) 7.162 0.01732.
  Target t = valueTarget(Metric::Camber, Statistic::Static, 0.0, 0.4);
  t.robust = RobustSpec{0.03, Distribution::Uniform, 0.95};
  const Problem p = test::problemWith({t});
  ConstraintPlan plan = optimizer::makePlan(p);
  ASSERT_EQ(plan.entries.size(), 2u);
  EXPECT_EQ(plan.inequalities, 2);
  EXPECT_TRUE(test::isEntry(plan.entries[0], 0, -1, false, 1.0, 0.4 - 0.04, 0.04, false));
  EXPECT_TRUE(test::isEntry(plan.entries[1], 0, -1, false, -1.0, -(-0.4 + 0.04), 0.04, false));
  ASSERT_TRUE(optimizer::updateRobustShifts(p, p.start(), plan));
  const double sigma = std::sqrt(2.0) * (kDegreesPerRadian / 8.0) * (0.03 / std::sqrt(3.0));
  const double shift = 1.6448536269514722 * sigma;
  EXPECT_NEAR(shift, 0.2886, 1e-4);
  EXPECT_NEAR(plan.entries[0].shift, shift, 1e-9);
  EXPECT_NEAR(plan.entries[1].shift, shift, 1e-9);
  // The rows: (+-camber + shift - bound) / m, camber 0.
  const std::vector<double> c = rowValues(p, plan);
  EXPECT_NEAR(c[0], (shift - 0.36) / 0.04, 1e-7);
  EXPECT_NEAR(c[1], (shift - 0.36) / 0.04, 1e-7);
  // Normal, 3 sigma = tolerance, at the 90 % quantile.
  Problem normal = p;
  normal.targets[0].robust = RobustSpec{0.03, Distribution::Normal, 0.9};
  ConstraintPlan plan2 = optimizer::makePlan(normal);
  ASSERT_TRUE(optimizer::updateRobustShifts(normal, normal.start(), plan2));
  EXPECT_NEAR(plan2.entries[0].shift, 1.2815515655446004 * std::sqrt(2.0) * (kDegreesPerRadian / 8.0) * 0.01, 1e-9);
  // A plan without robust targets is left alone.
  const Problem plain = test::problemWith({valueTarget(Metric::Camber, Statistic::Static, 0.0, 0.4)});
  ConstraintPlan plan3 = optimizer::makePlan(plain);
  EXPECT_TRUE(optimizer::updateRobustShifts(plain, plain.start(), plan3));
  EXPECT_EQ(plan3.entries[0].shift, 0.0);
}

// Moved from constraint_plan_test.cpp.
TEST(RobustShifts, PerPositionShiftsMatchCentralDifferencesOfTheirRows) {
  // A robust max_abs_change (relative rows: the spread of camber(h) - camber(0)) and a robust
  // max of the roll centre (plain rows), beside a target that is not robust.
  Target change = boundTarget(Metric::Camber, Statistic::MaxAbsChange, std::nullopt, 0.5);
  change.robust = RobustSpec{0.02, Distribution::Uniform, 0.95};
  Target rc = boundTarget(Metric::RollCenterHeight, Statistic::Max, std::nullopt, 6.0);
  rc.robust = RobustSpec{0.05, Distribution::Normal, 0.99};
  Problem p = test::problemWith({change, rc, valueTarget(Metric::Camber, Statistic::Static, 0.0, 0.1)});
  p.design.analysis.steps = 3;  // h = -3, -2, ..., 3
  p.design.analysis.travel = 6.0;
  ConstraintPlan plan = optimizer::makePlan(p);
  ASSERT_EQ(plan.entries.size(), 1u + 14u + 7u);
  ASSERT_TRUE(optimizer::updateRobustShifts(p, p.start(), plan));

  // Every coordinate of the ten points, perturbed by +-h (the contact patch kept below the wheel
  // centre fore and aft, as the search moves it).
  Problem study;
  study.design = p.design;
  study.targets = p.targets;
  for (int i = 0; i < kCornerPointCount; ++i)
    for (int axis = 0; axis < 3; ++axis)
      study.variables.push_back({static_cast<HardPoint>(i), axis, -1e9, 1e9, "coordinate", {}});
  const std::vector<double> x0 = study.start();
  ASSERT_EQ(x0.size(), 30u);
  std::vector<std::vector<double>> derivative(plan.entries.size(), std::vector<double>(x0.size()));
  const double h = 1e-5;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    std::vector<double> up = x0, down = x0;
    up[i] += h;
    down[i] -= h;
    TargetValues<double> vu, vd;
    ASSERT_EQ(evaluateTargets(study, up.data(), vu), Feasibility::Ok);
    ASSERT_EQ(evaluateTargets(study, down.data(), vd), Feasibility::Ok);
    for (std::size_t r = 0; r < plan.entries.size(); ++r) {
      PlanEntry e = plan.entries[r];
      e.shift = 0.0;
      e.scale = 1.0;
      derivative[r][i] = (optimizer::planValue(e, vu) - optimizer::planValue(e, vd)) / (2 * h);
    }
  }
  for (std::size_t r = 0; r < plan.entries.size(); ++r) {
    const PlanEntry& e = plan.entries[r];
    SCOPED_TRACE(r);
    if (e.target == 2) {
      EXPECT_EQ(e.shift, 0.0);
      continue;
    }
    const RobustSpec& spec = *p.targets[e.target].robust;
    const double sigma_c = spec.distribution == Distribution::Uniform ? spec.tolerance / std::sqrt(3.0) : spec.tolerance / 3.0;
    double variance = 0.0;
    for (double d : derivative[r]) variance += d * d * sigma_c * sigma_c;
    const double expected = optimizer::normalQuantile(spec.quantile) * std::sqrt(variance);
    EXPECT_NEAR(e.shift, expected, 1e-6 * (1.0 + expected));
    EXPECT_GE(e.shift, 0.0);
    // The ride position's change is 0 whatever the hard points: no spread there.
    if (e.target == 0 && e.position == 3) {
      EXPECT_NEAR(e.shift, 0.0, 1e-12);
    } else if (e.target == 0) {
      EXPECT_GT(e.shift, 1e-4);
    }
  }
}

TEST(RobustShifts, ADesignThatCannotBeEvaluatedLeavesTheShiftsAsTheyWere) {
  // The upper outer joint moved down onto the lower one: no knuckle.
  Target t = boundTarget(Metric::Camber, Statistic::Static, std::nullopt, 0.5);
  t.robust = RobustSpec{0.01, Distribution::Uniform, 0.95};
  Problem p = test::problemWith({t});
  p.variables = {{P::UpperOuter, 1, 0.0, 20.0, "upper_outer.y", {}}};
  ConstraintPlan plan = optimizer::makePlan(p);
  plan.entries[0].shift = 0.125;
  EXPECT_FALSE(optimizer::updateRobustShifts(p, {4.0}, plan));
  EXPECT_EQ(plan.entries[0].shift, 0.125);
  EXPECT_TRUE(optimizer::updateRobustShifts(p, p.start(), plan));
  EXPECT_NEAR(plan.entries[0].shift, 1.6448536269514722 * std::sqrt(2.0) * (kDegreesPerRadian / 8.0) * (0.01 / std::sqrt(3.0)), 1e-9);
}

// The parallelogram's static camber is asin((W.x - C.x) / |W - C|), |W - C| = 8 to first order:
// with W.x and C.x each uniform on +-T, camber is k (U1 - U2), k = 180 / (8 pi) deg per in, a
// triangular distribution on +-2 k T whose q-quantile above the median is 2 k T (1 - sqrt(2 (1 - q))).
TEST(MonteCarloCheck, TheQuantileOfATriangularSpreadAndItsLinearEstimate) {
  const double T = 0.01, k = kDegreesPerRadian / 8.0;
  Target t = boundTarget(Metric::Camber, Statistic::Static, std::nullopt, 0.12);
  t.robust = RobustSpec{T, Distribution::Uniform, 0.95};
  Problem p = test::problemWith({t});
  p.design.analysis.travel = 2.0;
  p.design.analysis.steps = 4;
  const RobustCheck c = optimizer::monteCarloCheck(p, p.start(), 0, 4000, 11);
  EXPECT_EQ(c.samples, 4000);
  EXPECT_EQ(c.failed, 0);
  const double exact = 2.0 * k * T * (1.0 - std::sqrt(2.0 * 0.05));
  EXPECT_NEAR(exact, 0.09794, 1e-5);
  ASSERT_GT(c.standard_error, 0.0);
  EXPECT_LT(c.standard_error, 0.01);
  EXPECT_NEAR(c.monte_carlo, exact, 4.0 * c.standard_error);
  EXPECT_EQ(c.monte_carlo, c.high);  // a max target: its upper quantile
  EXPECT_NEAR(c.low, -exact, 6.0 * c.standard_error);
  // The linear estimate: nominal 0 plus z sigma, sigma = sqrt(2) k T / sqrt(3).
  EXPECT_NEAR(c.linear, 1.6448536269514722 * std::sqrt(2.0) * k * T / std::sqrt(3.0), 1e-9);
  EXPECT_TRUE(c.met);  // 0.098 <= 0.12
  // The same seed, the same samples.
  EXPECT_EQ(optimizer::monteCarloCheck(p, p.start(), 0, 4000, 11).monte_carlo, c.monte_carlo);
  // A bound below the quantile is missed by the difference; a min target reads the low side.
  p.targets[0].max = 0.08;
  const RobustCheck tight = optimizer::monteCarloCheck(p, p.start(), 0, 4000, 11);
  EXPECT_FALSE(tight.met);
  EXPECT_NEAR(robustShortfall(p.targets[0], tight), tight.high - 0.08, 1e-15);
  p.targets[0].max.reset();
  p.targets[0].min = -0.12;
  const RobustCheck below = optimizer::monteCarloCheck(p, p.start(), 0, 4000, 11);
  EXPECT_EQ(below.monte_carlo, below.low);
  EXPECT_NEAR(below.linear, -c.linear, 1e-12);
  EXPECT_TRUE(below.met);
}

TEST(RobustShortfall, HowFarTheQuantilesLieOutsideTheBand) {
  RobustCheck c;
  c.low = -0.15;
  c.high = 0.12;
  // value 0 +- 0.1: the high side is 0.02 out, the low side 0.05: the worse.
  EXPECT_NEAR(robustShortfall(valueTarget(Metric::Toe, Statistic::Static, 0.0, 0.1), c), 0.05, 1e-15);
  EXPECT_EQ(robustShortfall(valueTarget(Metric::Toe, Statistic::Static, 0.0, 0.2), c), 0.0);
  EXPECT_NEAR(robustShortfall(boundTarget(Metric::Toe, Statistic::Static, std::nullopt, 0.1), c), 0.02, 1e-15);
  EXPECT_NEAR(robustShortfall(boundTarget(Metric::Toe, Statistic::Static, -0.1, std::nullopt), c), 0.05, 1e-15);
  EXPECT_NEAR(robustShortfall(boundTarget(Metric::Toe, Statistic::Static, -0.1, 0.1), c), 0.05, 1e-15);
  EXPECT_EQ(robustShortfall(boundTarget(Metric::Toe, Statistic::Static, -0.2, 0.2), c), 0.0);
  c.high = NAN;
  EXPECT_EQ(robustShortfall(boundTarget(Metric::Toe, Statistic::Static, -0.2, 0.2), c), INFINITY);
}

// Moved from optimize_extensions_test.cpp (Robust.TheResultMeetsItsQuantileByAnIndependentMonteCarlo).
TEST(RobustOptimum, TheResultMeetsItsQuantileByAnIndependentMonteCarlo) {
  const Problem p = io::readProblem(test::example("fsae_baseline"), test::sourcePath("targets/fsae_robust.json"));
  const OptimizeResult r = optimize(p, {});
  ASSERT_TRUE(r.all_met);
  const std::size_t toe = 2;
  ASSERT_TRUE(r.robust[toe]);
  EXPECT_LE(r.robust[toe]->monte_carlo, 0.05);
  // An independent Monte Carlo (another seed, more samples) of the written design.
  const Design out = p.designAt(r.x);
  ToleranceSpec spec;
  spec.tolerance.fill(0.01);
  spec.samples = 20000;
  spec.seed = 987;
  const ToleranceResult t = toleranceStudy(out, {{Motion::Heave, Metric::Toe, Statistic::MaxAbsChange}}, spec);
  EXPECT_EQ(t.failed, 0);
  const double se = r.robust[toe]->standard_error;
  EXPECT_LE(t.statistics[0].p95, 0.05 + 3.0 * se) << "p95 " << t.statistics[0].p95 << " se " << se;
  // The plain optimum does not hold it (0.070 deg at the 95th percentile).
  const ToleranceResult plain = toleranceStudy(test::example("fsae_optimized"), {{Motion::Heave, Metric::Toe, Statistic::MaxAbsChange}}, spec);
  EXPECT_GT(plain.statistics[0].p95, 0.06);
}

TEST(RobustOptimum, ATieRodLoadIsHeldUnderItsRatingAtTheQuantile) {
  // targets/fsae_tie_rod_load.json with its combined case's tie-rod limit (75 lbf) made robust: 95 %
  // of cars built to +-0.02 in must hold it. Each sample's loads are solved like its metrics, so the
  // search tightens the bound by z sigma of the tie rod's force (sigma from its exact Jacobian) and
  // the Monte Carlo judges the result; an independent Monte Carlo of the written design agrees.
  nlohmann::json file;
  {
    std::ifstream f(test::sourcePath("targets/fsae_tie_rod_load.json"));
    file = nlohmann::json::parse(f);
  }
  file["targets"][0]["robust"] = {{"tolerance", 0.02}};
  const Design d = test::example("fsae_pushrod");
  const Problem p = io::parseProblem(d, file.dump(), "robust_tie_rod.json");
  ASSERT_TRUE(p.targets[0].loads && p.targets[0].robust);
  const OptimizeResult r = optimize(p, {});
  ASSERT_TRUE(r.all_met);
  ASSERT_TRUE(r.robust[0]);
  EXPECT_EQ(r.robust[0]->failed, 0);
  EXPECT_LE(r.robust[0]->monte_carlo, 75.0);
  EXPECT_GT(r.robust[0]->monte_carlo, r.result_statistics[0] + 2.0);  // the spread is real: some 3.6 lbf at the 95th percentile
  EXPECT_NEAR(r.robust[0]->linear, r.robust[0]->monte_carlo, 0.2);      // the linear estimate from the exact Jacobian agrees
  ToleranceSpec spec;
  spec.tolerance.fill(0.02);
  spec.samples = 20000;
  spec.seed = 987;
  StatisticRef tie_rod;
  tie_rod.motion = p.targets[0].motion;
  tie_rod.statistic = p.targets[0].statistic;
  tie_rod.loads = p.targets[0].loads;
  const ToleranceResult t = toleranceStudy(p.designAt(r.x), {tie_rod}, spec);
  EXPECT_EQ(t.failed, 0);
  EXPECT_LE(t.statistics[0].p95, 75.0 + 3.0 * r.robust[0]->standard_error) << "p95 " << t.statistics[0].p95;
  // The start is far from it.
  EXPECT_GT(toleranceStudy(d, {tie_rod}, spec).statistics[0].p95, 80.0);
}

}  // namespace
}  // namespace slasim
