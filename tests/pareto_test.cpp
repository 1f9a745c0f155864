// Trade-off fronts (src/optimize/pareto.cpp) on the parallelogram with the contact patch's x
// and the wheel centre's height free, where the front is known in closed form: the points on
// it, non-dominated, their ends the single-target optima, each point its design re-analysed, a
// value target as B, another target that cannot be met, one point, progress and cancellation.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optimize/search.hpp"
#include "slasim/optimize.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

constexpr double kDeg = M_PI / 180.0;

// The parallelogram with the contact patch's lateral place c and the wheel centre's height w
// free: camber a = atan((22 - c) / w), scrub b = c - 20 (the kingpin is vertical at x = 20).
// Holding a, the least scrub is b = 2 - w tan(a) with w as large as the bounds allow (c must stay
// in [21, 23]): the front b(a) = 2 - 7 tan a (a < 0), 2 - 9 tan a (0 <= a <= atan 1/9), 1 above.
double analyticFront(double a_deg) {
  const double t = std::tan(a_deg * M_PI / 180.0);
  if (t < 0.0) return 2.0 - 7.0 * t;
  return std::max(1.0, 2.0 - 9.0 * t);
}

Problem analyticFrontProblem() {
  Problem p;
  p.design = test::parallelogram();
  p.design.analysis.travel = 2.0;
  p.design.analysis.steps = 4;
  Variable c{P::ContactPatch, 0, 21.0, 23.0, "contact_patch.x", {}};
  Variable w{P::WheelCenter, 1, 7.0, 9.0, "wheel_center.y", {}};
  p.variables = {c, w};
  Target camber;
  camber.metric = Metric::Camber;
  camber.value = 0.0;
  camber.tolerance = 30.0;  // held by the front
  Target scrub;
  scrub.metric = Metric::ScrubRadius;
  scrub.max = 5.0;  // minimised by the front
  p.targets = {camber, scrub};
  return p;
}

// Moved from optimize_extensions_test.cpp.
TEST(Pareto, TracesAnAnalyticFrontWithinOnePercent) {
  const Problem p = analyticFrontProblem();
  const ParetoFront f = paretoFront(p, 0, 1, 9, {});
  EXPECT_NEAR(f.a_min, -std::atan(1.0 / 7.0) * 180.0 / M_PI, 1e-3);
  EXPECT_NEAR(f.a_max, std::atan(1.0 / 7.0) * 180.0 / M_PI, 1e-3);
  ASSERT_EQ(f.points.size(), 9u);
  for (const ParetoPoint& pt : f.points) {
    EXPECT_TRUE(pt.met);
    EXPECT_NEAR(pt.b, analyticFront(pt.a), 0.01 * analyticFront(pt.a)) << "at A = " << pt.a;
  }
  for (std::size_t k = 1; k < f.points.size(); ++k) EXPECT_LT(f.points[k - 1].a, f.points[k].a);
}

TEST(Pareto, NoPointDominatesAnotherAndTheEndsAreTheSingleTargetOptima) {
  // Camber as a max target (smaller is better) and scrub minimised: along the front, a larger A
  // never has a larger B. Each end is a single-target optimum: A's least value (the contact
  // patch out at 23, the wheel centre down at 7, -atan(1/7)) and B's least value, 1 (the contact
  // patch in at 21), which the optimizer also finds alone.
  Problem p = analyticFrontProblem();
  p.targets[0].value.reset();
  p.targets[0].max = 30.0;
  const ParetoFront f = paretoFront(p, 0, 1, 7, {});
  ASSERT_EQ(f.points.size(), 7u);
  for (std::size_t i = 0; i < f.points.size(); ++i)
    for (std::size_t j = 0; j < f.points.size(); ++j) {
      const ParetoPoint &u = f.points[i], &v = f.points[j];
      EXPECT_FALSE(v.a < u.a - 1e-6 && v.b < u.b - 1e-3 * u.b) << "(" << v.a << ", " << v.b << ") dominates (" << u.a << ", " << u.b << ")";
    }
  // A's single-target optima, each by its own search, against the closed form.
  const OptimizeOptions o;
  optimizer::Search lowest(p, o, {0, 1}), highest(p, o, {0, 1}), least_b(p, o, {0, 1});
  lowest.setObjective({0, 1.0, std::nullopt});
  highest.setObjective({0, -1.0, std::nullopt});
  least_b.setObjective({1, 1.0, std::nullopt});
  const double a_lo = reanalyseTargets(p, lowest.smallestChange(p.start()))[0];
  const double a_hi = reanalyseTargets(p, highest.smallestChange(p.start()))[0];
  const double b_best = reanalyseTargets(p, least_b.smallestChange(p.start()))[1];
  EXPECT_NEAR(a_lo, -std::atan(1.0 / 7.0) / kDeg, 1e-6);
  EXPECT_NEAR(a_hi, std::atan(1.0 / 7.0) / kDeg, 1e-6);
  EXPECT_NEAR(b_best, 1.0, 1e-6);
  EXPECT_NEAR(f.a_min, a_lo, 1e-6);
  EXPECT_NEAR(f.a_max, a_hi, 1e-6);
  // The first point is at A's optimum, where only one design is left (scrub 3); the last at
  // A's other end, which is also B's optimum.
  EXPECT_NEAR(f.points.front().a, a_lo, 1e-4);
  EXPECT_NEAR(f.points.front().b, 3.0, 0.01 * 3.0);
  EXPECT_NEAR(f.points.back().a, a_hi, 1e-4);
  EXPECT_NEAR(f.points.back().b, b_best, 0.01);
  double best = INFINITY;
  for (const ParetoPoint& pt : f.points) best = std::min(best, pt.b);
  EXPECT_NEAR(best, b_best, 0.01);
}

TEST(Pareto, EachPointIsItsDesignReanalysedWithinTheBounds) {
  const Problem p = analyticFrontProblem();
  const ParetoFront f = paretoFront(p, 0, 1, 4, {});
  EXPECT_EQ(f.a, 0);
  EXPECT_EQ(f.b, 1);
  ASSERT_EQ(f.points.size(), 4u);
  for (const ParetoPoint& pt : f.points) {
    ASSERT_EQ(pt.x.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_GE(pt.x[i], p.variables[i].lower - 1e-12);
      EXPECT_LE(pt.x[i], p.variables[i].upper + 1e-12);
    }
    const std::vector<double> s = reanalyseTargets(p, pt.x);
    EXPECT_EQ(s[0], pt.a);
    EXPECT_EQ(s[1], pt.b);
    // ... and the closed forms of the two statistics at that design.
    EXPECT_NEAR(pt.a, std::atan((22.0 - pt.x[0]) / pt.x[1]) / kDeg, 1e-9);
    EXPECT_NEAR(pt.b, pt.x[0] - 20.0, 1e-9);
  }
  // A is held at equal steps across its range.
  const double span = f.a_max - f.a_min;
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(f.points[k].a, f.a_min + span * k / 3.0, 1e-3 * span);
  EXPECT_FALSE(f.stages.empty());
  EXPECT_GE(f.seconds, 0.0);
}

TEST(Pareto, AValueTargetAsBIsBroughtAsNearItsValueAsAAllows) {
  // B = scrub 1.3 +- 0.01: at camber a the scrubs within reach are 2 - w tan(a) for w in [7, 9],
  // and c = 20 + b in [21, 23]: B is 1.3 where that range holds it, else its nearer end.
  Problem p = analyticFrontProblem();
  p.targets[1].max.reset();
  p.targets[1].value = 1.3;
  p.targets[1].tolerance = 0.01;
  const ParetoFront f = paretoFront(p, 0, 1, 6, {});
  ASSERT_EQ(f.points.size(), 6u);
  int at_value = 0;
  for (const ParetoPoint& pt : f.points) {
    const double t = std::tan(pt.a * kDeg);
    const double lo = std::max(1.0, std::min(2.0 - 7.0 * t, 2.0 - 9.0 * t));
    const double hi = std::min(3.0, std::max(2.0 - 7.0 * t, 2.0 - 9.0 * t));
    const double expected = std::clamp(1.3, lo, hi);
    EXPECT_NEAR(pt.b, expected, 1e-4) << "at A = " << pt.a;
    at_value += std::abs(expected - 1.3) < 1e-12 ? 1 : 0;
  }
  EXPECT_GE(at_value, 1);  // the range of A holds some points where B reaches its value
}

TEST(Pareto, AnotherTargetThatCannotBeMetMarksEveryPoint) {
  // Toe is 0 whatever the contact patch and wheel centre do.
  Problem p = analyticFrontProblem();
  p.targets.push_back(test::valueTarget(Metric::Toe, Statistic::Static, 5.0, 0.01));
  OptimizeOptions o;
  o.max_evaluations = 300;
  const ParetoFront f = paretoFront(p, 0, 1, 3, o);
  ASSERT_EQ(f.points.size(), 3u);
  for (const ParetoPoint& pt : f.points) {
    EXPECT_FALSE(pt.met);
    EXPECT_NEAR(reanalyseTargets(p, pt.x)[2], 0.0, 1e-9);
  }
}

TEST(Pareto, OnePointIsAtAsLeastValue) {
  const Problem p = analyticFrontProblem();
  const ParetoFront f = paretoFront(p, 0, 1, 1, {});
  ASSERT_EQ(f.points.size(), 1u);
  EXPECT_NEAR(f.points[0].a, f.a_min, 1e-4);
  EXPECT_NEAR(f.points[0].b, 3.0, 0.03);
}

// Moved from optimize_extensions_test.cpp.
TEST(Pareto, ReportsOneRunAndStopsAtThePointsReached) {
  const Problem p = analyticFrontProblem();
  // The whole front heard as one run: evaluations never go back, each report names its search.
  std::vector<std::string> stages;
  int last = 0;
  bool monotonic = true;
  OptimizeOptions o;
  o.progress = [&](const OptimizeProgress& r) {
    monotonic = monotonic && r.evaluations >= last;
    last = r.evaluations;
    stages.emplace_back(r.stage);
  };
  const ParetoFront whole = paretoFront(p, 0, 1, 5, o);
  EXPECT_FALSE(whole.cancelled);
  EXPECT_TRUE(monotonic);
  // The count runs on across the searches (the last report may precede a stage's last few).
  int total = 0, first_search = 0;
  for (const StageSummary& s : whole.stages) {
    total += s.evaluations;
    if (s.stage.rfind("feasible: ", 0) == 0) first_search += s.evaluations;
  }
  EXPECT_GT(last, first_search);
  EXPECT_LE(last, total);
  auto heard = [&](const std::string& prefix) {
    return std::any_of(stages.begin(), stages.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
  };
  EXPECT_TRUE(heard("feasible: "));
  EXPECT_TRUE(heard("range of A: "));
  EXPECT_TRUE(heard("point 5 of 5: "));

  // Stopped during the third point's search: the two points before it, and no more.
  bool stop = false;
  OptimizeOptions s;
  s.progress = [&](const OptimizeProgress& r) { stop = stop || std::string(r.stage).rfind("point 3 of 5: ", 0) == 0; };
  s.should_stop = [&] { return stop; };
  const ParetoFront cut = paretoFront(p, 0, 1, 5, s);
  EXPECT_TRUE(cut.cancelled);
  ASSERT_EQ(cut.points.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(cut.points[k].a, whole.points[k].a, 1e-6);
}

}  // namespace
}  // namespace slasim
