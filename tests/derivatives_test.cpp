// Exact derivatives, for every motion: the gain against a central difference over the motion
// variable; double and Jet giving the same values; Jet derivatives with respect to the hard
// points (through each motion's implicit solve) against central differences of re-solved designs.
#include <cmath>
#include <vector>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "slasim/gains.hpp"
#include "slasim/jet.hpp"
#include "slasim/objective.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

constexpr int kCoordinates = 3 * kCornerPointCount;  // the linkage's points' coordinates (ten points at most)
using Jet30 = ceres::Jet<double, kCoordinates>;

// The points whose coordinates are seeded: the linkage's own (a double wishbone's ten, a strut's
// nine), in enum order; point k's coordinates are the Jet's slots 3k, 3k+1, 3k+2.
std::vector<HardPoint> seededPoints(const Design& d) {
  std::vector<HardPoint> out;
  const PointSet linkage = PointSet::corner(d.layout.suspension);
  for (int i = 0; i < kHardPointCount; ++i)
    if (linkage.has(static_cast<HardPoint>(i))) out.push_back(static_cast<HardPoint>(i));
  return out;
}

HardPoints<Jet30> seeded(const Design& d, const HardPoints<double>& h) {
  HardPoints<Jet30> out = h.cast<Jet30>();
  const std::vector<HardPoint> points = seededPoints(d);
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int axis = 0; axis < 3; ++axis) out[points[k]][axis] = Jet30(h[points[k]][axis], static_cast<int>(3 * k) + axis);
  return out;
}
HardPoints<Jet30> seeded(const Design& d) { return seeded(d, d.hardpoints); }

// The design with its `motion` swept over +-q in one step each way.
Design withRange(Design d, Motion motion, double q) {
  switch (motion) {
    case Motion::Heave: d.analysis.travel = 2.0 * q; d.analysis.steps = 1; break;
    case Motion::Steer: d.steering->rack_travel = 2.0 * q; d.steering->steps = 1; break;
    case Motion::Roll: d.analysis.roll = q; d.analysis.roll_steps = 1; break;
  }
  return d;
}

// The metrics of `motion` at +q (or -q), for any scalar: solved in double, lifted to T.
template <typename T>
Metrics<T> metricsAt(const Design& d, const HardPoints<T>& h, Motion motion, double q, bool negative = false,
                     const MetricSet& wanted = {}) {
  const Corner<double> cd = makeCorner(h.template valuesAs<double>(), d.layout);
  Design e = withRange(d, motion, q);
  e.hardpoints = h.template valuesAs<double>();
  const Sweep s = sweepOf(motion, cd, e);
  EXPECT_TRUE(s.complete());
  const SweepPosition& p = negative ? s.positions.front() : s.positions.back();
  const Corner<T> c = makeCorner(h, d.layout);
  Metrics<T> m;
  std::array<T, 2> inputs;
  AxleState<T> state;
  EXPECT_TRUE(liftedMetrics(s, c, p, wanted, m, inputs, state));
  return m;
}

// The exact gains of `motion` at its ride position, for any scalar.
template <typename T>
Metrics<T> gainsAt(const Design& d, const HardPoints<T>& h, Motion motion, const MetricSet& wanted = {}) {
  const Corner<double> cd = makeCorner(h.template valuesAs<double>(), d.layout);
  Design e = withRange(d, motion, motion == Motion::Roll ? 1.0 : 0.1);
  e.hardpoints = h.template valuesAs<double>();
  const Sweep s = sweepOf(motion, cd, e);
  const Corner<T> c = makeCorner(h, d.layout);
  Metrics<T> m;
  std::array<T, 2> inputs;
  AxleState<T> state;
  EXPECT_TRUE(liftedMetrics(s, c, s.ride(), wanted, m, inputs, state));
  return rideGains(motion, c, s.params, inputs.data(), wanted);
}

struct Case {
  const char* example;
  Motion motion;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.example) + "_" + std::string(slasim::info(info.param.motion).name);
}

class Derivatives : public ::testing::TestWithParam<Case> {
 protected:
  Design design() const { return test::example(GetParam().example); }
  Motion motion() const { return GetParam().motion; }
  // A motion value of sensible size: length unit for heave and steer, degrees for roll.
  double scale(const Design& d) const {
    if (motion() == Motion::Roll) return 1.0;
    return d.units == Units::Millimetre ? 25.4 : 1.0;
  }
};

TEST_P(Derivatives, GainMatchesACentralDifferenceOverTheMotion) {
  const Design d = design();
  const Metrics<double> gains = gainsAt(d, d.hardpoints, motion());
  const double h = 1e-4 * scale(d);
  const Metrics<double> up = metricsAt(d, d.hardpoints, motion(), h);
  const Metrics<double> down = metricsAt(d, d.hardpoints, motion(), h, true);
  int checked = 0;
  for (int i = 0; i < kMetricCount; ++i) {
    if (!gains.defined[i]) continue;
    ASSERT_TRUE(up.defined[i] && down.defined[i]) << kMetricInfo[i].name;
    const double fd = (up.values[i] - down.values[i]) / (2 * h);
    EXPECT_NEAR(gains.values[i], fd, 1e-6 * (1.0 + std::abs(fd))) << kMetricInfo[i].name;
    ++checked;
  }
  EXPECT_GE(checked, 8);
}

TEST_P(Derivatives, DoubleAndJetGiveTheSameValues) {
  const Design d = design();
  const HardPoints<Jet30> hj = seeded(d);
  for (double q : {0.7, 1.5}) {
    const Metrics<double> md = metricsAt(d, d.hardpoints, motion(), q * scale(d));
    const Metrics<Jet30> mj = metricsAt(d, hj, motion(), q * scale(d));
    for (int i = 0; i < kMetricCount; ++i) {
      ASSERT_EQ(md.defined[i], mj.defined[i]) << kMetricInfo[i].name;
      if (md.defined[i]) { EXPECT_NEAR(mj.values[i].a, md.values[i], 1e-10 * (1 + std::abs(md.values[i]))) << kMetricInfo[i].name; }
    }
  }
  const Metrics<double> gd = gainsAt(d, d.hardpoints, motion());
  const Metrics<Jet30> gj = gainsAt(d, hj, motion());
  for (int i = 0; i < kMetricCount; ++i) {
    ASSERT_EQ(gd.defined[i], gj.defined[i]) << kMetricInfo[i].name;
    if (gd.defined[i]) { EXPECT_NEAR(gj.values[i].a, gd.values[i], 1e-10 * (1 + std::abs(gd.values[i]))) << kMetricInfo[i].name; }
  }
}

TEST_P(Derivatives, JetDerivativesWithRespectToHardPointsMatchCentralDifferences) {
  const Design d = design();
  const double unit = d.units == Units::Millimetre ? 25.4 : 1.0;
  const double q = 0.8 * scale(d);
  const HardPoints<Jet30> hj = seeded(d);
  const Metrics<Jet30> mj = metricsAt(d, hj, motion(), q);
  const Metrics<Jet30> gj = gainsAt(d, hj, motion());
  const double step = 1e-5 * unit;
  const std::vector<HardPoint> points = seededPoints(d);
  for (int c = 0; c < 3 * static_cast<int>(points.size()); ++c) {
    const HardPoint point = points[c / 3];
    if (point == HardPoint::ContactPatch && c % 3 != 0) continue;  // stays on the ground below the wheel
    HardPoints<double> plus = d.hardpoints, minus = d.hardpoints;
    plus[point][c % 3] += step;
    minus[point][c % 3] -= step;
    const Metrics<double> mp = metricsAt(d, plus, motion(), q), mm = metricsAt(d, minus, motion(), q);
    const Metrics<double> gp = gainsAt(d, plus, motion()), gm = gainsAt(d, minus, motion());
    for (int i = 0; i < kMetricCount; ++i) {
      if (mj.defined[i]) {
        const double fd = (mp.values[i] - mm.values[i]) / (2 * step);
        EXPECT_NEAR(mj.values[i].v[c], fd, 2e-5 * (1.0 + std::abs(fd))) << kMetricInfo[i].name << " d/d coordinate " << c;
      }
      if (gj.defined[i]) {
        const double fd = (gp.values[i] - gm.values[i]) / (2 * step);
        EXPECT_NEAR(gj.values[i].v[c], fd, 2e-5 * (1.0 + std::abs(fd))) << kMetricInfo[i].name << " gain d/d coordinate " << c;
      }
    }
  }
}

// A metric asked for alone (as a target's metric is under Jets) has the value and the derivatives
// it has among all the metrics, and its gain too; each metric the set leaves out is worked out
// only where another asked-for metric needs it.
TEST_P(Derivatives, AMetricAskedForAloneHasItsValueAndDerivativesAmongAll) {
  const Design d = design();
  const HardPoints<Jet30> hj = seeded(d);
  const double q = 0.8 * scale(d);
  const Metrics<Jet30> all = metricsAt(d, hj, motion(), q);
  const Metrics<Jet30> all_gains = gainsAt(d, hj, motion());
  int checked = 0;
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric metric = static_cast<Metric>(i);
    if (!all.defined[i]) continue;
    const MetricSet alone = MetricSet::none().add(metric);
    const Metrics<Jet30> one = metricsAt(d, hj, motion(), q, false, alone);
    const Metrics<Jet30> gain = gainsAt(d, hj, motion(), alone);
    ASSERT_TRUE(one.has(metric)) << kMetricInfo[i].name;
    EXPECT_DOUBLE_EQ(one[metric].a, all[metric].a) << kMetricInfo[i].name;
    for (int c = 0; c < kCoordinates; ++c) EXPECT_DOUBLE_EQ(one[metric].v[c], all[metric].v[c]) << kMetricInfo[i].name << " d/d " << c;
    ASSERT_EQ(gain.has(metric), all_gains.has(metric)) << kMetricInfo[i].name;
    if (gain.has(metric)) {
      EXPECT_DOUBLE_EQ(gain[metric].a, all_gains[metric].a) << kMetricInfo[i].name << " gain";
      for (int c = 0; c < kCoordinates; ++c) EXPECT_DOUBLE_EQ(gain[metric].v[c], all_gains[metric].v[c]) << kMetricInfo[i].name << " gain d/d " << c;
    }
    ++checked;
  }
  EXPECT_GE(checked, 8);
  // Camber alone leaves the roll-centre group and the rates' metrics undefined: they were skipped.
  const Metrics<Jet30> camber = metricsAt(d, hj, motion(), q, false, MetricSet::none().add(Metric::Camber).add(Metric::CamberGroundLeft));
  EXPECT_FALSE(camber.has(Metric::RollCenterHeight));
  EXPECT_FALSE(camber.has(Metric::KinematicRollCenterHeight));
}

// A corner carried to a wider scalar (widen) is the corner made in that scalar from its hard
// points: the same poses and metrics, values and derivatives, at every input. A member widen()
// forgot would show here.
TEST(WidenedCorner, SolvesAsTheCornerMadeInTheWiderScalar) {
  using J = ceres::Jet<Jet30, 2>;
  for (const char* example : {"fsae_baseline", "fsae_pushrod", "fsae_baseline_iso_mm", "macpherson_front"}) {
    const Design d = test::example(example);
    const Corner<Jet30> c = makeCorner(seeded(d), d.layout);
    const Corner<J> widened = widen<J>(c);
    const Corner<J> made = makeCorner(c.design.template cast<J>(), d.layout);
    ASSERT_EQ(widened.actuation.has_value(), made.actuation.has_value()) << example;
    for (double angle : {-0.08, 0.0, 0.05}) {
      for (double rack : {-0.3, 0.0, 0.4}) {
        const Inputs<J> in{J(Jet30(angle), 0), J(Jet30(rack), 1)};
        Pose<J> a, b;
        ASSERT_EQ(poseAt(widened, in, a), Assembly::Ok) << example;
        ASSERT_EQ(poseAt(made, in, b), Assembly::Ok) << example;
        const Metrics<J> ma = cornerMetrics(widened, d.vehicle, a), mb = cornerMetrics(made, d.vehicle, b);
        for (int i = 0; i < kMetricCount; ++i) {
          ASSERT_EQ(ma.defined[i], mb.defined[i]) << example << " " << kMetricInfo[i].name;
          if (!ma.defined[i]) continue;
          const J& x = ma.values[i];
          const J& y = mb.values[i];
          const double scale = 1e-9 * (1.0 + std::abs(y.a.a));
          EXPECT_NEAR(x.a.a, y.a.a, scale) << example << " " << kMetricInfo[i].name;
          for (int k = 0; k < 2; ++k) EXPECT_NEAR(x.v[k].a, y.v[k].a, 1e-9 * (1.0 + std::abs(y.v[k].a))) << kMetricInfo[i].name;
          for (int k = 0; k < kCoordinates; ++k) EXPECT_NEAR(x.a.v[k], y.a.v[k], 1e-9 * (1.0 + std::abs(y.a.v[k]))) << kMetricInfo[i].name;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, Derivatives,
                         ::testing::Values(Case{"fsae_baseline", Motion::Heave}, Case{"fsae_improved", Motion::Heave},
                                           Case{"rear_inboard_drive", Motion::Heave}, Case{"fsae_baseline_iso_mm", Motion::Heave},
                                           Case{"fsae_baseline", Motion::Steer}, Case{"fsae_baseline", Motion::Roll},
                                           Case{"rear_inboard_drive", Motion::Roll}, Case{"macpherson_front", Motion::Heave},
                                           Case{"macpherson_front", Motion::Steer}, Case{"macpherson_front", Motion::Roll}),
                         caseName);

}  // namespace
}  // namespace slasim
