// The seed's printed values and the reference values of docs/metrics.md, for both seed designs.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace slasim {
namespace {

using test::analyzeDesign;
using test::at;
using test::example;

TEST(ReferenceValues, BaselineStaticValuesMatchTheSeedsPrintout) {
  const Analysis a = analyzeDesign(example("fsae_baseline"));
  const Metrics<double>& r = a.ride();
  // "The caster angle is 5.336 degrees." ... (thesis, Test Case)
  EXPECT_NEAR(r[Metric::Caster], 5.336, 1e-3);
  EXPECT_NEAR(r[Metric::MechanicalTrail], 0.467, 1e-3);
  EXPECT_NEAR(r[Metric::KingpinInclination], 3.891, 1e-3);
  EXPECT_NEAR(r[Metric::ScrubRadius], 0.590, 1e-3);
  EXPECT_NEAR(r[Metric::SpindleLength], 1.253, 1e-3);
  EXPECT_NEAR(r[Metric::Camber], 0.0, 1e-12);
  EXPECT_NEAR(r[Metric::Toe], 0.0, 1e-12);
  EXPECT_NEAR(r[Metric::RollCenterHeight], 2.366, 1e-3);
  EXPECT_NEAR(r[Metric::FvsaLength], 50.67, 1e-2);
  // SVIC at infinity (pivot axes parallel in side view): anti-dive is its limit, 0, not NaN.
  ASSERT_TRUE(r.has(Metric::AntiDive));
  EXPECT_NEAR(r[Metric::AntiDive], 0.0, 1e-9);
  EXPECT_FALSE(r.has(Metric::AntiSquat));
  EXPECT_FALSE(r.has(Metric::AntiLift));
}

TEST(ReferenceValues, BaselineSweep) {
  const Analysis a = analyzeDesign(example("fsae_baseline"));
  ASSERT_EQ(a.heave().sweep.positions.size(), 51u);
  ASSERT_TRUE(a.heave().sweep.complete());
  EXPECT_NEAR(at(a, -2.0).metrics[Metric::Camber], 2.286, 1e-3);
  EXPECT_NEAR(at(a, 2.0).metrics[Metric::Camber], -2.614, 1e-3);
  EXPECT_NEAR(at(a, -2.0).metrics[Metric::Toe], -1.887, 1e-3);
  EXPECT_NEAR(at(a, 2.0).metrics[Metric::Toe], 2.054, 1e-3);
  EXPECT_NEAR(at(a, -2.0).metrics[Metric::RollCenterHeight], 4.516, 1e-3);
  EXPECT_NEAR(at(a, 2.0).metrics[Metric::RollCenterHeight], 0.264, 1e-3);
  for (const SweepPosition& p : a.heave().sweep.positions) EXPECT_NEAR(p.metrics[Metric::AntiDive], 0.0, 1e-9);
}

TEST(ReferenceValues, BaselineGains) {
  const Analysis a = analyzeDesign(example("fsae_baseline"));
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::Gain), -1.221, 1e-3);
  EXPECT_NEAR(*a.statistic(Metric::Toe, Statistic::Gain), 0.985, 1e-3);
  EXPECT_NEAR(*a.statistic(Metric::RollCenterHeight, Statistic::Gain), -1.064, 1e-3);
  EXPECT_NEAR(*a.statistic(Metric::Toe, Statistic::MaxAbsChange), 2.054, 1e-3);
}

TEST(ReferenceValues, ImprovedDesign) {
  const Analysis a = analyzeDesign(example("fsae_improved"));
  const Metrics<double>& r = a.ride();
  EXPECT_NEAR(r[Metric::Camber], -1.469, 1e-3);
  EXPECT_NEAR(r[Metric::RollCenterHeight], 5.234, 1e-3);
  EXPECT_NEAR(r[Metric::AntiDive], 27.06, 1e-2);
  EXPECT_NEAR(r[Metric::Caster], 4.634, 1e-3);
  EXPECT_NEAR(r[Metric::KingpinInclination], 3.378, 1e-3);
  EXPECT_NEAR(at(a, -2.0).metrics[Metric::Camber], 2.720, 1e-3);
  EXPECT_NEAR(at(a, 2.0).metrics[Metric::Camber], -5.877, 1e-3);
  EXPECT_NEAR(at(a, -2.0).metrics[Metric::Toe], 0.401, 1e-3);
  EXPECT_NEAR(at(a, 2.0).metrics[Metric::Toe], -0.406, 1e-3);
  EXPECT_NEAR(at(a, -2.0).metrics[Metric::MechanicalTrail], 0.182, 1e-3);
  EXPECT_NEAR(at(a, 2.0).metrics[Metric::MechanicalTrail], 0.703, 1e-3);
  EXPECT_NEAR(at(a, 2.0).metrics[Metric::AntiDive], 25.52, 1e-2);
  EXPECT_NEAR(*a.statistic(Metric::Camber, Statistic::Gain), -2.146, 1e-3);
  EXPECT_NEAR(*a.statistic(Metric::Toe, Statistic::Gain), -0.198, 1e-3);
}

TEST(ReferenceValues, CorneringRollCentre) {
  const Analysis base = analyzeDesign(example("fsae_baseline"));
  const Analysis improved = analyzeDesign(example("fsae_improved"));
  ASSERT_EQ(base.cornering.size(), 26u);
  const CorneringRollCenter& b = base.cornering.back();
  const CorneringRollCenter& i = improved.cornering.back();
  EXPECT_NEAR(b.travel, 2.0, 1e-12);
  EXPECT_NEAR(b.roll_angle, 4.574, 1e-3);
  EXPECT_NEAR(i.roll_angle, 4.529, 1e-3);
  ASSERT_TRUE(b.defined && i.defined);
  EXPECT_NEAR(b.lateral, -1.306, 1e-3);
  EXPECT_NEAR(b.height, 2.277, 1e-3);
  EXPECT_NEAR(i.lateral, -0.375, 1e-3);
  EXPECT_NEAR(i.height, 5.221, 1e-3);
  // At h = 0 the two lines are mirror images: the roll centre is on the centreline at RCH.
  EXPECT_NEAR(base.cornering.front().lateral, 0.0, 1e-9);
  EXPECT_NEAR(base.cornering.front().height, base.ride()[Metric::RollCenterHeight], 1e-9);
}

}  // namespace
}  // namespace slasim
