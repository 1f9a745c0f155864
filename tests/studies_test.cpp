// Studies: the exact Jacobian against central differences of re-analysed designs; Monte Carlo
// against the linear prediction; determinism across thread counts; failures counted; scans.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/studies.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

// A statistic of a design by the plain double analysis (analyze + statistic), independent of
// the evaluator the studies use.
double reanalysed(const Design& d, const StatisticRef& s) {
  const Analysis a = test::analyzeDesign(d);
  EXPECT_TRUE(a.heave().sweep.complete());
  return a.statistic(s.metric, s.statistic).value_or(NAN);
}

class StudiesJacobian : public ::testing::TestWithParam<const char*> {};

TEST_P(StudiesJacobian, EveryEntryMatchesACentralDifferenceOfTheReanalysedDesign) {
  const Design d = test::example(GetParam());
  std::vector<StatisticRef> stats = defaultStatistics(d.vehicle);
  stats.push_back({Motion::Heave, Metric::Toe, Statistic::Slope});
  stats.push_back({Motion::Heave, Metric::Camber, Statistic::Max});
  const std::optional<Sensitivity> s = sensitivity(d, stats);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->coordinates.size(), 30u);
  EXPECT_EQ(s->coordinates[0], "upper_front_inner.x");
  const std::vector<Variable> coords = allCoordinates(d);
  const double h = 1e-5;
  for (std::size_t c = 0; c < coords.size(); ++c) {
    Design plus = d, minus = d;
    plus.hardpoints[coords[c].point][coords[c].axis] += h;
    minus.hardpoints[coords[c].point][coords[c].axis] -= h;
    for (std::size_t i = 0; i < stats.size(); ++i) {
      const double fd = (reanalysed(plus, stats[i]) - reanalysed(minus, stats[i])) / (2 * h);
      EXPECT_NEAR(s->jacobian[i][c], fd, 2e-5 * (1.0 + std::abs(fd))) << stats[i].label() << " d/d " << s->coordinates[c];
    }
  }
  for (std::size_t i = 0; i < stats.size(); ++i) EXPECT_NEAR(s->values[i], reanalysed(d, stats[i]), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Examples, StudiesJacobian,
                         ::testing::Values("fsae_baseline", "fsae_improved", "rear_inboard_drive"));

ToleranceSpec spec(double t, int samples, int threads, Distribution dist = Distribution::Uniform) {
  ToleranceSpec s;
  s.tolerance.fill(t);
  s.samples = samples;
  s.threads = threads;
  s.distribution = dist;
  s.seed = 7;
  return s;
}

TEST(Tolerance, SmallToleranceMatchesTheLinearPrediction) {
  const Design d = test::example("fsae_improved");
  const std::vector<StatisticRef> stats = defaultStatistics(d.vehicle);
  for (Distribution dist : {Distribution::Uniform, Distribution::Normal}) {
    const ToleranceResult r = toleranceStudy(d, stats, spec(0.001, 20000, 2, dist));
    EXPECT_EQ(r.failed, 0);
    for (std::size_t i = 0; i < stats.size(); ++i) {
      const StatisticSummary& s = r.statistics[i];
      ASSERT_GT(s.linear_std, 0.0) << stats[i].label();
      EXPECT_NEAR(s.std / s.linear_std, 1.0, 0.03) << stats[i].label();
      EXPECT_NEAR(s.mean, s.nominal, 4.0 * s.std / std::sqrt(20000.0) + 1e-9) << stats[i].label();
      EXPECT_LE(s.min, s.p05);
      EXPECT_LE(s.p05, s.p95);
      EXPECT_LE(s.p95, s.max);
    }
  }
}

TEST(Tolerance, IdenticalForTheSameSeedWhateverTheThreadCount) {
  const Design d = test::example("fsae_baseline");
  const std::vector<StatisticRef> stats = defaultStatistics(d.vehicle);
  const ToleranceResult one = toleranceStudy(d, stats, spec(0.01, 3000, 1));
  const ToleranceResult two = toleranceStudy(d, stats, spec(0.01, 3000, 2));
  const ToleranceResult five = toleranceStudy(d, stats, spec(0.01, 3000, 5));
  for (std::size_t i = 0; i < stats.size(); ++i) {
    for (const ToleranceResult* other : {&two, &five}) {
      EXPECT_EQ(one.statistics[i].mean, other->statistics[i].mean);
      EXPECT_EQ(one.statistics[i].std, other->statistics[i].std);
      EXPECT_EQ(one.statistics[i].p05, other->statistics[i].p05);
      EXPECT_EQ(one.statistics[i].max, other->statistics[i].max);
    }
  }
  ToleranceSpec other_seed = spec(0.01, 3000, 2);
  other_seed.seed = 8;
  EXPECT_NE(toleranceStudy(d, stats, other_seed).statistics[0].mean, one.statistics[0].mean);
}

TEST(Tolerance, SamplesThatCannotAssembleAreCountedNotDropped) {
  const Design d = test::example("fsae_baseline");
  const std::vector<StatisticRef> stats = {{Motion::Heave, Metric::Camber, Statistic::Static}, {Motion::Heave, Metric::Toe, Statistic::MaxAbsChange}};
  ToleranceSpec s = spec(0.0, 500, 2);
  // The lower outer joint anywhere from just off its own pivot axis (x = 4.62) to far outboard:
  // an arm too short to swing through +-2 in of travel, some of the time.
  s.tolerance[coordinateIndex(HardPoint::LowerOuter, 0)] = 19.4;
  const ToleranceResult r = toleranceStudy(d, stats, s);
  EXPECT_GT(r.failed, 0);
  EXPECT_LT(r.failed, 500);
  EXPECT_EQ(r.failed, r.failed_by[static_cast<int>(Feasibility::CannotAssemble)] + r.failed_by[static_cast<int>(Feasibility::Degenerate)] +
                          r.failed_by[static_cast<int>(Feasibility::MetricUndefined)]);
  for (const StatisticSummary& x : r.statistics) EXPECT_TRUE(std::isfinite(x.mean) && std::isfinite(x.std));
}

TEST(Tolerance, AStatisticNoCoordinateMovesIsConstant) {
  // The wheel given by its angles: static camber is -1.5 deg whatever the hard points, so its
  // samples differ from it by round-off only, and its ratio to the linear std would be 0/0.
  nlohmann::json j = nlohmann::json::parse(io::designFileText(test::example("fsae_baseline")));
  j["hardpoints"].erase("contact_patch");
  j["wheel"] = {{"static_camber", -1.5}};
  const Design by_angles = io::parseDesign(j.dump(), "angles.json");
  const std::vector<StatisticRef> stats = {{Motion::Heave, Metric::Camber, Statistic::Static},
                                           {Motion::Heave, Metric::Camber, Statistic::Gain}};
  const ToleranceResult r = toleranceStudy(by_angles, stats, spec(0.01, 2000, 2));
  ASSERT_EQ(r.failed, 0);
  const StatisticSummary& fixed = r.statistics[0];
  EXPECT_TRUE(fixed.constant);
  EXPECT_NEAR(fixed.nominal, -1.5, 1e-12);
  EXPECT_EQ(fixed.linear_std, 0.0);
  EXPECT_EQ(fixed.std, 0.0);
  for (double v : {fixed.mean, fixed.min, fixed.max, fixed.p05, fixed.p95}) EXPECT_EQ(v, fixed.nominal);
  EXPECT_TRUE(fixed.histogram.empty());
  // Its camber gain still spreads, as the linear estimate says.
  const StatisticSummary& gain = r.statistics[1];
  EXPECT_FALSE(gain.constant);
  EXPECT_NEAR(gain.std / gain.linear_std, 1.0, 0.05);
  int counted = 0;
  for (int n : gain.histogram) counted += n;
  EXPECT_EQ(counted, 2000);
  // With the contact patch given, static camber follows the wheel centre and the patch.
  const ToleranceResult by_patch = toleranceStudy(test::example("fsae_baseline"), {stats[0]}, spec(0.01, 2000, 2));
  EXPECT_FALSE(by_patch.statistics[0].constant);
  EXPECT_NEAR(by_patch.statistics[0].std / by_patch.statistics[0].linear_std, 1.0, 0.05);
}

TEST(Scan, RowsAreTheReanalysedDesignsAndFailuresAreKeptApart) {
  const Design d = test::example("fsae_baseline");
  const std::vector<StatisticRef> stats = {{Motion::Heave, Metric::RollCenterHeight, Statistic::Static}, {Motion::Heave, Metric::Camber, Statistic::Gain}};
  const std::vector<ScanRow> rows = scan(d, stats, HardPoint::LowerOuter, 1, 4.0, 6.0, 4);
  ASSERT_EQ(rows.size(), 5u);
  for (const ScanRow& r : rows) {
    ASSERT_EQ(r.feasibility, Feasibility::Ok);
    Design moved = d;
    moved.hardpoints[HardPoint::LowerOuter].y = r.value;
    EXPECT_NEAR(r.statistics[0], reanalysed(moved, stats[0]), 1e-9);
    EXPECT_NEAR(r.statistics[1], reanalysed(moved, stats[1]), 1e-9);
  }
  // Raising the lower outer joint above its inner pivots lowers the roll centre.
  EXPECT_LT(rows.back().statistics[0], rows.front().statistics[0]);
  // Moving the lower outer joint inboard, toward its own pivot axis, leaves an arm too short
  // to swing through the travel.
  const std::vector<ScanRow> far = scan(d, stats, HardPoint::LowerOuter, 0, 24.07, 4.8, 20);
  EXPECT_EQ(far.front().feasibility, Feasibility::Ok);
  EXPECT_NE(far.back().feasibility, Feasibility::Ok);
  for (const ScanRow& r : far) EXPECT_EQ(r.statistics.empty(), r.feasibility != Feasibility::Ok);
}

}  // namespace
}  // namespace slasim

#include <fstream>

#include "slasim/io/study_inputs.hpp"

namespace slasim {
namespace {

TEST(Tolerance, PerPointTolerancesPerturbOnlyTheirCoordinates) {
  const std::string path = ::testing::TempDir() + "/per_point.json";
  std::ofstream(path) << R"({ "tie_rod_inner": [0, 0.01, 0] })";
  for (const char* name : {"fsae_baseline", "fsae_baseline_iso_mm"}) {
    const Design d = test::example(name);
    ToleranceSpec s;
    s.tolerance = io::readTolerances(0.0, path, 10.0);
    s.samples = 4000;
    const std::vector<StatisticRef> stats = {{Motion::Heave, Metric::Toe, Statistic::Gain}, {Motion::Heave, Metric::Camber, Statistic::Gain}};
    const ToleranceResult r = toleranceStudy(d, stats, s);
    const std::optional<Sensitivity> j = sensitivity(d, stats);
    ASSERT_TRUE(j);
    // Only the file's y of the tie rod inner joint moves (its 'y' is lateral in iso8855).
    const int c = coordinateIndex(HardPoint::TieRodInner, 1);
    EXPECT_EQ(j->coordinates[c], "tie_rod_inner.y");
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(r.statistics[i].linear_std, std::abs(j->jacobian[i][c]) * 0.01 / std::sqrt(3.0), 1e-15);
      EXPECT_NEAR(r.statistics[i].std / r.statistics[i].linear_std, 1.0, 0.05) << name << " " << stats[i].label();
    }
  }
}

}  // namespace
}  // namespace slasim
