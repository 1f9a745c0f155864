// The wheel as designers set it: static camber and toe by the contact patch, a spindle point or
// angles, all giving one wheel; static toe as a yawed copy of the zero-toe design; bad wheels.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;
using P = HardPoint;

json baseline() { return json::parse(io::designFileText(test::example("fsae_baseline"))); }

Design read(const json& j) { return io::parseDesign(j.dump(), "w.json"); }

std::string errorOf(const json& j) {
  try {
    read(j);
  } catch (const io::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

void expectSameAnalysis(const Analysis& a, const Analysis& b, double tolerance) {
  ASSERT_EQ(a.heave().sweep.positions.size(), b.heave().sweep.positions.size());
  for (std::size_t k = 0; k < a.heave().sweep.positions.size(); ++k)
    for (int i = 0; i < kMetricCount; ++i) {
      ASSERT_EQ(a.heave().sweep.positions[k].metrics.defined[i], b.heave().sweep.positions[k].metrics.defined[i]);
      if (a.heave().sweep.positions[k].metrics.defined[i]) {
        EXPECT_NEAR(a.heave().sweep.positions[k].metrics.values[i], b.heave().sweep.positions[k].metrics.values[i], tolerance)
            << kMetricInfo[i].name;
      }
    }
  for (int i = 0; i < kMetricCount; ++i)
    if (a.heave().gains.defined[i]) { EXPECT_NEAR(a.heave().gains.values[i], b.heave().gains.values[i], tolerance) << kMetricInfo[i].name; }
  for (int i = 0; i < kMetricCount; ++i)
    if (a.result(Motion::Roll)->gains.defined[i]) { EXPECT_NEAR(a.result(Motion::Roll)->gains.values[i], b.result(Motion::Roll)->gains.values[i], tolerance) << kMetricInfo[i].name; }
}

TEST(WheelSetting, ContactPatchSpindleAndAnglesGiveOneWheel) {
  // Static camber -1.5 deg, zero toe, the seed's wheel centre: the lowest point of that wheel on
  // the ground is where the contact-patch form puts its patch.
  const double camber = -1.5 * M_PI / 180.0;
  const json base = baseline();
  const std::vector<double> w = base["hardpoints"]["wheel_center"];
  const double radius = w[1] / std::cos(camber);
  const Vec3<double> s0{std::cos(camber), -std::sin(camber), 0.0};
  json by_patch = base, by_spindle = base, by_angles = base;
  // The lowest point: C = W + r (-sin c, -cos c, 0), on the ground for r = W.y / cos c.
  by_patch["hardpoints"]["contact_patch"] = {w[0] - radius * std::sin(camber), 0.0, w[2]};
  by_spindle["hardpoints"].erase("contact_patch");
  by_spindle["hardpoints"]["spindle"] = {w[0] - 3.0 * s0.x, w[1] - 3.0 * s0.y, w[2] - 3.0 * s0.z};
  by_angles["hardpoints"].erase("contact_patch");
  by_angles["wheel"] = {{"static_camber", -1.5}, {"static_toe", 0.0}};
  const Design a = read(by_patch), b = read(by_spindle), c = read(by_angles);
  EXPECT_EQ(b.layout.wheel.form, WheelForm::Spindle);
  EXPECT_EQ(c.layout.wheel.form, WheelForm::Angles);
  const Analysis ra = analyze(a), rb = analyze(b), rc = analyze(c);
  EXPECT_NEAR(ra.ride()[Metric::Camber], -1.5, 1e-12);
  EXPECT_NEAR(ra.ride()[Metric::Toe], 0.0, 1e-12);
  expectSameAnalysis(ra, rb, 1e-9);
  expectSameAnalysis(ra, rc, 1e-9);
  // The derived contact patch is the lowest point, on the ground.
  EXPECT_TRUE(test::near(b.hardpoints[P::ContactPatch], a.hardpoints[P::ContactPatch], 1e-12));
  EXPECT_NEAR(rb.corner.ride_contact.y, 0.0, 1e-12);
}

TEST(WheelSetting, StaticToeIsTheZeroToeDesignYawedAboutTheContactPatch) {
  // Turn every point of the baseline by yaw t about the vertical through its contact patch: the
  // same corner, toed by t. Given with a spindle point (or angles) it must analyse to the same
  // curves, toe offset by t, every gain unchanged.
  const double t = 0.5;  // deg, toe-in
  const Design zero = test::example("fsae_baseline");
  const Vec3<double> pivot = zero.hardpoints[P::ContactPatch];
  // ISO yaw: toe-in of the left wheel turns its front toward the centreline (-x): rotate by -t.
  const double yaw = -t * M_PI / 180.0;
  auto turn = [&](const Vec3<double>& p) {
    const Vec3<double> r = p - pivot;
    return pivot + Vec3<double>{r.x * std::cos(yaw) + r.z * std::sin(yaw), r.y, -r.x * std::sin(yaw) + r.z * std::cos(yaw)};
  };
  json toed = baseline();
  for (auto& [name, xyz] : toed["hardpoints"].items()) {
    const Vec3<double> p = turn(Vec3<double>{xyz[0], xyz[1], xyz[2]});
    xyz = {p.x, p.y, p.z};
  }
  toed["hardpoints"].erase("contact_patch");
  toed["wheel"] = {{"static_camber", 0.0}, {"static_toe", t}};
  toed.erase("steering");
  const Design d = read(toed);
  const Analysis a = analyze(zero), b = analyze(d);
  auto p = [](const Analysis& x, std::size_t k) { return x.heave().sweep.positions[k].pose(); };
  EXPECT_NEAR(b.ride()[Metric::Toe], t, 1e-12);
  for (std::size_t k = 0; k < a.heave().sweep.positions.size(); ++k) {
    const Metrics<double>& ma = a.heave().sweep.positions[k].metrics;
    const Metrics<double>& mb = b.heave().sweep.positions[k].metrics;
    EXPECT_NEAR(mb[Metric::Toe], ma[Metric::Toe] + t, 1e-9);
    EXPECT_NEAR(mb[Metric::Camber], ma[Metric::Camber], 1e-9);
    EXPECT_NEAR(p(b, k).travel, p(a, k).travel, 1e-12);
  }
  // (Caster, trail, scrub and the roll centres are measured in the chassis axes, which the yaw
  // turned with the corner: they differ. The wheel's own angles do not.)
  for (Metric m : {Metric::Camber, Metric::Toe})
    EXPECT_NEAR(*b.statistic(m, Statistic::Gain), *a.statistic(m, Statistic::Gain), 1e-9) << info(m).name;
  EXPECT_NEAR(*b.statistic(Metric::Toe, Statistic::MaxAbsChange), *a.statistic(Metric::Toe, Statistic::MaxAbsChange), 1e-9);
  // The same wheel by a spindle point on the turned spin axis.
  (void)p;
  json by_spindle = toed;
  by_spindle.erase("wheel");
  const std::vector<double> w = by_spindle["hardpoints"]["wheel_center"];
  const Vec3<double> s = turn(Vec3<double>{1, 0, 0} + pivot) - pivot;
  by_spindle["hardpoints"]["spindle"] = {w[0] - 2.0 * s.x, w[1] - 2.0 * s.y, w[2] - 2.0 * s.z};
  expectSameAnalysis(b, analyze(read(by_spindle)), 1e-9);
  // Steer angles count from the static toe: with the rack centred both wheels are straight.
  toed["steering"] = {{"rack_travel", 2.0}};
  const Analysis steered = analyze(read(toed));
  EXPECT_NEAR(steered.result(Motion::Steer)->sweep.ride().metrics[Metric::SteerLeft], 0.0, 1e-12);
  EXPECT_NEAR(steered.result(Motion::Steer)->sweep.ride().metrics[Metric::Toe], t, 1e-12);
}

TEST(WheelSetting, TheWheelGivenTwoWaysThatDisagreeIsAnError) {
  json both = baseline();
  both["hardpoints"]["spindle"] = {22.0, 9.8, 0.3};  // toe and camber the contact patch does not have
  EXPECT_CONTAINS(errorOf(both), "w.json: hardpoints.contact_patch: is not the lowest point of the wheel that the spindle gives");
  json at_centre = baseline();
  at_centre["hardpoints"].erase("contact_patch");
  at_centre["hardpoints"]["spindle"] = at_centre["hardpoints"]["wheel_center"];
  EXPECT_CONTAINS(errorOf(at_centre), "w.json: hardpoints.spindle: coincides with wheel_center");
  json outboard = baseline();
  outboard["hardpoints"].erase("contact_patch");
  outboard["hardpoints"]["spindle"] = {27.0, 9.75, 0.0};
  EXPECT_CONTAINS(errorOf(outboard), "w.json: hardpoints.spindle: must lie inboard of wheel_center");
  json steep = baseline();
  steep["wheel"] = {{"static_camber", 50.0}};
  steep["hardpoints"].erase("contact_patch");
  EXPECT_CONTAINS(errorOf(steep), "w.json: wheel.static_camber: must lie within ±45 deg, not 50");
  json two = baseline();
  two["hardpoints"].erase("contact_patch");
  two["hardpoints"]["spindle"] = {22.0, 9.75, 0.0};
  two["wheel"] = {{"static_toe", 1.0}};
  EXPECT_CONTAINS(errorOf(two), "w.json: wheel: give the spin axis one way");
  json none = baseline();
  none["hardpoints"].erase("contact_patch");
  EXPECT_CONTAINS(errorOf(none), "w.json: hardpoints: needs contact_patch, or a spindle point");
  // A contact patch that does agree with the angles is accepted.
  json agree = baseline();
  agree["wheel"] = {{"static_camber", 0.0}, {"static_toe", 0.0}};
  EXPECT_NO_THROW(read(agree));
}

TEST(WheelSetting, TheDesignFileRoundTripsEveryForm) {
  json angles = baseline();
  angles["hardpoints"].erase("contact_patch");
  angles["wheel"] = {{"static_camber", -1.0}, {"static_toe", 0.2}};
  json spindle = baseline();
  spindle["hardpoints"].erase("contact_patch");
  spindle["hardpoints"]["spindle"] = {22.0, 9.8, 0.1};
  for (const json& j : {baseline(), angles, spindle}) {
    const Design d = read(j);
    const Design again = io::parseDesign(io::designFileText(d), "again.json");
    expectSameAnalysis(analyze(d), analyze(again), 0.0);
  }
}

}  // namespace
}  // namespace slasim
