// The optimizer's search stages (src/optimize/search.*) on the parallelogram of test_support.hpp,
// whose static camber is -atan((C.x - 22) / W.y) for the contact patch's x C.x and the wheel
// centre's height W.y: the movement measure; the local stage's least move onto an equality (one
// variable, and two coupled ones, in closed form); equalities beyond the variables as bands; the
// objective mode (a statistic minimised, maximised, or brought to a value); the global stage
// within its budget, deterministic; the refinement's least squares with a pull, against a 1-D
// root of the same function's derivative; the functor's rows; a stop request.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optimize/search.hpp"
#include "slasim/objective.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using optimizer::Objective;
using optimizer::Search;
using P = HardPoint;

constexpr double kDeg = M_PI / 180.0;

// Static camber (deg) of the parallelogram with the contact patch at x = c, the wheel centre at height w.
double camberAt(double c, double w = 8.0) { return -std::atan((c - 22.0) / w) / kDeg; }

Variable contactX() { return {P::ContactPatch, 0, 21.0, 23.0, "contact_patch.x", {}}; }

Problem parallelogramProblem(std::vector<Target> targets, std::vector<Variable> variables = {contactX()}) {
  Problem p;
  p.design = test::parallelogram();
  p.design.analysis.travel = 2.0;
  p.design.analysis.steps = 4;
  p.variables = std::move(variables);
  p.targets = std::move(targets);
  return p;
}

Target camberTarget(double value, double tolerance) { return test::valueTarget(Metric::Camber, Statistic::Static, value, tolerance); }

// The root of an increasing g on [lo, hi], by bisection to the last bits.
double rootOf(const std::function<double(double)>& g, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Search, MovementIsTheSumOfSquaredStepsInHalfRanges) {
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.01)},
                                         {contactX(), {P::TieRodInner, 2, 2.0, 5.0, "tie_rod_inner.z", {}}});
  const OptimizeOptions o;
  const Search s(p, o);
  const std::vector<double> start = p.start();
  ASSERT_EQ(start, (std::vector<double>{22.0, 3.0}));
  EXPECT_EQ(s.movement(start.data()), 0.0);
  const double x[] = {22.5, 3.75};  // half a half-range each: 0.25 + 0.25
  EXPECT_DOUBLE_EQ(s.movement(x), 0.5);
  const double y[] = {21.0, 5.0};  // -1 half-range, +4/3
  EXPECT_DOUBLE_EQ(s.movement(y), 1.0 + 16.0 / 9.0);
  EXPECT_EQ(s.evaluations(), 0);
  EXPECT_TRUE(s.stages().empty());
}

TEST(Search, TheLocalStageMovesLeastOntoAnEquality) {
  // -1 deg: C.x = 22 + 8 tan(1 deg); the tie rod's z does nothing to camber and stays.
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.01)},
                                         {contactX(), {P::TieRodInner, 2, 2.0, 4.0, "tie_rod_inner.z", {}}});
  const OptimizeOptions o;
  Search s(p, o);
  EXPECT_EQ(s.plan().equalities, 1);
  EXPECT_EQ(s.plan().inequalities, 0);
  const std::vector<double> x = s.smallestChange(p.start());
  EXPECT_NEAR(x[0], 22.0 + 8.0 * std::tan(kDeg), 1e-8);
  EXPECT_NEAR(x[1], 3.0, 1e-8);
  EXPECT_NEAR(reanalyseTargets(p, x)[0], -1.0, 1e-7);
  ASSERT_EQ(s.stages().size(), 1u);
  const StageSummary& st = s.stages()[0];
  EXPECT_EQ(st.stage, "local (NLopt LD_SLSQP)");
  EXPECT_EQ(st.termination.rfind("NLOPT_", 0), 0u);
  EXPECT_NE(st.termination, "NLOPT_FAILURE");
  EXPECT_FALSE(st.message.empty());
  // The merit: the squared violation plus 1e-2 of the movement. At the start camber is 0, a
  // miss of 1 deg on a tolerance of 0.01: 100^2.
  EXPECT_NEAR(st.merit_start, 1e4, 1e-6);
  EXPECT_LT(st.merit_end, 1e-2 * s.movement(x.data()) + 1e-8);
  EXPECT_GT(st.evaluations, 0);
  EXPECT_EQ(st.evaluations, s.evaluations());
  EXPECT_FALSE(s.stopped());
}

TEST(Search, TheLeastMoveOfTwoCoupledVariablesIsTheClosedForm) {
  // Camber -1 deg holds on the line C.x - 22 = t W.y (t = tan 1 deg). Both half-ranges are 1,
  // so the least move minimises (t w)^2 + (w - 8)^2: w = 8 / (1 + t^2), C.x - 22 = t w.
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.01)}, {contactX(), {P::WheelCenter, 1, 7.0, 9.0, "wheel_center.y", {}}});
  const OptimizeOptions o;
  Search s(p, o);
  const std::vector<double> x = s.smallestChange(p.start());
  const double t = std::tan(kDeg), w = 8.0 / (1.0 + t * t);
  EXPECT_NEAR(x[1], w, 1e-7);
  EXPECT_NEAR(x[0], 22.0 + t * w, 1e-7);
  EXPECT_LT(x[1], 8.0 - 2e-3);  // the wheel centre does move
  EXPECT_NEAR(camberAt(x[0], x[1]), -1.0, 1e-7);
}

TEST(Search, MoreEqualitiesThanVariablesAreBandsOfHalfTheirTolerance) {
  // -1 +- 0.2 and -0.9 +- 0.2 on one variable: each becomes |camber - value| <= 0.1, both hold
  // on [-1.0, -0.9], and the least move from camber 0 stops at -0.9.
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.2), camberTarget(-0.9, 0.2)});
  const OptimizeOptions o;
  Search s(p, o);
  EXPECT_EQ(s.plan().equalities, 2);
  const std::vector<double> x = s.smallestChange(p.start());
  EXPECT_NEAR(camberAt(x[0]), -0.9, 1e-7);
  EXPECT_NEAR(x[0], 22.0 + 8.0 * std::tan(0.9 * kDeg), 1e-7);
}

TEST(Search, AnObjectiveIsMinimisedMaximisedOrBroughtToItsValueWithinTheBounds) {
  // The target itself is left out of the plan (skip 0): only the objective and the bounds act.
  const Problem p = parallelogramProblem({camberTarget(0.0, 0.01)});
  const OptimizeOptions o;
  {
    Search s(p, o, {0});
    EXPECT_EQ(s.plan().entries.size(), 0u);
    s.setObjective({0, 1.0, std::nullopt});  // least camber: the contact patch outward, at its bound
    const std::vector<double> x = s.smallestChange(p.start());
    EXPECT_NEAR(x[0], 23.0, 1e-7);
    EXPECT_NEAR(reanalyseTargets(p, x)[0], -std::atan(1.0 / 8.0) / kDeg, 1e-6);
    EXPECT_EQ(s.stages().back().stage, "local objective (NLopt LD_SLSQP)");
  }
  {
    Search s(p, o, {0});
    s.setObjective({0, -1.0, std::nullopt});  // most camber
    EXPECT_NEAR(s.smallestChange(p.start())[0], 21.0, 1e-7);
  }
  {
    Search s(p, o, {0});
    s.setObjective({0, 1.0, -2.0});  // (camber + 2)^2
    const std::vector<double> x = s.smallestChange(p.start());
    EXPECT_NEAR(x[0], 22.0 + 8.0 * std::tan(2.0 * kDeg), 1e-6);
  }
}

TEST(Search, TheFunctorsRowsAreThePlanAndTheObjective) {
  // At the start camber is 0: the equality row (0 - (-1)) / 0.01 = 100; the objective row
  // (0 - 0.5)^2 = 0.25, or the statistic itself times its sign.
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.01)});
  const optimizer::ConstraintPlan plan = optimizer::makePlan(p);
  const std::vector<double> x = p.start();
  const double* parameters[] = {x.data()};
  double out[2] = {0.0, 0.0};
  const Objective towards{0, 1.0, 0.5};
  ASSERT_TRUE((optimizer::ConstraintFunctor{&p, &plan, &towards}(parameters, out)));
  EXPECT_NEAR(out[0], 100.0, 1e-9);
  EXPECT_NEAR(out[1], 0.25, 1e-12);
  const Objective negated{0, -1.0, std::nullopt};
  const std::vector<double> moved = {22.5};
  const double* at_moved[] = {moved.data()};
  ASSERT_TRUE((optimizer::ConstraintFunctor{&p, &plan, &negated}(at_moved, out)));
  EXPECT_NEAR(out[0], (camberAt(22.5) + 1.0) / 0.01, 1e-7);
  EXPECT_NEAR(out[1], -camberAt(22.5), 1e-9);
}

TEST(Search, TheGlobalStageFindsTheBasinWithinItsBudgetTheSameForTheSameSeed) {
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.01)});
  OptimizeOptions o;
  o.max_evaluations = 300;
  o.seed = 7;
  Search a(p, o), b(p, o);
  const std::vector<double> xa = a.global(), xb = b.global();
  EXPECT_EQ(xa, xb);
  EXPECT_GE(xa[0], 21.0);
  EXPECT_LE(xa[0], 23.0);
  EXPECT_NEAR(xa[0], 22.0 + 8.0 * std::tan(kDeg), 0.01);
  const StageSummary& st = a.stages().back();
  EXPECT_EQ(st.stage, "global (NLopt GN_CRS2_LM)");
  EXPECT_NEAR(st.merit_start, 1e4, 1e-6);
  EXPECT_LT(st.merit_end, 1.0);
  EXPECT_LE(st.evaluations, 330);  // NLopt's maxeval may be passed by a few (its documentation says so): 308 here
  EXPECT_GT(st.evaluations, 50);
}

TEST(Search, TheRefinementIsTheLeastSquaresOfThePlanAndThePull) {
  // Residuals (camber + 1) / 0.01 and pull (x - anchor) / half-range: a 1-D function whose
  // minimum a bisection on its derivative finds independently. A weak pull leaves the target's root; a strong
  // one holds the design between it and the anchor (22.094 for a pull of 500).
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.01)});
  const OptimizeOptions o;
  for (double pull : {1e-3, 500.0}) {
    SCOPED_TRACE(pull);
    Search s(p, o);
    const std::vector<double> x = s.refine(p.start(), pull);
    // Where d/dc of r^2 + q^2 vanishes: r r' + q q' = 0, camber' = -(1/8) / (1 + ((c - 22) / 8)^2) rad.
    const double expected = rootOf(
        [&](double c) {
          const double u = (c - 22.0) / 8.0;
          const double r = (camberAt(c) + 1.0) / 0.01, dr = -(1.0 / 8.0) / (1.0 + u * u) / kDeg / 0.01;
          return r * dr + pull * pull * (c - 22.0);
        },
        21.0, 23.0);
    EXPECT_NEAR(x[0], expected, 1e-8);
    EXPECT_EQ(s.stages().back().stage, "refine (Ceres Levenberg-Marquardt)");
    EXPECT_EQ(s.stages().back().termination, "CONVERGENCE");
  }
  Search weak(p, o);
  EXPECT_NEAR(weak.refine(p.start(), 1e-3)[0], 22.0 + 8.0 * std::tan(kDeg), 1e-8);
  Search strong(p, o);
  const double held = strong.refine(p.start(), 500.0)[0];
  EXPECT_GT(held, 22.05);
  EXPECT_LT(held, 22.0 + 8.0 * std::tan(kDeg) - 0.03);
}

TEST(Search, AStopRequestEndsTheStageWhereItGot) {
  const Problem p = parallelogramProblem({camberTarget(-1.0, 0.01)});
  int polled = 0;
  OptimizeOptions o;
  o.should_stop = [&] { return ++polled > 40; };
  Search s(p, o);
  const std::vector<double> x = s.global();
  EXPECT_TRUE(s.stopped());
  const StageSummary& st = s.stages().back();
  EXPECT_EQ(st.termination, "NLOPT_FORCED_STOP");
  EXPECT_EQ(st.message, "stopped on request");
  EXPECT_LE(st.evaluations, 41);
  EXPECT_GE(x[0], 21.0);
  EXPECT_LE(x[0], 23.0);
  // Its merit at the point returned is still measured after the stop.
  EXPECT_LE(st.merit_end, st.merit_start);
}

}  // namespace
}  // namespace slasim
