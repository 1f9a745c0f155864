// The classes of problem that fuzzing found: accepted inputs whose results were not finite,
// messages that broke onto two lines or left out the field path, reports that were not
// well-formed for odd names.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/report/html_report.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;

json baseline() { return json::parse(io::designFileText(test::example("fsae_baseline"))); }

std::string designError(const std::string& text) {
  try {
    io::parseDesign(text, "h.json");
  } catch (const io::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(HostileInput, AContactPatchOnTheCentrelineIsRefused) {
  // Its cornering roll angle would be 0/0: refused before any result is computed.
  json j = baseline();
  j["hardpoints"]["contact_patch"] = {0.0, 0.0, 0.0};
  j["hardpoints"]["wheel_center"] = {0.5, 9.75, 0.0};
  const std::string e = designError(j.dump());
  EXPECT_NE(e.find("h.json: hardpoints."), std::string::npos) << e;
}

TEST(HostileInput, AVariableRangeBelowItsCoordinatesRoundingIsRefused) {
  const Design d = test::example("fsae_baseline");
  const json t = {{"units", "in"}, {"frame", "slasim"},
                  {"variables", {{{"point", "upper_outer"}, {"axis", "y"}, {"range", 1e-300}}}},
                  {"targets", {{{"metric", "camber"}, {"statistic", "gain"}, {"value", -2.0}, {"tolerance", 0.02}}}}};
  try {
    io::parseProblem(d, t.dump(), "t.json");
    ADD_FAILURE() << "expected an error";
  } catch (const io::InputError& e) {
    EXPECT_CONTAINS(e.what(), "t.json: variables[0].range: 1e-300 is too small to move the coordinate");
  }
}

TEST(HostileInput, MessagesStayOnOneLineAndNameTheWholePath) {
  json j = baseline();
  j["units"] = "in\nmm";
  const std::string newline = designError(j.dump());
  EXPECT_EQ(newline.find('\n'), std::string::npos) << newline;
  EXPECT_CONTAINS(newline, "h.json: units: \"in\\nmm\" is not one of");
  const std::string text = R"({"name": "x", "hardpoints": {"lower_outer": [1, 2, 3], "lower_outer": [1, 2, 3]}})";
  EXPECT_CONTAINS(designError(text), "h.json: hardpoints.lower_outer: key given twice");
  EXPECT_CONTAINS(designError(R"({"a": [{"b": 1}, {"c": [0, {"d": 1, "d": 2}]}]})"), "h.json: a[1].c[1].d: key given twice");
  EXPECT_CONTAINS(designError(R"({"name": "x", "units": "\u0001"})"), "h.json: units: \"\\x01\" is not one of");
}

TEST(HostileInput, OddNamesGiveWellFormedReportsAndValidJson) {
  // A design name with control characters and bytes that are not UTF-8 (a file name's stem, say).
  Design d = test::example("fsae_baseline");
  d.name = std::string("odd\x01name\x0b\xff\xfe end <&>");
  const Analysis a = analyze(d);
  const std::string html = report::analysisReport(d, a);
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_string(html.c_str(), pugi::parse_default | pugi::parse_doctype);
  EXPECT_TRUE(r) << r.description();
  EXPECT_NO_THROW(json::parse(io::analysisJson(d, a)));
  EXPECT_NO_THROW(json::parse(io::designFileText(d)));
}

TEST(HostileInput, NoNonFiniteNumberInAnyOutputOfTheExamples) {
  for (const char* name : {"fsae_baseline", "fsae_improved", "fsae_optimized", "fsae_baseline_iso_mm", "rear_inboard_drive", "fsae_pushrod"}) {
    const Design d = test::example(name);
    const std::string j = io::analysisJson(d, analyze(d));
    for (const char* bad : {"nan", "NaN", "inf", "Infinity"}) EXPECT_EQ(j.find(bad), std::string::npos) << name << " " << bad;
  }
}

}  // namespace
}  // namespace slasim
