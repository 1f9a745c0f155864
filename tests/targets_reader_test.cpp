// Bad targets input: one clear line naming the file, the field path and the problem.
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/input_error.hpp"
#include "slasim/io/targets_reader.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;

json goodTargets() {
  return json::parse(R"({
    "units": "in", "frame": "slasim",
    "variables": [ { "point": "upper_outer", "axis": "y", "range": 1.0 },
                   { "point": "tie_rod_inner", "axis": "x", "min": 5.0, "max": 7.0 } ],
    "targets": [ { "metric": "camber", "statistic": "gain", "value": -2.0, "tolerance": 0.02 },
                 { "metric": "toe", "statistic": "max_abs_change", "max": 0.05, "window": [-1.0, 1.0] } ] })");
}

std::string errorOf(const std::function<void(json&)>& edit, const char* design = "fsae_baseline") {
  json j = goodTargets();
  edit(j);
  try {
    io::parseProblem(test::example(design), j.dump(), "t.json");
  } catch (const io::InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("t.json: ", 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m;
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}


TEST(TargetsReader, ReadsVariablesAndTargets) {
  const Problem p = io::parseProblem(test::example("fsae_baseline"), goodTargets().dump(), "t.json");
  ASSERT_EQ(p.variables.size(), 2u);
  EXPECT_EQ(p.variables[0].lower, 13.85);
  EXPECT_EQ(p.variables[0].upper, 15.85);
  EXPECT_EQ(p.variables[0].label, "upper_outer.y");
  ASSERT_EQ(p.targets.size(), 2u);
  EXPECT_EQ(p.targets[1].statistic, Statistic::MaxAbsChange);
  EXPECT_EQ(p.targets[1].window->to, 1.0);
}

TEST(TargetsReader, TargetsOnTheSteerAndRollMotions) {
  json j = goodTargets();
  j["targets"].push_back({{"motion", "steer"}, {"metric", "ackermann"}, {"statistic", "min"}, {"window", {0.5, 1.0}}, {"min", 40.0}});
  j["targets"].push_back({{"motion", "roll"}, {"metric", "camber_ground_left"}, {"statistic", "gain"}, {"value", -0.6}, {"tolerance", 0.05}});
  const Problem p = io::parseProblem(test::example("fsae_baseline"), j.dump(), "t.json");
  ASSERT_EQ(p.targets.size(), 4u);
  EXPECT_EQ(p.targets[2].motion, Motion::Steer);
  EXPECT_EQ(p.targets[2].label(), "steer.ackermann.min [0.5, 1]");
  EXPECT_EQ(p.targets[3].ref().unit(Units::Inch), "deg/deg");
  // A steer target needs a steering block; a metric belongs to its motion; Ackermann is undefined at rack 0.
  EXPECT_CONTAINS(errorOf([](json& t) { t["targets"][0]["motion"] = "steer"; t["targets"][0]["metric"] = "mean_steer"; }, "rear_inboard_drive"),
                  "t.json: targets[0]: a steer target needs a design that has the steer motion (steering.rack_travel is not given)");
  EXPECT_CONTAINS(errorOf([](json& t) { t["targets"][0]["motion"] = "roll"; }), "targets[0].metric: unknown roll metric \"camber\" (expected one of: ");
  EXPECT_CONTAINS(errorOf([](json& t) { t["targets"][0]["motion"] = "yaw"; }), "targets[0].motion: \"yaw\" is not one of");
  EXPECT_CONTAINS(errorOf([](json& t) {
                    t["targets"][1] = {{"motion", "steer"}, {"metric", "ackermann"}, {"statistic", "max"}, {"max", 60.0}};
                  }),
                  "targets[1]: ackermann is undefined at rack 0 (no steer): use min, max or slope over a window that leaves it out");
  EXPECT_CONTAINS(errorOf([](json& t) {
                    t["targets"][1] = {{"motion", "roll"}, {"metric", "toe_left"}, {"statistic", "max"}, {"max", 1.0}, {"window", {0, 5}}};
                  }),
                  "targets[1].window: [0, 5] lies outside the roll_angle [-3, 3] deg");
  EXPECT_CONTAINS(errorOf([](json& t) { t["targets"][0]["metric"] = "motion_ratio"; }), "targets[0].metric: motion_ratio does not apply");
}

TEST(TargetsReader, AxesAndValuesFollowTheTargetsFilesOwnFrameAndUnit) {
  const Design iso_mm = test::example("fsae_baseline_iso_mm");
  // Relative to the design: axes in its frame (iso z = slasim y), values in its unit (mm).
  json relative = goodTargets();
  relative["units"] = "design";
  relative["frame"] = "design";
  relative["variables"][0]["axis"] = "z";
  const Problem a = io::parseProblem(iso_mm, relative.dump(), "t.json");
  EXPECT_EQ(a.variables[0].axis, 1);
  EXPECT_EQ(a.variables[0].label, "upper_outer.z");
  EXPECT_NEAR(a.variables[0].lower, 14.85 * 25.4 - 1.0, 1e-9);
  EXPECT_NEAR(*a.targets[0].value, -2.0, 1e-12);  // deg/mm as given
  // Declared slasim / in: converted to the design's iso / mm, labels in the design's frame.
  const Problem b = io::parseProblem(iso_mm, goodTargets().dump(), "t.json");
  EXPECT_EQ(b.variables[0].axis, 1);              // slasim y (up) is iso z
  EXPECT_EQ(b.variables[0].label, "upper_outer.z");
  EXPECT_NEAR(b.variables[0].lower, (14.85 - 1.0) * 25.4, 1e-9);
  EXPECT_NEAR(b.variables[1].lower, 5.0 * 25.4, 1e-9);  // tie_rod_inner.x min 5 in
  EXPECT_EQ(b.variables[1].axis, 0);
  EXPECT_EQ(b.variables[1].label, "tie_rod_inner.y");  // slasim x (left) is iso y
  EXPECT_NEAR(*b.targets[0].value, -2.0 / 25.4, 1e-12);      // -2 deg/in in deg/mm
  EXPECT_NEAR(b.targets[0].tolerance, 0.02 / 25.4, 1e-12);
  EXPECT_NEAR(*b.targets[1].max, 0.05, 1e-12);               // an angle: unchanged
  EXPECT_NEAR(b.targets[1].window->to, 25.4, 1e-12);          // travel window 1 in
  // Undeclared: an error that says what to write.
  json bare = goodTargets();
  bare.erase("units");
  EXPECT_CONTAINS(errorOf([](json& t) { t.erase("units"); }), "t.json: units: missing");
  EXPECT_CONTAINS(errorOf([](json& t) { t["frame"] = "sae"; }), "t.json: frame: \"sae\" is not one of \"slasim\", \"iso8855\", \"design\"");
}

TEST(TargetsReader, BoundMessagesQuoteTheTargetsFilesOwnNumbers) {
  // An inch targets file against a millimetre design: the message speaks inches, as written.
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][1]["min"] = 6.5; }, "fsae_baseline_iso_mm"),
                  "variables[1]: the design's value 6.3 lies outside [6.5, 7]");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][1]["max"] = 4.0; }, "fsae_baseline_iso_mm"),
                  "variables[1]: min 5 must be less than max 4");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["range"] = 1e-300; }, "fsae_baseline_iso_mm"),
                  "variables[0].range: 1e-300 is too small to move the coordinate (its value is 14.85)");
}

TEST(TargetsReader, NumbersThatOverflowInTheDesignsUnitAreRefused) {
  // Finite in inches, infinite in millimetres (a fuzzing finding): refused, not turned into an
  // infinite bound.
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["range"] = 1.7976931348623157e308; }, "fsae_baseline_iso_mm"),
                  "variables[0].range: 1.79769e+308 is too large to convert to the design's unit");
  EXPECT_CONTAINS(errorOf([](json& j) {
                    j["targets"][0] = json::parse(R"({ "metric": "roll_center_height", "statistic": "static",
                                                        "value": -1e307, "tolerance": 0.1 })");
                  }, "fsae_baseline_iso_mm"),
                  "targets[0].value: -1e+307 in lies outside the plausible ±1000 in for roll_center_height.static");
  // Finite bounds whose width overflows, in the design's own unit.
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["range"] = 1.7e308; }),
                  "variables[0].range: 1.7e+308 is too large: the bounds' width overflows");
  EXPECT_CONTAINS(errorOf([](json& j) {
                    j["variables"][1].erase("min");
                    j["variables"][1]["min"] = -1.7e308;
                    j["variables"][1]["max"] = 1.7e308;
                  }),
                  "variables[1]: [-1.7e+308, 1.7e+308] is too wide: its width overflows");
}

TEST(TargetsReader, ExtremeTargetsAreRefusedWithThePlausibleRange) {
  // Each made every merit infinite: the search stopped after one evaluation, saying it had
  // used its budget, and printed inf.
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0]["tolerance"] = 5e-324; }),
                  "targets[0].tolerance: 4.94066e-324 deg/in lies outside the plausible 1e-06 to 1080 deg/in for a tolerance on camber.gain");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0]["value"] = 1e308; }),
                  "targets[0].value: 1e+308 deg/in lies outside the plausible ±1080 deg/in for camber.gain");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][1]["max"] = 1e308; }),
                  "targets[1].max: 1e+308 deg lies outside the plausible ±1080 deg for toe.max_abs_change");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][1]["min"] = -1e308; }),
                  "targets[1].min: -1e+308 deg lies outside the plausible ±1080 deg");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0]["weight"] = 1e300; }),
                  "targets[0].weight: 1e+300 lies outside the plausible weights, above 0 up to 1e+06");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][1]["robust"] = json::parse(R"({ "tolerance": 1e308 })"); }),
                  "targets[1].robust.tolerance: 1e+308 in lies outside the plausible 1e-06 to 9.75 in for a manufacturing tolerance");
  EXPECT_CONTAINS(errorOf([](json& j) {
                    j["constraints"] = json::parse(R"([{ "type": "min_distance", "points": ["upper_outer", "lower_outer"], "value": 1e308 }])");
                  }),
                  "constraints[0].value: 1e+308 in lies outside the plausible 1e-06 to 1000 in for a distance between hard points");
  // The ranges follow the statistic's unit in the file's own units: per mm of travel, N/mm.
  EXPECT_CONTAINS(errorOf([](json& j) {
                    j["units"] = "mm";
                    j["variables"][0]["range"] = 25.4;
                    j["variables"][1] = json::parse(R"({ "point": "tie_rod_inner", "axis": "x", "range": 25.4 })");
                    j["targets"][0]["value"] = -50;
                  }),
                  "targets[0].value: -50 deg/mm lies outside the plausible ±42.5197 deg/mm for camber.gain");
  EXPECT_CONTAINS(errorOf([](json& j) {
                    j["targets"][0] = json::parse(R"({ "metric": "wheel_rate", "statistic": "static", "value": 200, "tolerance": 2e5 })");
                  }, "fsae_pushrod"),
                  "targets[0].tolerance: 200000 lbf/in lies outside the plausible 1e-06 to 100000 lbf/in");
  // Inside the ranges, read as before.
  json j = goodTargets();
  j["targets"][0]["value"] = -1080.0;
  j["targets"][0]["tolerance"] = 1e-6;
  const Problem p = io::parseProblem(test::example("fsae_baseline"), j.dump(), "t.json");
  EXPECT_EQ(*p.targets[0].value, -1080.0);
  EXPECT_EQ(p.targets[0].tolerance, 1e-6);
}

TEST(TargetsReader, LinkedPointsMoveTogether) {
  json j = goodTargets();
  j["variables"][0] = json::parse(R"({ "points": ["upper_front_inner", "upper_rear_inner"], "axis": "z", "range": 1.0 })");
  const Design d = test::example("fsae_baseline");
  const Problem p = io::parseProblem(d, j.dump(), "t.json");
  const Variable& v = p.variables[0];
  EXPECT_EQ(v.label, "upper_front_inner+upper_rear_inner.z");
  ASSERT_EQ(v.followers.size(), 1u);
  EXPECT_NEAR(v.followers[0].offset, -5.86 - 3.39, 1e-12);
  std::vector<double> x = p.start();
  x[0] += 0.5;  // both pivots forward by 0.5 in, the arm's length along the axis kept
  const HardPoints<double> moved = p.hardpointsAt(x);
  EXPECT_NEAR(moved[HardPoint::UpperFrontInner].z, 3.89, 1e-12);
  EXPECT_NEAR(moved[HardPoint::UpperRearInner].z, -5.36, 1e-12);
  EXPECT_EQ(moved[HardPoint::UpperOuter].z, -0.92);
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0] = json::parse(R"({ "points": ["upper_outer"], "axis": "y", "range": 1 })"); }),
                  "variables[0].points: must list at least two hard points");
  EXPECT_CONTAINS(errorOf([](json& j) {
                    j["variables"][0] = json::parse(R"({ "points": ["upper_outer", "tie_rod_inner"], "axis": "x", "range": 1 })");
                    j["variables"][1] = json::parse(R"({ "points": ["tie_rod_outer", "tie_rod_inner"], "axis": "x", "range": 1 })");
                  }),
                  "variables[1]: tie_rod_inner.x is already in the group of variables[0]: a coordinate may be in one group");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["points"] = {"upper_outer"}; }), "variables[0]: give either point or points");
}

TEST(TargetsReader, ACoordinateInAGroupAndAloneMovesByBoth) {
  // "Raise both upper pivots, then tilt": the pair by 0.4 in, the front one alone by 0.25 more.
  for (bool single_first : {false, true}) {
    json j = goodTargets();
    const json group = json::parse(R"({ "points": ["upper_front_inner", "upper_rear_inner"], "axis": "y", "range": 1.0 })");
    const json single = json::parse(R"({ "point": "upper_front_inner", "axis": "y", "min": 11.5, "max": 12.25 })");
    j["variables"] = single_first ? json::array({single, group}) : json::array({group, single});
    const Problem p = io::parseProblem(test::example("fsae_baseline"), j.dump(), "t.json");
    ASSERT_EQ(p.variables.size(), 2u);
    const Variable& g = p.variables[single_first ? 1 : 0];
    const Variable& s = p.variables[single_first ? 0 : 1];
    // Each keeps its own bounds.
    EXPECT_EQ(g.lower, 10.75);
    EXPECT_EQ(g.upper, 12.75);
    EXPECT_EQ(s.lower, 11.5);
    EXPECT_EQ(s.upper, 12.25);
    // At the start, the design's own points, exactly.
    EXPECT_EQ(p.hardpointsAt(p.start())[HardPoint::UpperFrontInner].y, 11.75);
    std::vector<double> x = p.start();
    x[single_first ? 1 : 0] += 0.4;
    x[single_first ? 0 : 1] += 0.25;
    const HardPoints<double> moved = p.hardpointsAt(x);
    EXPECT_NEAR(moved[HardPoint::UpperFrontInner].y, 11.75 + 0.65, 1e-12);
    EXPECT_NEAR(moved[HardPoint::UpperRearInner].y, 11.75 + 0.4, 1e-12);
    EXPECT_EQ(moved[HardPoint::UpperOuter].y, 14.85);
  }
  // Twice alone is still twice.
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][1] = json::parse(R"({ "point": "upper_outer", "axis": "y", "range": 0.5 })"); }),
                  "variables[1]: upper_outer.y is listed twice");
}

TEST(TargetsReader, UnknownNames) {
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0]["metric"] = "camber_gain"; }),
                  "targets[0].metric: unknown heave metric \"camber_gain\"");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0]["statistic"] = "mean"; }),
                  "targets[0].statistic: \"mean\" is not one of");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["point"] = "upper_ball"; }),
                  "variables[0].point: unknown hard point \"upper_ball\"");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][1]["axis"] = "w"; }), "variables[1].axis: \"w\" is not one of");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0]["wieght"] = 2; }), "targets[0].wieght: unknown key");
}

TEST(TargetsReader, BoundsAndWindows) {
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][1]["min"] = 0.1; }), "targets[1]: min 0.1 is greater than max 0.05");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][1]["min"] = 6.5; }),
                  "variables[1]: the design's value 6.3 lies outside [6.5, 7]");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][1]["max"] = 4.0; }), "variables[1]: min 5 must be less than max 4");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][1]["window"] = {-1.0, 3.0}; }),
                  "targets[1].window: [-1, 3] lies outside the travel [-2, 2] in");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][1]["window"] = {1.0, -1.0}; }),
                  "targets[1].window: from 1 must not be greater than to -1");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["range"] = -1.0; }), "variables[0].range: must be positive");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["min"] = 1.0; }), "variables[0]: give either range or min and max");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0].erase("tolerance"); }), "targets[0].tolerance: missing");
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][1].erase("max"); }), "targets[1]: needs value and tolerance, or min and/or max");
}

TEST(TargetsReader, TargetsThatDoNotApplyAndDuplicates) {
  EXPECT_CONTAINS(errorOf([](json& j) { j["targets"][0]["metric"] = "anti_squat"; }),
                  "targets[0].metric: anti_squat does not apply to this design (front axle");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][1] = j["variables"][0]; }),
                  "variables[1]: upper_outer.y is listed twice");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"][0]["point"] = "contact_patch"; }),
                  "variables[0]: contact_patch.y cannot move");
  EXPECT_CONTAINS(errorOf([](json& j) { j["variables"] = json::array(); }), "variables: lists no variables");
}

}  // namespace
}  // namespace slasim
