// The same corner in millimetres and the ISO 8855 frame gives the same angles, lengths scaled
// by 25.4, and gains scaled by the unit of travel.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace slasim {
namespace {

// How a value of quantity q scales from inches to millimetres (angles and ratios do not).
double scaleOf(Quantity q) { return q == Quantity::Length ? 25.4 : 1.0; }

void expectScaled(const MotionResult& in, const MotionResult& mm) {
  const Motion motion = in.sweep.motion;
  const double variable = scaleOf(info(motion).quantity);
  ASSERT_EQ(in.sweep.positions.size(), mm.sweep.positions.size());
  for (std::size_t k = 0; k < in.sweep.positions.size(); ++k) {
    const SweepPosition& a = in.sweep.positions[k];
    const SweepPosition& b = mm.sweep.positions[k];
    EXPECT_NEAR(b.at, variable * a.at, 1e-9);
    for (int i = 0; i < kMetricCount; ++i) {
      ASSERT_EQ(a.metrics.defined[i], b.metrics.defined[i]) << kMetricInfo[i].name;
      if (!a.metrics.defined[i]) continue;
      const double scale = scaleOf(kMetricInfo[i].quantity);
      EXPECT_NEAR(b.metrics.values[i], scale * a.metrics.values[i], 1e-8 * scale) << info(motion).name << " " << kMetricInfo[i].name;
    }
  }
  for (int i = 0; i < kMetricCount; ++i) {
    ASSERT_EQ(in.gains.defined[i], mm.gains.defined[i]) << kMetricInfo[i].name;
    if (!in.gains.defined[i]) continue;
    // Gains are per unit of the motion variable: per mm = per in / 25.4 in heave.
    const double scale = scaleOf(kMetricInfo[i].quantity) / variable;
    EXPECT_NEAR(mm.gains.values[i], scale * in.gains.values[i], 1e-9 * std::max(1.0, scale)) << kMetricInfo[i].name;
  }
}

TEST(FramesAndUnits, IsoMillimetreCornerMatchesTheInchCorner) {
  const Analysis in = test::analyzeDesign(test::example("fsae_baseline"));
  const Analysis mm = test::analyzeDesign(test::example("fsae_baseline_iso_mm"));
  expectScaled(in.heave(), mm.heave());
  ASSERT_TRUE(in.result(Motion::Roll) && mm.result(Motion::Roll));
  expectScaled(*in.result(Motion::Roll), *mm.result(Motion::Roll));
  for (std::size_t k = 0; k < in.cornering.size(); ++k) {
    EXPECT_NEAR(mm.cornering[k].roll_angle, in.cornering[k].roll_angle, 1e-9);
    EXPECT_NEAR(mm.cornering[k].lateral, 25.4 * in.cornering[k].lateral, 1e-7);
    EXPECT_NEAR(mm.cornering[k].height, 25.4 * in.cornering[k].height, 1e-7);
  }
}

TEST(FramesAndUnits, FrameConversionRoundTrips) {
  const Vec3<double> iso{1.0, 2.0, 3.0};
  const Vec3<double> s = toSlasim(Frame::Iso8855, iso);
  EXPECT_EQ(s.x, 2.0);  // iso y (left)  = slasim x
  EXPECT_EQ(s.y, 3.0);  // iso z (up)    = slasim y
  EXPECT_EQ(s.z, 1.0);  // iso x (fwd)   = slasim z
  const Vec3<double> back = fromSlasim(Frame::Iso8855, s);
  EXPECT_EQ(back.x, 1.0);
  EXPECT_EQ(back.y, 2.0);
  EXPECT_EQ(back.z, 3.0);
  for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(s[slasimAxis(Frame::Iso8855, axis)], iso[axis]);
}

// Roll stiffness beside its customary unit: the same moment per degree in both design units.
TEST(FramesAndUnits, RollStiffnessHasACustomaryUnitThatAgreesAcrossUnits) {
  const auto mm = customaryUnit(Quantity::RollStiffness, Units::Millimetre);
  const auto in = customaryUnit(Quantity::RollStiffness, Units::Inch);
  ASSERT_TRUE(mm && in);
  EXPECT_EQ(mm->name, "N·m/deg");
  EXPECT_EQ(in->name, "lbf·ft/deg");
  EXPECT_NEAR(695620.0 * mm->factor, 695.62, 1e-9);  // the user's 695,620 N·mm/deg
  // 1 lbf·ft = 1.3558179483 N·m, independently of the factors under test.
  const double k_in = 1000.0;  // lbf·in/deg
  const double k_mm = k_in * unitScale(Quantity::RollStiffness, Units::Inch, Units::Millimetre);
  EXPECT_NEAR(k_mm * mm->factor, k_in * in->factor * 1.3558179483, 1e-6);
  EXPECT_FALSE(customaryUnit(Quantity::Stiffness, Units::Millimetre));
  EXPECT_FALSE(customaryUnit(Quantity::Angle, Units::Inch));
}

}  // namespace
}  // namespace slasim
