// Bad design input: one clear line naming the file, the field path and the problem.
#include <fstream>
#include <functional>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;

std::string baselineText() {
  std::ifstream in(test::examplePath("fsae_baseline"));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The error message of parsing `text` as file "bad.json"; fails the test if it parses.
std::string errorOf(const std::string& text) {
  try {
    io::parseDesign(text, "bad.json");
  } catch (const io::InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    EXPECT_EQ(m.rfind("bad.json: ", 0), 0u) << m;
    return m;
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

std::string errorOfEdit(const std::function<void(json&)>& edit) {
  json j = json::parse(baselineText());
  edit(j);
  return errorOf(j.dump());
}


TEST(DesignReader, ReadsTheBaseline) {
  const Design d = io::parseDesign(baselineText(), "x.json");
  EXPECT_EQ(d.units, Units::Inch);
  EXPECT_EQ(d.hardpoints[HardPoint::UpperOuter].y, 14.85);
  EXPECT_EQ(d.vehicle.brakes, Reaction::Outboard);
  EXPECT_EQ(d.analysis.steps, 25);
}

Design designOfEdit(const std::function<void(json&)>& edit) {
  json j = json::parse(baselineText());
  edit(j);
  return io::parseDesign(j.dump(), "edited.json");
}

TEST(DesignReader, DefaultsAsStated) {
  const Design front = designOfEdit([](json& j) {
    j.erase("analysis");
    j.erase("units");
    j.erase("frame");
    j.erase("name");
    for (const char* k : {"brakes", "drive", "brake_bias_front"}) j["vehicle"].erase(k);
  });
  EXPECT_EQ(front.name, "edited");
  EXPECT_EQ(front.units, Units::Inch);
  EXPECT_EQ(front.frame, Frame::Slasim);
  EXPECT_EQ(front.vehicle.brakes, Reaction::Outboard);
  EXPECT_EQ(front.vehicle.drive, Reaction::None);
  EXPECT_EQ(front.vehicle.brake_bias_front, 60.0);
  EXPECT_EQ(front.analysis.travel, 4.0);
  EXPECT_EQ(front.analysis.steps, 25);
  const Design rear = designOfEdit([](json& j) {
    j["vehicle"]["axle"] = "rear";
    j["vehicle"].erase("drive");
    j.erase("steering");
    j["units"] = "mm";
    j.erase("analysis");
  });
  EXPECT_EQ(rear.vehicle.drive, Reaction::Inboard);
  EXPECT_NEAR(rear.analysis.travel, 101.6, 1e-12);
}

TEST(DesignReader, MalformedJsonNamesLineAndColumn) {
  const std::string m = errorOf("{\n  \"name\": \"x\",\n  oops\n}");
  EXPECT_CONTAINS(m, "malformed JSON");
  EXPECT_CONTAINS(m, "line 3, column 3");
  EXPECT_CONTAINS(errorOf(""), "malformed JSON");
  EXPECT_CONTAINS(errorOf("[1, 2]"), "must be an object, not an array");
}

TEST(DesignReader, MissingUnknownAndDuplicateFields) {
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"].erase("tie_rod_outer"); }), "bad.json: hardpoints.tie_rod_outer: missing");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j.erase("vehicle"); }), "bad.json: vehicle: missing");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"].erase("wheelbase"); }), "vehicle.wheelbase: missing");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicel"] = 1; }), "bad.json: vehicel: unknown key");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["analysis"]["stpes"] = 3; }), "analysis.stpes: unknown key");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["tie_rod_outr"] = {1, 2, 3}; }),
                  "hardpoints.tie_rod_outr: unknown hard point");
  std::string text = baselineText();
  text.replace(text.find("\"units\": \"in\","), 14, "\"units\": \"in\", \"units\": \"mm\",");
  EXPECT_CONTAINS(errorOf(text), "bad.json: units: key given twice");
}

TEST(DesignReader, WrongTypesAndNonFiniteNumbers) {
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["wheelbase"] = "75"; }), "vehicle.wheelbase: must be a number, not a string");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["name"] = 3; }), "name: must be a string, not a number");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"] = json::array(); }), "hardpoints: must be an object");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["upper_outer"] = "23.4, 14.85, -0.92"; }),
                  "hardpoints.upper_outer: must be an array");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["upper_outer"][1] = nullptr; }),
                  "hardpoints.upper_outer[1]: must be a number, not null");
  std::string text = baselineText();
  text.replace(text.find("[23.40, 14.85, -0.92]"), 21, "[23.40, 1e999, -0.92]");
  EXPECT_CONTAINS(errorOf(text), "bad.json: line 9, column 34: number overflow parsing '1e999' (not a finite number)");
}

TEST(DesignReader, HardPointsNeedThreeCoordinates) {
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["lower_outer"] = {24.07, 5.0}; }),
                  "hardpoints.lower_outer: must have 3 coordinates [x, y, z], not 2");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["lower_outer"] = {24.07, 5.0, 0.0, 1.0}; }),
                  "hardpoints.lower_outer: must have 3 coordinates [x, y, z], not 4");
}

TEST(DesignReader, DegenerateGeometry) {
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["upper_rear_inner"] = j["hardpoints"]["upper_front_inner"]; }),
                  "hardpoints.upper_rear_inner: coincides with upper_front_inner");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["lower_rear_inner"] = j["hardpoints"]["lower_front_inner"]; }),
                  "hardpoints.lower_rear_inner: coincides with lower_front_inner");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["upper_outer"] = j["hardpoints"]["lower_outer"]; }),
                  "hardpoints.upper_outer: coincides with lower_outer");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["contact_patch"][1] = 0.3; }),
                  "hardpoints.contact_patch: is 0.3 off the ground plane");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["contact_patch"][2] = 0.5; }),
                  "hardpoints.contact_patch: must lie directly below wheel_center");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["tie_rod_outer"] = j["hardpoints"]["tie_rod_inner"]; }),
                  "hardpoints.tie_rod_outer: coincides with tie_rod_inner (a tie rod of zero length)");
  // Tie rod outer joint on the steering axis: a steering arm of zero length.
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["tie_rod_outer"] = {23.735, 9.925, -0.46}; }),
                  "hardpoints.tie_rod_outer: lies on the steering axis");
  // Outer joint on its own pivot axis: an arm of zero length.
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["upper_outer"] = {8.27, 11.75, 0.0}; }),
                  "hardpoints.upper_outer: lies on the upper arm's pivot axis");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["upper_outer"][1] = 5.0; }),
                  "hardpoints.upper_outer: is level with lower_outer");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["wheel_center"][1] = 0.0; }),
                  "hardpoints.wheel_center: must lie above contact_patch");
}

TEST(DesignReader, ValuesOutsideTheirMeaning) {
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["analysis"]["travel"] = 0; }), "analysis.travel: must be positive, not 0");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["analysis"]["travel"] = -4; }), "analysis.travel: must be positive, not -4");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["analysis"]["steps"] = 0; }), "analysis.steps: must be a whole number from 1");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["analysis"]["steps"] = 2.5; }), "analysis.steps: must be a whole number, not 2.5");
  // What fuzzing found: a 1 kB file asking for 100000 steps took 8 s and 1.5 GB.
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["analysis"]["steps"] = 1001; }),
                  "analysis.steps: must be a whole number from 1 to 1000, not 1001");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["analysis"]["roll_steps"] = 10000; }),
                  "analysis.roll_steps: must be a whole number from 1 to 1000, not 10000");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["axle"] = "middle"; }),
                  "vehicle.axle: \"middle\" is not one of \"front\", \"rear\"");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["units"] = "cm"; }), "units: \"cm\" is not one of \"in\", \"mm\"");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["frame"] = "sae"; }), "frame: \"sae\" is not one of");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["brakes"] = "yes"; }), "vehicle.brakes: \"yes\" is not one of");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["drive"] = "rear"; }), "vehicle.drive: \"rear\" is not one of");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["brake_bias_front"] = 160; }),
                  "vehicle.brake_bias_front: is a percentage and must lie in 0-100, not 160");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["brake_bias_front"] = -1; }), "must lie in 0-100, not -1");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["cg_height"] = -12; }), "vehicle.cg_height: must be positive, not -12");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["vehicle"]["wheelbase"] = 0; }), "vehicle.wheelbase: must be positive, not 0");
}

// The pushrod example as text, for edits of its spring linkage.
json pushrod() {
  std::ifstream in(test::examplePath("fsae_pushrod"));
  return json::parse(in);
}

std::string errorOfPushrod(const std::function<void(json&)>& edit) {
  json j = pushrod();
  edit(j);
  return errorOf(j.dump());
}

TEST(DesignReader, ValuesBeyondAnyCarNameTheirPlausibleRange) {
  // Each once gave a number with hundreds of digits, or one that vanished, in every output.
  EXPECT_CONTAINS(errorOfPushrod([](json& j) { j["actuation"]["spring"]["rate"] = 1e308; }),
                  "actuation.spring.rate: 1e+308 lies outside the plausible 1 to 100000 lbf/in");
  EXPECT_CONTAINS(errorOfPushrod([](json& j) { j["actuation"]["spring"]["rate"] = 0; }), "actuation.spring.rate: must be positive, not 0");
  EXPECT_CONTAINS(errorOfPushrod([](json& j) { j["actuation"]["spring"]["preload"] = -1e300; }),
                  "actuation.spring.preload: -1e+300 lies outside the plausible -100000 to 100000 lbf");
  EXPECT_CONTAINS(errorOfPushrod([](json& j) { j["actuation"]["anti_roll_bar"]["rate"] = 1e308; }),
                  "actuation.anti_roll_bar.rate: 1e+308 lies outside the plausible 1 to 1e+07 lbf·in/deg");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["steering"]["c_factor"] = 1e-308; }),
                  "steering.c_factor: 1e-308 lies outside the plausible 0.1 to 20 in per pinion revolution");
  // The ends of the ranges are accepted.
  json j = pushrod();
  j["actuation"]["spring"]["rate"] = 1e5;
  j["actuation"]["anti_roll_bar"]["rate"] = 1.0;
  j["steering"]["c_factor"] = 0.1;
  const Design d = io::parseDesign(j.dump(), "ends.json");
  EXPECT_EQ(*d.layout.actuation.rate, 1e5);
  EXPECT_EQ(*d.steering->c_factor, 0.1);
  // In millimetres the same ranges, converted: N/mm and mm per revolution.
  j = pushrod();
  j["units"] = "mm";
  j.erase("tubes");  // its moduli are psi: as N/mm² they lie beyond any steel
  j["actuation"]["anti_roll_bar"]["rate"] = 3000.0;  // N·mm/deg: 30 would be below 1 lbf·in/deg
  j["actuation"]["spring"]["rate"] = 20000;
  EXPECT_CONTAINS(errorOf(j.dump()), "actuation.spring.rate: 20000 lies outside the plausible 0.175127 to 17512.7 N/mm");
  j["actuation"]["spring"]["rate"] = 35.0;
  j["steering"]["c_factor"] = 600;
  EXPECT_CONTAINS(errorOf(j.dump()), "steering.c_factor: 600 lies outside the plausible 2.54 to 508 mm per pinion revolution");
  j["steering"]["c_factor"] = 89.0;
  EXPECT_EQ(*io::parseDesign(j.dump(), "mm.json").layout.actuation.rate, 35.0);
}

TEST(DesignReader, ATravelTooSmallToSweepIsRefusedWithThePlausibleRange) {
  for (double travel : {1e-300, 2e-308, 3e-308, 0.001})
    EXPECT_CONTAINS(errorOfEdit([travel](json& j) { j["analysis"]["travel"] = travel; }),
                    fmt::format("analysis.travel: {:g} in of total travel is too small to sweep: the plausible range is 0.01 in "
                                "up to the tyre's 9.75 in loaded radius", travel));
  EXPECT_EQ(designOfEdit([](json& j) { j["analysis"]["travel"] = 0.01; }).analysis.travel, 0.01);
}

TEST(DesignReader, MissingFileIsAClearError) {
  try {
    io::readDesign("/nonexistent/design.json");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/design.json: cannot open the file");
  }
}


// ---- A MacPherson strut's file ----------------------------------------------------------------

std::string strutErrorOfEdit(const std::function<void(json&)>& edit) {
  std::ifstream in(test::examplePath("macpherson_front"));
  json j = json::parse(in);
  edit(j);
  return errorOf(j.dump());
}

TEST(DesignReader, ReadsAStrut) {
  const Design d = test::example("macpherson_front");
  EXPECT_EQ(d.layout.suspension, Suspension::MacPherson);
  EXPECT_EQ(d.layout.actuation.kind, ActuationKind::Strut);
  EXPECT_EQ(*d.layout.actuation.rate, 30.0);
  EXPECT_TRUE(d.points.has(HardPoint::StrutTop) && d.points.has(HardPoint::StrutLower));
  EXPECT_FALSE(d.points.has(HardPoint::UpperOuter));
  // ISO 8855 (x forward, y left, z up) into slasim axes (x outboard, y up, z forward).
  EXPECT_EQ(d.hardpoints[HardPoint::StrutTop].x, 570.0);
  EXPECT_EQ(d.hardpoints[HardPoint::StrutTop].y, 700.0);
  EXPECT_EQ(d.hardpoints[HardPoint::StrutTop].z, -30.0);
}

TEST(DesignReader, AStrutsBadInputNamesTheField) {
  // The top mount must be above the ball joint; strut_lower between the two, on the knuckle.
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["hardpoints"]["strut_top"][2] = 120; }),
                  "hardpoints.strut_top: lies 30 below lower_outer: a strut's top mount must be above the lower ball joint");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["hardpoints"]["strut_lower"][2] = 100; }),
                  "hardpoints.strut_lower: lies at or below lower_outer");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["hardpoints"]["strut_lower"][2] = 750; }),
                  "hardpoints.strut_lower: lies at or above strut_top");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["hardpoints"]["strut_lower"] = j["hardpoints"]["strut_top"]; }),
                  "hardpoints.strut_lower: coincides with strut_top");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["hardpoints"].erase("strut_top"); }), "hardpoints.strut_top: missing");
  // The other linkage's points, named with the linkage.
  const std::string upper = strutErrorOfEdit([](json& j) { j["hardpoints"]["upper_outer"] = {0, 650, 600}; });
  EXPECT_CONTAINS(upper, "hardpoints.upper_outer: is a double wishbone's point: a MacPherson corner");
  EXPECT_CONTAINS(upper, "strut_top, strut_lower");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["hardpoints"]["strut_top"] = {23, 27, 0}; }),
                  "hardpoints.strut_top: is a MacPherson strut's point: this corner is a double wishbone");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["suspension"] = "trailing_arm"; }), "suspension: \"trailing_arm\" is not one of \"double_wishbone\", \"macpherson\"");
  // A strut's only spring is on the strut.
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["actuation"]["rod"] = {{"on", "lower_arm"}}; }),
                  "actuation.rod: is not part of a MacPherson corner");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["actuation"]["anti_roll_bar"] = json::object(); }),
                  "actuation.anti_roll_bar: is not part of a MacPherson corner");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["actuation"]["spring"]["on"] = "lower_arm"; }),
                  "actuation.spring.on: is \"lower_arm\", but a MacPherson corner's spring sits on its strut");
  EXPECT_CONTAINS(strutErrorOfEdit([](json& j) { j["actuation"]["spring"]["outer"] = {1, 2, 3}; }), "actuation.spring.outer: unknown key");
  EXPECT_CONTAINS(errorOfEdit([](json& j) { j["actuation"] = {{"spring", {{"on", "strut"}, {"chassis", {1, 12, 0}}}}}; }),
                  "actuation.spring.on: is \"strut\", but this corner is a double wishbone");
}

// A strut axis through the ball joint (no offset) is a strut all the same: allowed.
TEST(DesignReader, AStrutWithoutOffsetIsAllowed) {
  std::ifstream in(test::examplePath("macpherson_front"));
  json j = json::parse(in);
  j["hardpoints"]["strut_lower"] = {-15, 635, 425};  // halfway from lower_outer to strut_top
  const Design d = io::parseDesign(j.dump(), "no_offset.json");
  EXPECT_EQ(d.layout.suspension, Suspension::MacPherson);
}

}  // namespace
}  // namespace slasim
