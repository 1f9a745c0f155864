// Curve statistics (include/slasim/statistics.hpp, src/core/statistics.cpp): every Statistic
// (static, gain, slope, max_abs_change, min, max) with and without a window, on a five-sample
// curve whose answers are worked out by hand in the comments, on a hand-built Sweep, on Jets
// (the derivative of the extreme sample, of the least-squares slope), on the closed-form
// parallelogram of test_support.hpp, and against plain loops over the positions of real sweeps;
// the names, units and unit scales of the statistics.
#include <cmath>
#include <optional>
#include <vector>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "slasim/jet.hpp"
#include "slasim/statistics.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using S = Statistic;

// The hand curve: at -2 .. 2, values 3, -1, 0.5, 4, 2; ride value 0.5, gain 7.
//  - min -1 (at -1), max 4 (at 1);
//  - |v - ride| = 2.5, 1.5, 0, 3.5, 1.5: max_abs_change 3.5;
//  - slope: mean at 0, sum at v = -6 + 1 + 0 + 4 + 4 = 3, sum at^2 = 10: 0.3.
std::vector<CurveSample<double>> handCurve() {
  return {{-2.0, 3.0, true}, {-1.0, -1.0, true}, {0.0, 0.5, true}, {1.0, 4.0, true}, {2.0, 2.0, true}};
}

std::optional<double> ofHand(Statistic s, const std::optional<Window>& w = std::nullopt) {
  return curveStatistic(s, handCurve(), 0.5, 7.0, w);
}

TEST(CurveStatistic, EveryStatisticOfTheHandCurve) {
  EXPECT_EQ(ofHand(S::Static), 0.5);
  EXPECT_EQ(ofHand(S::Gain), 7.0);
  EXPECT_EQ(ofHand(S::Min), -1.0);
  EXPECT_EQ(ofHand(S::Max), 4.0);
  EXPECT_EQ(ofHand(S::MaxAbsChange), 3.5);
  ASSERT_TRUE(ofHand(S::Slope));
  EXPECT_NEAR(*ofHand(S::Slope), 0.3, 1e-15);
}

TEST(CurveStatistic, AWindowKeepsOnlyItsSamples) {
  // [0, 2]: values 0.5, 4, 2; mean at 1, sum dx v = -0.5 + 2 = 1.5, sum dx^2 = 2: slope 0.75.
  const Window right{0.0, 2.0};
  EXPECT_EQ(ofHand(S::Min, right), 0.5);
  EXPECT_EQ(ofHand(S::Max, right), 4.0);
  EXPECT_EQ(ofHand(S::MaxAbsChange, right), 3.5);
  EXPECT_NEAR(*ofHand(S::Slope, right), 0.75, 1e-15);
  // [-2, -1]: values 3, -1: the slope of two points, -4; the change from the ride 2.5.
  const Window left{-2.0, -1.0};
  EXPECT_EQ(ofHand(S::Min, left), -1.0);
  EXPECT_EQ(ofHand(S::Max, left), 3.0);
  EXPECT_EQ(ofHand(S::MaxAbsChange, left), 2.5);
  EXPECT_NEAR(*ofHand(S::Slope, left), -4.0, 1e-15);
  // Static and gain are the ride's, whatever the window.
  EXPECT_EQ(ofHand(S::Static, left), 0.5);
  EXPECT_EQ(ofHand(S::Gain, Window{5.0, 6.0}), 7.0);
}

TEST(CurveStatistic, TooFewSamplesInTheWindowIsNoValue) {
  // One sample: every extreme is that sample, but a slope needs two.
  const Window ride{-0.5, 0.5};
  EXPECT_EQ(ofHand(S::Min, ride), 0.5);
  EXPECT_EQ(ofHand(S::Max, ride), 0.5);
  EXPECT_EQ(ofHand(S::MaxAbsChange, ride), 0.0);
  EXPECT_FALSE(ofHand(S::Slope, ride));
  // None at all.
  const Window outside{5.0, 6.0};
  for (S s : {S::Slope, S::Min, S::Max, S::MaxAbsChange}) EXPECT_FALSE(ofHand(s, outside)) << name(s);
}

TEST(CurveStatistic, WindowsAreInclusiveToOneBillionth) {
  // 1 + 5e-10 still holds the sample at 1 (slope of 4 -> 2 over one unit: -2); 1 + 2e-9 does not.
  EXPECT_NEAR(*ofHand(S::Slope, Window{1.0 + 5e-10, 2.0}), -2.0, 1e-15);
  EXPECT_EQ(ofHand(S::Max, Window{1.0 + 5e-10, 2.0 - 5e-10}), 4.0);
  EXPECT_FALSE(ofHand(S::Slope, Window{1.0 + 2e-9, 2.0}));
  EXPECT_EQ(ofHand(S::Max, Window{1.0 + 2e-9, 2.0}), 2.0);
  const Window unit{-1.0, 1.0};
  EXPECT_TRUE(unit.contains(-1.0 - 9e-10));
  EXPECT_FALSE(unit.contains(1.0 + 1.1e-9));
}

TEST(CurveStatistic, AnUndefinedSampleInTheWindowIsNoValueOutsideItNoMatter) {
  std::vector<CurveSample<double>> c = handCurve();
  c[0].defined = false;  // at -2
  for (S s : {S::Slope, S::Min, S::Max, S::MaxAbsChange}) EXPECT_FALSE(curveStatistic(s, c, 0.5, 7.0, std::nullopt)) << name(s);
  const Window rest{-1.0, 2.0};
  EXPECT_EQ(curveStatistic(S::Min, c, 0.5, 7.0, rest), -1.0);
  EXPECT_EQ(curveStatistic(S::Max, c, 0.5, 7.0, rest), 4.0);
  // The statistics of the ride alone do not look at the curve.
  EXPECT_EQ(curveStatistic(S::Static, c, 0.5, 7.0, std::nullopt), 0.5);
  EXPECT_EQ(curveStatistic(S::Gain, c, 0.5, 7.0, std::nullopt), 7.0);
}

TEST(CurveStatistic, MaxAbsChangeIsPositiveWhenTheExtremeIsBelowTheRide) {
  const std::vector<CurveSample<double>> c = {{-1.0, 1.0, true}, {0.0, 0.5, true}, {1.0, -6.0, true}};
  EXPECT_EQ(curveStatistic(S::MaxAbsChange, c, 0.5, 0.0, std::nullopt), 6.5);
  EXPECT_EQ(curveStatistic(S::Min, c, 0.5, 0.0, std::nullopt), -6.0);
}

TEST(CurveStatistic, JetsCarryTheDerivativeOfTheExtremeSampleAndOfTheSlope) {
  using J = ceres::Jet<double, 3>;
  // Sample k's derivative is e_k (three samples), the ride is the middle one.
  auto jet = [](double v, int k) { return J(v, k); };
  const std::vector<CurveSample<J>> c = {{-1.0, jet(1.0, 0), true}, {0.0, jet(0.5, 1), true}, {1.0, jet(-6.0, 2), true}};
  const J ride = c[1].value;
  const J gain(7.0);
  // max_abs_change = -(v2 - v1): derivative (0, 1, -1).
  const J change = *curveStatistic(S::MaxAbsChange, c, ride, gain, std::nullopt);
  EXPECT_EQ(change.a, 6.5);
  EXPECT_EQ(change.v[0], 0.0);
  EXPECT_EQ(change.v[1], 1.0);
  EXPECT_EQ(change.v[2], -1.0);
  // min is sample 2, max sample 0.
  const J lo = *curveStatistic(S::Min, c, ride, gain, std::nullopt);
  const J hi = *curveStatistic(S::Max, c, ride, gain, std::nullopt);
  EXPECT_EQ(lo.v[2], 1.0);
  EXPECT_EQ(lo.v[0] + lo.v[1], 0.0);
  EXPECT_EQ(hi.v[0], 1.0);
  EXPECT_EQ(hi.v[1] + hi.v[2], 0.0);
  // slope = sum dx_k v_k / sum dx^2 = (v2 - v0) / 2: value -3.5, derivative (-1/2, 0, 1/2).
  const J slope = *curveStatistic(S::Slope, c, ride, gain, std::nullopt);
  EXPECT_NEAR(slope.a, -3.5, 1e-15);
  EXPECT_NEAR(slope.v[0], -0.5, 1e-15);
  EXPECT_NEAR(slope.v[1], 0.0, 1e-15);
  EXPECT_NEAR(slope.v[2], 0.5, 1e-15);
}

// A sweep built by hand (no kinematics): camber on the hand curve at the five positions, the
// ride the middle one.
Sweep handSweep() {
  Sweep s;
  s.positions.resize(5);
  const std::vector<CurveSample<double>> c = handCurve();
  for (std::size_t k = 0; k < c.size(); ++k) {
    s.positions[k].at = c[k].at;
    s.positions[k].metrics.set(Metric::Camber, c[k].value);
  }
  s.ride_index = 2;
  return s;
}

TEST(SweepStatistic, OfAHandBuiltSweep) {
  const Sweep s = handSweep();
  Metrics<double> gains;
  gains.set(Metric::Camber, 7.0);
  EXPECT_EQ(statistic(s, gains, Metric::Camber, S::Static), 0.5);
  EXPECT_EQ(statistic(s, gains, Metric::Camber, S::Gain), 7.0);
  EXPECT_EQ(statistic(s, gains, Metric::Camber, S::Min), -1.0);
  EXPECT_EQ(statistic(s, gains, Metric::Camber, S::Max), 4.0);
  EXPECT_EQ(statistic(s, gains, Metric::Camber, S::MaxAbsChange), 3.5);
  EXPECT_NEAR(*statistic(s, gains, Metric::Camber, S::Slope), 0.3, 1e-15);
  EXPECT_NEAR(*statistic(s, gains, Metric::Camber, S::Slope, Window{0.0, 2.0}), 0.75, 1e-15);
  // A metric no position has: nothing, for every statistic.
  for (int i = 0; i < kStatisticCount; ++i) EXPECT_FALSE(statistic(s, gains, Metric::Toe, static_cast<S>(i))) << kStatisticNames[i];
  // The gain comes from the gains alone.
  EXPECT_FALSE(statistic(s, Metrics<double>{}, Metric::Camber, S::Gain));
  EXPECT_EQ(statistic(s, Metrics<double>{}, Metric::Camber, S::Max), 4.0);
}

TEST(SweepStatistic, AnUndefinedRideLeavesOnlyWindowsWithoutIt) {
  Sweep s = handSweep();
  s.positions[2].metrics.unset(Metric::Camber);
  Metrics<double> gains;
  gains.set(Metric::Camber, 7.0);
  EXPECT_FALSE(statistic(s, gains, Metric::Camber, S::Static));
  EXPECT_FALSE(statistic(s, gains, Metric::Camber, S::MaxAbsChange, Window{1.0, 2.0}));  // relative to the ride
  EXPECT_FALSE(statistic(s, gains, Metric::Camber, S::Min));
  EXPECT_EQ(statistic(s, gains, Metric::Camber, S::Min, Window{1.0, 2.0}), 2.0);
  EXPECT_EQ(statistic(s, gains, Metric::Camber, S::Gain), 7.0);
}

TEST(SweepStatistic, AnEmptySweepHasNoStatistic) {
  const Sweep s;
  Metrics<double> gains;
  gains.set(Metric::Camber, 7.0);
  for (int i = 0; i < kStatisticCount; ++i) EXPECT_FALSE(statistic(s, gains, Metric::Camber, static_cast<S>(i))) << kStatisticNames[i];
}

TEST(SweepStatistic, CurveOfListsEveryPositionInOrder) {
  Sweep s = handSweep();
  s.positions[3].metrics.unset(Metric::Camber);
  const std::vector<CurveSample<double>> c = curveOf(s, Metric::Camber);
  ASSERT_EQ(c.size(), 5u);
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_EQ(c[k].at, s.positions[k].at);
    EXPECT_EQ(c[k].defined, k != 3);
    if (k != 3) {
      EXPECT_EQ(c[k].value, handCurve()[k].value);
    }
  }
}

// The parallelogram (test_support.hpp): h = 0.1 k, k = -30 .. 30; arm angle alpha = asin(h / 15);
// track change 30 (cos(alpha) - 1), roll-centre height -(7 + 15 cos(alpha)) tan(alpha), camber 0,
// the FVIC at infinity (no FVSA length).
double trackChange(double h) { return 30.0 * (std::sqrt(1.0 - h * h / 225.0) - 1.0); }
double rollCentre(double h) {
  const double a = std::asin(h / 15.0);
  return -(7.0 + 15.0 * std::cos(a)) * std::tan(a);
}

// The least-squares slope of f at h = 0.1 k for k = first .. last, by the textbook formula.
template <typename F>
double leastSquaresSlope(F f, int first, int last) {
  double mean_h = 0.0, mean_f = 0.0;
  const int n = last - first + 1;
  for (int k = first; k <= last; ++k) {
    mean_h += 0.1 * k / n;
    mean_f += f(0.1 * k) / n;
  }
  double sxy = 0.0, sxx = 0.0;
  for (int k = first; k <= last; ++k) {
    sxy += (0.1 * k - mean_h) * (f(0.1 * k) - mean_f);
    sxx += (0.1 * k - mean_h) * (0.1 * k - mean_h);
  }
  return sxy / sxx;
}

TEST(SweepStatistic, TheParallelogramsStatisticsInClosedForm) {
  const Analysis a = test::analyzeDesign(test::parallelogram());
  ASSERT_EQ(a.heave().sweep.positions.size(), 61u);
  const double end = trackChange(3.0);  // 30 (sqrt(0.96) - 1) = -0.6061
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::Static), 0.0, 1e-12);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::Gain), 0.0, 1e-12);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::Min), end, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::Max), 0.0, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::MaxAbsChange), -end, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::Min, Window{1.0, 2.0}), trackChange(2.0), 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::Max, Window{1.0, 2.0}), trackChange(1.0), 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, S::Slope, Window{1.0, 2.0}), leastSquaresSlope(trackChange, 10, 20), 1e-9);
  // The roll centre falls through the travel: its max at full rebound, its min at full jounce.
  const double top = rollCentre(-3.0);  // 4.4288
  EXPECT_NEAR(top, 4.4288, 1e-4);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, S::Max), top, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, S::Min), -top, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, S::MaxAbsChange), top, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, S::Gain), -22.0 / 15.0, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, S::Slope), leastSquaresSlope(rollCentre, -30, 30), 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, S::Slope, Window{-0.5, 1.5}), leastSquaresSlope(rollCentre, -5, 15), 1e-9);
  // Camber never changes.
  for (int i = 0; i < kStatisticCount; ++i) EXPECT_NEAR(*a.statistic(Metric::Camber, static_cast<S>(i)), 0.0, 1e-9) << kStatisticNames[i];
  // No FVSA length anywhere (the arms are parallel): no statistic of it either.
  for (int i = 0; i < kStatisticCount; ++i) EXPECT_FALSE(a.statistic(Metric::FvsaLength, static_cast<S>(i))) << kStatisticNames[i];
}

// Moved from analytic_cases_test.cpp.
TEST(SweepStatistic, SlopeOfAStraightLineIsItsSlope) {
  const Analysis a = test::analyzeDesign(test::parallelogram());
  // Track change is 2 (15 cos(alpha) - 15): even in travel, so its least-squares slope over a
  // symmetric window is zero, while camber (constant) has zero slope everywhere.
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, Statistic::Slope), 0.0, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::Slope, Window{0.0, 3.0}), 0.0, 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, Statistic::Min), 2.0 * (15.0 * std::cos(std::asin(0.2)) - 15.0), 1e-9);
  EXPECT_NEAR(*a.statistic(Metric::TrackChange, Statistic::Max), 0.0, 1e-9);
}

// Each statistic of a sweep by a plain loop over its positions: the reference the library is
// checked against on real sweeps.
struct ByHand {
  std::optional<double> min, max, change, slope;
};

ByHand byHand(const Sweep& s, Metric m, const std::optional<Window>& w) {
  const double ride = s.ride().metrics[m];
  std::vector<double> at, v;
  for (const SweepPosition& p : s.positions) {
    if (w && (p.at < w->from - 1e-9 || p.at > w->to + 1e-9)) continue;
    if (!p.metrics.has(m)) return {};
    at.push_back(p.at);
    v.push_back(p.metrics[m]);
  }
  ByHand r;
  if (at.empty()) return r;
  r.min = r.max = v[0];
  r.change = 0.0;
  for (double x : v) {
    r.min = std::min(*r.min, x);
    r.max = std::max(*r.max, x);
    r.change = std::max(*r.change, std::abs(x - ride));
  }
  if (at.size() >= 2) {
    const double n = static_cast<double>(at.size());
    double sa = 0, sv = 0, saa = 0, sav = 0;
    for (std::size_t k = 0; k < at.size(); ++k) {
      sa += at[k];
      sv += v[k];
      saa += at[k] * at[k];
      sav += at[k] * v[k];
    }
    r.slope = (n * sav - sa * sv) / (n * saa - sa * sa);
  }
  return r;
}

void expectAsByHand(const Analysis& a, Motion motion, const std::optional<Window>& w) {
  const MotionResult& r = *a.result(motion);
  int checked = 0;
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric m = static_cast<Metric>(i);
    if (!belongsTo(m, motion) || !r.sweep.ride().metrics.has(m)) continue;
    SCOPED_TRACE(info(m).name);
    const ByHand h = byHand(r.sweep, m, w);
    ASSERT_TRUE(h.min && h.slope);
    const double scale = 1.0 + std::abs(*h.max) + std::abs(*h.min);
    EXPECT_NEAR(*a.statistic(motion, m, S::Min, w), *h.min, 1e-12 * scale);
    EXPECT_NEAR(*a.statistic(motion, m, S::Max, w), *h.max, 1e-12 * scale);
    EXPECT_NEAR(*a.statistic(motion, m, S::MaxAbsChange, w), *h.change, 1e-12 * scale);
    EXPECT_NEAR(*a.statistic(motion, m, S::Slope, w), *h.slope, 1e-9 * (1.0 + std::abs(*h.slope)));
    EXPECT_EQ(*a.statistic(motion, m, S::Static, w), r.sweep.ride().metrics[m]);
    EXPECT_EQ(*a.statistic(motion, m, S::Gain, w), r.gains[m]);
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST(SweepStatistic, RealSweepsAgreeWithLoopsOverTheirPositions) {
  const Analysis base = test::analyzeDesign(test::example("fsae_baseline"));
  expectAsByHand(base, Motion::Heave, std::nullopt);
  expectAsByHand(base, Motion::Heave, Window{-1.0, 0.5});
  expectAsByHand(base, Motion::Steer, std::nullopt);
  expectAsByHand(base, Motion::Steer, Window{0.0, 0.6});
  expectAsByHand(base, Motion::Roll, std::nullopt);
  expectAsByHand(base, Motion::Roll, Window{-1.0, 2.0});
  const Analysis spring = test::analyzeDesign(test::example("fsae_pushrod"));
  expectAsByHand(spring, Motion::Heave, Window{0.0, 2.0});
  // The doc's figure: the baseline's toe changes by 2.054 deg at full jounce (docs/output-files.md).
  EXPECT_NEAR(*base.statistic(Metric::Toe, S::MaxAbsChange), 2.054, 1e-3);
}

TEST(StatisticNames, RoundTripAndKinds) {
  for (int i = 0; i < kStatisticCount; ++i) {
    const S s = static_cast<S>(i);
    EXPECT_EQ(statisticFromName(name(s)), s);
  }
  EXPECT_EQ(name(S::MaxAbsChange), "max_abs_change");
  EXPECT_FALSE(statisticFromName("mean"));
  EXPECT_FALSE(statisticFromName("Static"));
  EXPECT_FALSE(statisticFromName(""));
  EXPECT_TRUE(isPerMotion(S::Gain) && isPerMotion(S::Slope));
  EXPECT_FALSE(isPerMotion(S::Static) || isPerMotion(S::Min) || isPerMotion(S::Max) || isPerMotion(S::MaxAbsChange));
  EXPECT_TRUE(isExtreme(S::Min) && isExtreme(S::Max) && isExtreme(S::MaxAbsChange));
  EXPECT_FALSE(isExtreme(S::Static) || isExtreme(S::Gain) || isExtreme(S::Slope));
}

TEST(StatisticUnits, TheMetricsUnitOrItPerTheMotionsVariable) {
  const Units in = Units::Inch, mm = Units::Millimetre;
  EXPECT_EQ(statisticUnit(Metric::Camber, S::Static, Motion::Heave, in), "deg");
  EXPECT_EQ(statisticUnit(Metric::Camber, S::Gain, Motion::Heave, in), "deg/in");
  EXPECT_EQ(statisticUnit(Metric::Camber, S::Slope, Motion::Heave, mm), "deg/mm");
  EXPECT_EQ(statisticUnit(Metric::MechanicalTrail, S::MaxAbsChange, Motion::Heave, mm), "mm");
  EXPECT_EQ(statisticUnit(Metric::RollCenterHeight, S::Gain, Motion::Heave, in), "in/in");
  EXPECT_EQ(statisticUnit(Metric::MotionRatio, S::Max, Motion::Heave, in), "in/in");
  EXPECT_EQ(statisticUnit(Metric::MotionRatio, S::Gain, Motion::Heave, in), "1/in");
  EXPECT_EQ(statisticUnit(Metric::WheelRate, S::Min, Motion::Heave, mm), "N/mm");
  EXPECT_EQ(statisticUnit(Metric::AntiDive, S::Gain, Motion::Heave, mm), "%/mm");
  EXPECT_EQ(statisticUnit(Metric::CamberGroundLeft, S::Gain, Motion::Roll, in), "deg/deg");
  EXPECT_EQ(statisticUnit(Metric::RollCenterLateral, S::Slope, Motion::Roll, mm), "mm/deg");
  EXPECT_EQ(statisticUnit(Metric::SteerLeft, S::Gain, Motion::Steer, in), "deg/in");
  EXPECT_EQ(statisticUnit(Metric::SteeringRatio, S::Gain, Motion::Steer, mm), "1/mm");
}

TEST(StatisticUnits, ScalesBetweenInchesAndMillimetres) {
  const Units in = Units::Inch, mm = Units::Millimetre;
  EXPECT_DOUBLE_EQ(statisticScale(Metric::Camber, S::Static, Motion::Heave, in, mm), 1.0);
  EXPECT_DOUBLE_EQ(statisticScale(Metric::Camber, S::Gain, Motion::Heave, in, mm), 1.0 / 25.4);
  EXPECT_DOUBLE_EQ(statisticScale(Metric::Camber, S::Gain, Motion::Heave, mm, in), 25.4);
  EXPECT_DOUBLE_EQ(statisticScale(Metric::MechanicalTrail, S::Max, Motion::Heave, in, mm), 25.4);
  EXPECT_DOUBLE_EQ(statisticScale(Metric::MechanicalTrail, S::Slope, Motion::Heave, in, mm), 1.0);
  EXPECT_DOUBLE_EQ(statisticScale(Metric::RollCenterLateral, S::Gain, Motion::Roll, in, mm), 25.4);
  EXPECT_DOUBLE_EQ(statisticScale(Metric::CamberGroundLeft, S::Gain, Motion::Roll, in, mm), 1.0);
  // 1 lbf/in = 4.4482216152605 N / 25.4 mm; per inch of travel, once more / 25.4.
  EXPECT_NEAR(statisticScale(Metric::WheelRate, S::Static, Motion::Heave, in, mm), 4.4482216152605 / 25.4, 1e-15);
  EXPECT_NEAR(statisticScale(Metric::WheelRate, S::Gain, Motion::Heave, in, mm), 4.4482216152605 / (25.4 * 25.4), 1e-15);
  EXPECT_DOUBLE_EQ(statisticScale(Metric::WheelRate, S::Gain, Motion::Heave, in, in), 1.0);
  // Round trips.
  EXPECT_NEAR(statisticScale(Metric::WheelRate, S::Gain, Motion::Heave, in, mm) *
                  statisticScale(Metric::WheelRate, S::Gain, Motion::Heave, mm, in),
              1.0, 1e-15);
}

// The scales take a statistic of the inch baseline to the same statistic of its millimetre copy.
TEST(StatisticUnits, TheScaleTakesTheInchBaselineToItsMillimetreCopy) {
  const Analysis in = test::analyzeDesign(test::example("fsae_baseline"));
  const Analysis mm = test::analyzeDesign(test::example("fsae_baseline_iso_mm"));
  for (Metric m : {Metric::Camber, Metric::MechanicalTrail, Metric::RollCenterHeight, Metric::ScrubRadius}) {
    for (S s : {S::Static, S::Gain, S::Slope, S::Max}) {
      const double scale = statisticScale(m, s, Motion::Heave, Units::Inch, Units::Millimetre);
      const double expected = *in.statistic(m, s) * scale;
      EXPECT_NEAR(*mm.statistic(m, s, Window{-25.4, 50.8}), *in.statistic(m, s, Window{-1.0, 2.0}) * scale,
                  1e-7 * (1.0 + std::abs(expected)))
          << info(m).name << "." << name(s);
      EXPECT_NEAR(*mm.statistic(m, s), expected, 1e-7 * (1.0 + std::abs(expected))) << info(m).name << "." << name(s);
    }
  }
}

}  // namespace
}  // namespace slasim
