// The optimizer: the seed's improved-design goals met (judged by re-analysis of the written
// design file), an analytic optimum, determinism, conflicting targets, exact Jacobians.
#include <algorithm>
#include <cmath>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/jet.hpp"
#include "slasim/objective.hpp"
#include "slasim/optimize.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

// A target on static camber: `value` deg within `tolerance`.
Target staticCamber(double value, double tolerance) {
  Target t;
  t.metric = Metric::Camber;
  t.statistic = Statistic::Static;
  t.value = value;
  t.tolerance = tolerance;
  return t;
}

Problem fsaeProblem() {
  const Design d = test::example("fsae_baseline");
  return io::readProblem(d, std::string(SLASIM_SOURCE_DIR) + "/targets/fsae_improved.json");
}

TEST(Optimize, MeetsTheSeedsImprovedDesignGoalsByReanalysisOfTheWrittenFile) {
  const Problem p = fsaeProblem();
  const OptimizeResult r = optimize(p, {});
  ASSERT_TRUE(r.all_met);
  Design out = p.designAt(r.x);
  // Through the file format, as `slasim analyze NEW.json` would read it.
  const Design reread = io::parseDesign(io::designFileText(out), "new.json");
  const Analysis a = test::analyzeDesign(reread);
  ASSERT_TRUE(a.heave().sweep.complete());
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::Static), -1.50, 0.02);
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::Gain), -2.00, 0.02);
  EXPECT_LE(*a.statistic(Metric::Toe, Statistic::MaxAbsChange), 0.05);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, Statistic::Static), 5.00, 0.02);
  EXPECT_NEAR(*a.statistic(Metric::AntiDive, Statistic::Static), 30.0, 0.5);
  // A smaller redesign than the seed's hand redesign (5.16 in) and the known 3.06 in one.
  EXPECT_LT(r.movement_length, 3.06);
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    EXPECT_GE(r.x[i], p.variables[i].lower);
    EXPECT_LE(r.x[i], p.variables[i].upper);
  }
}

// The strut's targets (targets/macpherson_front.json) are met, the top mount among the moved
// points, and hold when the written file is analysed again.
TEST(Optimize, MeetsAStrutsTargetsByReanalysisOfTheWrittenFile) {
  const Design d = test::example("macpherson_front");
  const Problem p = io::readProblem(d, std::string(SLASIM_SOURCE_DIR) + "/targets/macpherson_front.json");
  const OptimizeResult r = optimize(p, {});
  ASSERT_TRUE(r.all_met);
  const Design reread = io::parseDesign(io::designFileText(p.designAt(r.x)), "new.json");
  ASSERT_EQ(reread.layout.suspension, Suspension::MacPherson);
  ASSERT_EQ(reread.layout.actuation.kind, ActuationKind::Strut);
  EXPECT_NE(reread.hardpoints[HardPoint::StrutTop].x, d.hardpoints[HardPoint::StrutTop].x);  // ISO y is slasim x
  const Analysis a = test::analyzeDesign(reread);
  ASSERT_TRUE(a.heave().sweep.complete());
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::Gain), -0.02, 0.0005);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, Statistic::Static), 90.0, 2.0);
  const double kpi = *a.statistic(Metric::KingpinInclination, Statistic::Static);
  EXPECT_TRUE(kpi >= 11.0 && kpi <= 15.0) << kpi;
  double toe_change = 0.0;  // over [-40, 40] mm
  for (const SweepPosition& at : a.heave().sweep.positions)
    if (std::abs(at.at) <= 40.0 + 1e-9) toe_change = std::max(toe_change, std::abs(at.metrics[Metric::Toe] - a.ride()[Metric::Toe]));
  EXPECT_LE(toe_change, 0.05);
}

TEST(Optimize, TheSeedsHandRedesignMissesAllFiveTargetsWhenAnalysedExactly) {
  const Design improved = test::example("fsae_improved");
  const Problem p = io::readProblem(improved, std::string(SLASIM_SOURCE_DIR) + "/targets/fsae_improved.json");
  const std::vector<double> s = reanalyseTargets(p, p.start());
  for (std::size_t j = 0; j < p.targets.size(); ++j) EXPECT_FALSE(p.targets[j].met(s[j])) << p.targets[j].label();
  EXPECT_NEAR(s[2], 0.406, 1e-3);  // toe changes by 0.41 deg over +-2 in
  // Its movement from the baseline: the L2 norm of the eleven changes of Table 6 vs Table 4.
  const Problem base = fsaeProblem();
  double sum = 0.0;
  const std::vector<double> a = base.start(), b = p.start();
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  EXPECT_NEAR(std::sqrt(sum), 5.16, 5e-3);
}

TEST(Optimize, DeterministicForAFixedSeed) {
  const Problem p = fsaeProblem();
  OptimizeOptions o;
  o.seed = 42;
  const OptimizeResult a = optimize(p, o);
  const OptimizeResult b = optimize(p, o);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.result_statistics, b.result_statistics);
}

// The parallelogram of analytic_cases_test: camber depends only on where the contact patch
// sits under the wheel centre, camber = -atan((C.x - W.x) / W.y), so the smallest change that
// gives -1 deg moves contact_patch.x to W.x + W.y tan(1 deg) and leaves the tie rod alone.
TEST(Optimize, SmallCaseWithAKnownOptimum) {
  using P = HardPoint;
  Problem p;
  Design& d = p.design;
  d = test::parallelogram();
  d.analysis.travel = 4.0;
  d.analysis.steps = 10;
  p.variables = {{P::ContactPatch, 0, 21.0, 23.0, "contact_patch.x", {}}, {P::TieRodInner, 2, 2.0, 4.0, "tie_rod_inner.z", {}}};
  const Target t = staticCamber(-1.0, 0.01);
  p.targets = {t};
  const OptimizeResult r = optimize(p, {});
  ASSERT_TRUE(r.all_met);
  EXPECT_NEAR(r.x[0], 22.0 + 8.0 * std::tan(M_PI / 180.0), 1e-6);
  EXPECT_NEAR(r.x[1], 3.0, 1e-6);
  EXPECT_NEAR(r.result_statistics[0], -1.0, 1e-6);
}

TEST(Optimize, ACoordinateInAGroupAndAloneTakesBothMovesWithinEachOnesBounds) {
  // Camber -1 deg on the parallelogram needs the contact patch 8 tan(1 deg) = 0.1396 in outboard
  // of the wheel centre. The group (the patch with the tie rod's inner joint) and the patch
  // alone may each move it 0.1 in: neither reaches alone, and moving least relative to the
  // ranges splits the move equally, 0.0698 in each.
  using P = HardPoint;
  Problem p;
  p.design = test::parallelogram();
  p.design.analysis.travel = 4.0;
  p.design.analysis.steps = 10;
  p.variables = {{P::ContactPatch, 0, 21.9, 22.1, "contact_patch+tie_rod_inner.x", {{P::TieRodInner, 5.0 - 22.0}}},
                 {P::ContactPatch, 0, 21.9, 22.1, "contact_patch.x", {}}};
  const Target t = staticCamber(-1.0, 0.01);
  p.targets = {t};
  const double needed = 8.0 * std::tan(M_PI / 180.0);
  // The exact derivatives see both: static camber depends on the patch, not the tie rod.
  using J = ceres::Jet<double, 2>;
  const std::vector<J> xj = {J(22.0, 0), J(22.0, 1)};
  TargetValues<J> vj;
  ASSERT_EQ(evaluateTargets(p, xj.data(), vj), Feasibility::Ok);
  EXPECT_NE(vj.statistics[0].v[1], 0.0);
  EXPECT_NEAR(vj.statistics[0].v[0], vj.statistics[0].v[1], 1e-12);

  const OptimizeResult r = optimize(p, {});
  ASSERT_TRUE(r.all_met);
  EXPECT_NEAR(r.result_statistics[0], -1.0, 1e-6);
  EXPECT_NEAR(r.x[0] - 22.0, 0.5 * needed, 1e-4);
  EXPECT_NEAR(r.x[1] - 22.0, 0.5 * needed, 1e-4);
  const Design out = p.designAt(r.x);
  EXPECT_NEAR(out.hardpoints[P::ContactPatch].x, 22.0 + needed, 1e-6);
  EXPECT_NEAR(out.hardpoints[P::TieRodInner].x, 5.0 + (r.x[0] - 22.0), 1e-12);
  // Every point by how far it moved: the patch by both moves, the tie rod by the group's.
  EXPECT_NEAR(r.movement_length, std::hypot(out.hardpoints[P::ContactPatch].x - 22.0, r.x[0] - 22.0), 1e-12);
  EXPECT_NEAR(r.movement_length, std::hypot(needed, 0.5 * needed), 1e-4);
}

TEST(Optimize, ConflictingTargetsGiveTheBestCompromiseAndSayWhichAreUnmet) {
  Problem p = fsaeProblem();
  Target up = p.targets[0];
  up.value = 1.5;  // camber static both -1.5 and +1.5
  p.targets.push_back(up);
  const OptimizeResult r = optimize(p, {});
  EXPECT_FALSE(r.all_met);
  EXPECT_TRUE(r.result_assembles);
  EXPECT_FALSE(r.met[0] && r.met[5]);
  for (double s : r.result_statistics) EXPECT_TRUE(std::isfinite(s));
}

TEST(Optimize, UnassemblableRegionsOfTheBoundsAreInfeasiblePointsNotErrors) {
  Problem p = fsaeProblem();
  for (Variable& v : p.variables) {  // bounds wide enough to break the linkage
    const double start = p.design.hardpoints[v.point][v.axis];
    v.lower = start - 15.0;
    v.upper = start + 15.0;
  }
  // The bounds do reach designs that cannot be assembled (else the test would prove nothing):
  // one variable at a time moved to either bound, the others at the start.
  int unassemblable = 0;
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    for (const double bound : {p.variables[i].lower, p.variables[i].upper}) {
      std::vector<double> x = p.start();
      x[i] = bound;
      TargetValues<double> values;
      unassemblable += evaluateTargets(p, x.data(), values) != Feasibility::Ok ? 1 : 0;
    }
  }
  ASSERT_GT(unassemblable, 0) << "no variable's bound breaks the linkage";
  OptimizeOptions o;
  o.max_evaluations = 1500;
  OptimizeResult r;
  ASSERT_NO_THROW(r = optimize(p, o));
  // The global stage went through its whole budget over them, and the search ends on a design
  // that assembles and is no worse than the start.
  ASSERT_FALSE(r.stages.empty());
  EXPECT_GE(r.stages.front().evaluations, o.max_evaluations) << r.stages.front().termination;
  EXPECT_TRUE(r.result_assembles);
  EXPECT_LE(r.stages.back().merit_end, r.stages.front().merit_start);
  for (double v : r.result_statistics) EXPECT_TRUE(std::isfinite(v));
}

// Residual Jacobians: evaluateTargets in Jets against central differences in double.
TEST(Optimize, TargetJacobiansMatchCentralDifferences) {
  const Problem p = fsaeProblem();
  const std::size_t n = p.variables.size();
  using J = ceres::Jet<double, 11>;
  ASSERT_EQ(n, 11u);
  std::vector<double> x = p.start();
  x[0] -= 0.7;  // away from the start, where every derivative is non-trivial
  x[8] += 0.4;
  std::vector<J> xj(n);
  for (std::size_t i = 0; i < n; ++i) xj[i] = J(x[i], static_cast<int>(i));
  TargetValues<J> vj;
  ASSERT_EQ(evaluateTargets(p, xj.data(), vj), Feasibility::Ok);
  const double h = 1e-5;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    TargetValues<double> vp, vm;
    ASSERT_EQ(evaluateTargets(p, xp.data(), vp), Feasibility::Ok);
    ASSERT_EQ(evaluateTargets(p, xm.data(), vm), Feasibility::Ok);
    for (std::size_t j = 0; j < p.targets.size(); ++j) {
      if (isExtreme(p.targets[j].statistic)) {
        // Per-position values (smooth), which the constraints use.
        for (std::size_t k = 0; k < vj.curves[j].size(); ++k) {
          const double fd = (vp.curves[j][k] - vm.curves[j][k]) / (2 * h);
          EXPECT_NEAR(vj.curves[j][k].v[i], fd, 1e-5 * (1 + std::abs(fd))) << p.targets[j].label() << " position " << k;
        }
        continue;
      }
      const double fd = (vp.statistics[j] - vm.statistics[j]) / (2 * h);
      EXPECT_NEAR(vj.statistics[j].v[i], fd, 1e-5 * (1 + std::abs(fd))) << p.targets[j].label() << " d/d " << p.variables[i].label;
    }
  }
}

}  // namespace
}  // namespace slasim
