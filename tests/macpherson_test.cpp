// The MacPherson strut against independent checks: a planar strut whose camber, track change,
// strut length and roll centre follow from plane geometry by hand; a strut with no offset,
// whose strut axis is its steering axis; the rigid-body constraints at every position of every
// motion; the same strut in other units, frames and on the other side; the motion ratio against
// a difference of the strut's travel.
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/design_reader.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using json = nlohmann::json;
using P = HardPoint;
using V = Vec3<double>;

double dist(const V& a, const V& b) { return norm(a - b); }
double degreesOf(double radians) { return radians * kDegreesPerRadian; }

json exampleJson() {
  std::ifstream in(test::examplePath("macpherson_front"));
  return json::parse(in);
}

// A strut drawn in the front view: the lower arm pivots on a fore-aft axis, the strut is
// vertical and in the same plane (no caster), 3 in inboard of the ball joint, and the tie rod
// runs parallel to the arm 4 in behind it, so the knuckle moves in its plane only.
json planarStrut() {
  return json::parse(R"({
    "name": "planar strut", "units": "in", "suspension": "macpherson",
    "hardpoints": {
      "lower_front_inner": [10, 7, 6], "lower_rear_inner": [10, 7, -6], "lower_outer": [26, 6, 0],
      "strut_top": [23, 27, 0], "strut_lower": [23, 14, 0],
      "wheel_center": [29, 11, 0], "contact_patch": [29, 0, 0],
      "tie_rod_inner": [10, 7, -4], "tie_rod_outer": [26, 6, -4]
    },
    "vehicle": { "axle": "front", "wheelbase": 60, "cg_height": 12 },
    "analysis": { "travel": 6, "steps": 12 }
  })");
}

// The knuckle of the planar strut turns in its plane by theta with the ball joint at p (slasim
// front view: x outboard, y up): its strut axis, fixed in it and vertical at design at distance
// d inboard of the joint, passes through the top mount s. With delta = s - p, the axis and its
// offset give delta = h (-sin t, cos t) - d (cos t, sin t), h = sqrt(|delta|^2 - d^2).
double planarTurn(const V& p, const V& s, double d) {
  const double dx = s.x - p.x, dy = s.y - p.y;
  const double h = std::sqrt(dx * dx + dy * dy - d * d);
  return std::atan2(dy, dx) - std::atan2(h, -d);
}

V turnedInPlane(const V& v, double t) { return {v.x * std::cos(t) - v.y * std::sin(t), v.x * std::sin(t) + v.y * std::cos(t), v.z}; }

TEST(MacPherson, PlanarStrutFollowsPlaneGeometry) {
  const Design d = io::designFromJson(planarStrut(), "planar.json");
  const Analysis a = test::analyzeDesign(d);
  const HardPoints<double>& h = d.hardpoints;
  const V s = h[P::StrutTop];
  const double offset = h[P::LowerOuter].x - h[P::StrutTop].x;  // 3 in
  const double radius = 11.0;
  ASSERT_TRUE(a.heave().sweep.complete());
  ASSERT_EQ(a.heave().sweep.positions.size(), 25u);
  for (const SweepPosition& at : a.heave().sweep.positions) {
    const Pose<double>& pose = at.pose();
    const V p = pointAt(a.corner, pose, P::LowerOuter);
    // The ball joint turns on its arm, in the plane z = 0.
    ASSERT_NEAR(p.z, 0.0, 1e-12);
    ASSERT_NEAR(std::hypot(p.x - 10.0, p.y - 7.0), std::hypot(16.0, 1.0), 1e-12);
    const double t = planarTurn(p, s, offset);
    const V w = p + turnedInPlane(h[P::WheelCenter] - h[P::LowerOuter], t);
    const V contact = w + V{std::sin(t), -std::cos(t), 0.0} * radius;
    const V strut_lower = p + turnedInPlane(h[P::StrutLower] - h[P::LowerOuter], t);
    const Metrics<double>& m = at.metrics;
    EXPECT_NEAR(m[Metric::Camber], -degreesOf(t), 1e-9) << at.at;
    EXPECT_NEAR(m[Metric::Toe], 0.0, 1e-9) << at.at;
    EXPECT_NEAR(m[Metric::Caster], 0.0, 1e-9) << at.at;
    EXPECT_NEAR(at.at, contact.y, 1e-9);  // travel: the lowest point's height from the ground
    EXPECT_NEAR(m[Metric::TrackChange], 2.0 * (contact.x - 29.0), 1e-9) << at.at;
    EXPECT_NEAR(m[Metric::StrutLength], dist(s, strut_lower), 1e-9) << at.at;
    EXPECT_NEAR(m[Metric::StrutTravel], 13.0 - dist(s, strut_lower), 1e-9) << at.at;
    // Kingpin inclination: the line from the ball joint to the top mount.
    EXPECT_NEAR(m[Metric::KingpinInclination], degreesOf(std::atan2(p.x - s.x, s.y - p.y)), 1e-9) << at.at;
    // Roll centre: the front-view instant centre is where the arm's line (pivot to ball joint)
    // meets the line through the top mount perpendicular to the strut; the force line from the
    // contact point through it crosses the centreline at the roll centre.
    const double ux = -std::sin(t), uy = std::cos(t);       // the strut axis
    const double ax = p.x - 10.0, ay = p.y - 7.0;           // the arm's line from the pivot (10, 7)
    // pivot + k (ax, ay) on the top line: ((pivot + k a) - s) . u = 0
    const double k = ((s.x - 10.0) * ux + (s.y - 7.0) * uy) / (ax * ux + ay * uy);
    const double fx = 10.0 + k * ax, fy = 7.0 + k * ay;
    EXPECT_NEAR(m[Metric::RollCenterHeight], -contact.x * (fy - contact.y) / (fx - contact.x), 1e-7) << at.at;
    EXPECT_NEAR(m[Metric::FvsaLength], contact.x - fx, 1e-7) << at.at;
  }
  // The case is not trivial: the knuckle turns (camber changes) and the strut shortens in jounce.
  EXPECT_GT(std::abs(a.heave().sweep.positions.back().metrics[Metric::Camber]), 0.2);
  EXPECT_GT(a.heave().sweep.positions.back().metrics[Metric::StrutTravel], 2.0);
}

// With strut_lower on the line from the ball joint to the top mount, the strut axis is the
// steering axis at every position: caster and kingpin inclination are the strut's angles.
TEST(MacPherson, StrutWithoutOffsetIsItsOwnSteeringAxis) {
  json j = exampleJson();
  const json& hp = j["hardpoints"];
  json lower = json::array();
  for (int i = 0; i < 3; ++i) lower.push_back(hp["lower_outer"][i].get<double>() + 0.55 * (hp["strut_top"][i].get<double>() - hp["lower_outer"][i].get<double>()));
  j["hardpoints"]["strut_lower"] = lower;
  const Design d = io::designFromJson(j, "no_offset.json");
  const Analysis a = test::analyzeDesign(d);
  int checked = 0;
  for (Motion motion : {Motion::Heave, Motion::Steer}) {
    ASSERT_TRUE(a.result(motion) && a.result(motion)->sweep.complete());
    for (const SweepPosition& at : a.result(motion)->sweep.positions) {
      const Pose<double>& pose = at.pose();
      const V p = pointAt(a.corner, pose, P::LowerOuter);
      const V l = pointAt(a.corner, pose, P::StrutLower);
      const V s = d.hardpoints[P::StrutTop];
      const V steering = normalized(s - p);
      EXPECT_LT(norm(cross(strutState(pose).strut_axis, steering)), 1e-12);
      EXPECT_NEAR(dot(strutState(pose).strut_axis, steering), 1.0, 1e-12);
      EXPECT_LT(norm(cross(l - p, steering)), 1e-9);  // strut_lower stays on the steering axis
      EXPECT_NEAR(at.metrics[Metric::StrutLength], dist(s, l), 1e-9);
      EXPECT_NEAR(dist(p, l), 0.55 * dist(d.hardpoints[P::StrutTop], d.hardpoints[P::LowerOuter]), 1e-9);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 51 + 41);
}

// Every position of every motion: the arm keeps its length, the knuckle is rigid (its points
// keep their distances), the tie rod keeps its length to its rack-displaced inner joint, and the
// strut axis passes through the top mount.
TEST(MacPherson, RigidLinksHoldAtEveryPositionOfEveryMotion) {
  const Design d = test::example("macpherson_front");
  const Analysis a = test::analyzeDesign(d);
  const HardPoints<double>& h = d.hardpoints;
  const double tol = 1e-9 * 1000.0;  // lengths of about a metre, in millimetres
  int checked = 0;
  for (Motion motion : {Motion::Heave, Motion::Steer, Motion::Roll}) {
    const MotionResult* r = a.result(motion);
    ASSERT_TRUE(r && r->sweep.complete()) << info(motion).name;
    for (const SweepPosition& at : r->sweep.positions) {
      for (const Pose<double>* pose : {&at.state.left, &at.state.right}) {
        if (motion == Motion::Heave && pose == &at.state.right) continue;
        auto x = [&](P point) { return pointAt(a.corner, *pose, point); };
        EXPECT_NEAR(dist(x(P::LowerOuter), h[P::LowerFrontInner]), dist(h[P::LowerOuter], h[P::LowerFrontInner]), tol);
        EXPECT_NEAR(dist(x(P::LowerOuter), h[P::LowerRearInner]), dist(h[P::LowerOuter], h[P::LowerRearInner]), tol);
        EXPECT_NEAR(dist(x(P::TieRodOuter), x(P::TieRodInner)), dist(h[P::TieRodOuter], h[P::TieRodInner]), tol);
        EXPECT_NEAR(x(P::TieRodInner).y, h[P::TieRodInner].y, tol);  // the rack moves it across only
        for (auto [first, second] : {std::pair{P::LowerOuter, P::StrutLower}, std::pair{P::LowerOuter, P::TieRodOuter},
                                     std::pair{P::StrutLower, P::TieRodOuter}, std::pair{P::LowerOuter, P::WheelCenter},
                                     std::pair{P::StrutLower, P::WheelCenter}, std::pair{P::TieRodOuter, P::WheelCenter}})
          EXPECT_NEAR(dist(x(first), x(second)), dist(h[first], h[second]), tol) << name(first) << "-" << name(second);
        // strut_top on the strut axis (the line through strut_lower along the axis).
        const V to_top = h[P::StrutTop] - x(P::StrutLower);
        EXPECT_LT(norm(cross(to_top, strutState(*pose).strut_axis)), tol);
        EXPECT_GT(dot(to_top, strutState(*pose).strut_axis), 0.0);
        EXPECT_NEAR(pose->strut_length, norm(to_top), tol);
        // The strut axis keeps its place in the knuckle: its angle to the knuckle's line
        // strut_lower -> lower_outer is the design's.
        const V in_knuckle = normalized(x(P::LowerOuter) - x(P::StrutLower));
        const V at_design = normalized(h[P::LowerOuter] - h[P::StrutLower]);
        EXPECT_NEAR(dot(in_knuckle, strutState(*pose).strut_axis), dot(at_design, normalized(h[P::StrutTop] - h[P::StrutLower])), 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 51 + 2 * 41 + 2 * 21);
}

// The motion ratio is the strut's travel per wheel travel: against a central difference of the
// strut's travel over a finely stepped sweep, and the wheel rate against the spring's force
// differentiated by virtual work (k MR^2 + F dMR/dtravel), from differences too.
TEST(MacPherson, MotionRatioAndWheelRateMatchDifferencesOfTheStrutsTravel) {
  Design d = test::example("macpherson_front");
  d.analysis.travel = 40.0;
  d.analysis.steps = 400;  // 0.05 mm steps
  const Analysis a = test::analyzeDesign(d);
  const std::vector<SweepPosition>& ps = a.heave().sweep.positions;
  const double k = *d.layout.actuation.rate, preload = d.layout.actuation.preload;
  for (std::size_t i = 50; i + 50 < ps.size(); i += 50) {
    const double step = ps[i + 1].at - ps[i - 1].at;
    const double ratio = (ps[i + 1].metrics[Metric::StrutTravel] - ps[i - 1].metrics[Metric::StrutTravel]) / step;
    EXPECT_NEAR(ps[i].metrics[Metric::MotionRatio], ratio, 1e-6) << ps[i].at;
    EXPECT_DOUBLE_EQ(ps[i].metrics[Metric::SpringTravel], ps[i].metrics[Metric::StrutTravel]);
    const double ratio_change = (ps[i + 1].metrics[Metric::MotionRatio] - ps[i - 1].metrics[Metric::MotionRatio]) / step;
    const double mr = ps[i].metrics[Metric::MotionRatio];
    const double force = preload + k * ps[i].metrics[Metric::StrutTravel];
    EXPECT_NEAR(ps[i].metrics[Metric::WheelRate], k * mr * mr + force * ratio_change, 1e-4) << ps[i].at;
  }
}

// The same strut in slasim axes and inches, and as a right-hand corner: the same numbers, the
// lengths in their unit.
json inSlasimInches(const json& iso_mm) {
  json j = iso_mm;
  j["units"] = "in";
  j["frame"] = "slasim";
  for (auto& [key, p] : j["hardpoints"].items()) p = json::array({p[1].get<double>() / 25.4, p[2].get<double>() / 25.4, p[0].get<double>() / 25.4});
  const double lbf = 4.4482216152605;
  j["actuation"]["spring"]["rate"] = j["actuation"]["spring"]["rate"].get<double>() * 25.4 / lbf;
  j["actuation"]["spring"]["preload"] = j["actuation"]["spring"]["preload"].get<double>() / lbf;
  for (const char* key : {"wheelbase", "cg_height"}) j["vehicle"][key] = j["vehicle"][key].get<double>() / 25.4;
  for (auto& c : j["loads"]) {  // forces into slasim axes and lbf
    const json f = c["force"];
    c["force"] = json::array({f[1].get<double>() / lbf, f[2].get<double>() / lbf, f[0].get<double>() / lbf});
  }
  j["analysis"]["travel"] = j["analysis"]["travel"].get<double>() / 25.4;
  j["steering"]["rack_travel"] = j["steering"]["rack_travel"].get<double>() / 25.4;
  j["steering"]["c_factor"] = j["steering"]["c_factor"].get<double>() / 25.4;
  return j;
}

void expectSameMetrics(const Analysis& a, const Analysis& b, double length_scale, double tol, const char* what,
                       std::initializer_list<Motion> motions = {Motion::Heave, Motion::Steer, Motion::Roll}) {
  for (Motion motion : motions) {
    const Sweep& sa = a.result(motion)->sweep;
    const Sweep& sb = b.result(motion)->sweep;
    ASSERT_EQ(sa.positions.size(), sb.positions.size()) << what;
    for (std::size_t k = 0; k < sa.positions.size(); ++k) {
      for (int i = 0; i < kMetricCount; ++i) {
        const Metric m = static_cast<Metric>(i);
        ASSERT_EQ(sa.positions[k].metrics.has(m), sb.positions[k].metrics.has(m)) << what << " " << info(m).name;
        if (!sa.positions[k].metrics.has(m)) continue;
        double scale = 1.0;  // angles, percentages and ratios of like units are the same numbers
        if (info(m).quantity == Quantity::Length) scale = length_scale;
        if (info(m).quantity == Quantity::Stiffness && length_scale != 1.0) scale = 25.4 / 4.4482216152605;  // N/mm to lbf/in
        const double x = sa.positions[k].metrics[m] * scale, y = sb.positions[k].metrics[m];
        EXPECT_NEAR(x, y, tol * (1.0 + std::abs(y))) << what << " " << info(motion).name << " " << info(m).name << " at " << k;
      }
    }
  }
}

TEST(MacPherson, TheSameStrutInOtherUnitsFramesAndSides) {
  const json iso = exampleJson();
  const Analysis a = test::analyzeDesign(io::designFromJson(iso, "iso_mm.json"));
  const Analysis inches = test::analyzeDesign(io::designFromJson(inSlasimInches(iso), "slasim_in.json"));
  expectSameMetrics(a, inches, 1.0 / 25.4, 1e-9, "slasim, inches");
  json right = iso;
  right["side"] = "right";
  for (auto& [key, p] : right["hardpoints"].items()) p[1] = -p[1].get<double>();
  const Analysis mirrored_in = test::analyzeDesign(io::designFromJson(right, "right.json"));
  // (In steer a right-hand design reports its own, right, wheel: the axle's other corner.)
  expectSameMetrics(a, mirrored_in, 1.0, 1e-11, "right-hand", {Motion::Heave, Motion::Roll});
}

}  // namespace
}  // namespace slasim
