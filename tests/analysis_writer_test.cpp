// The analysis writer (src/io/analysis_writer.*): the JSON document's keys in order, its values
// against the analysis' numbers and, for the parallelogram of test_support.hpp, against the
// closed form (the knuckle translates on a circle of radius 15); null for every value the
// analysis leaves undefined; points in the design's frame and on its side; the CSV's columns
// with their units and its rows cell by cell; jsonNumber and jsonText; the design file.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using json = nlohmann::json;
using P = HardPoint;

template <typename J>
std::vector<std::string> keysOf(const J& j) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  return keys;
}

// analysisToJson's keys keep their order; a parsed `json` sorts them, so order is read from the
// ordered document and values from the text (what a reader of the file sees).
json parsed(const Design& d, const Analysis& a) { return json::parse(io::analysisJson(d, a)); }

// Every metric of `which` in `entry` is the analysis' number or null where undefined.
void expectMetrics(const json& entry, const Metrics<double>& m, const std::vector<Metric>& which) {
  for (Metric k : which) {
    const std::string key(info(k).name);
    ASSERT_TRUE(entry.contains(key)) << key;
    if (m.has(k)) {
      ASSERT_TRUE(entry[key].is_number()) << key;
      EXPECT_EQ(entry[key].get<double>(), m[k]) << key;  // full precision: the same double
    } else {
      EXPECT_TRUE(entry[key].is_null()) << key << " = " << entry[key];
    }
  }
}

const std::vector<Metric> kCornerColumns = {Metric::Camber,          Metric::Toe,           Metric::Caster,
                                            Metric::KingpinInclination, Metric::MechanicalTrail, Metric::ScrubRadius,
                                            Metric::SpindleLength,   Metric::TrackChange,   Metric::WheelbaseChange,
                                            Metric::FvsaLength,      Metric::RollCenterHeight, Metric::KinematicRollCenterHeight,
                                            Metric::AntiDive,        Metric::AntiLift,      Metric::AntiSquat,
                                            Metric::MechanicalTrailWheel, Metric::ScrubRadiusWheel, Metric::CamberFrontView};

TEST(AnalysisJson, KeysOfTheParallelogramInOrder) {
  const Design d = test::parallelogram();
  const Analysis a = test::analyzeDesign(d);
  const nlohmann::ordered_json j = io::analysisToJson(d, a);
  EXPECT_EQ(keysOf(j), (std::vector<std::string>{"name", "units", "frame", "side", "static", "summary", "sweep", "roll",
                                                 "cornering_roll_center"}));  // no steering block: no "steer"
  std::vector<std::string> corner;
  for (Metric m : kCornerColumns) corner.emplace_back(info(m).name);
  std::vector<std::string> statics = corner;
  statics.insert(statics.end(), {"fvic", "svic"});
  EXPECT_EQ(keysOf(j["static"]), statics);
  std::vector<std::string> entry = {"travel"};
  entry.insert(entry.end(), statics.begin(), statics.end());
  entry.push_back("points");
  EXPECT_EQ(keysOf(j["sweep"][0]), entry);
  EXPECT_EQ(keysOf(j["sweep"][0]["points"]),
            (std::vector<std::string>{"upper_outer", "lower_outer", "tie_rod_outer", "tie_rod_inner", "wheel_center", "contact_patch"}));
  // The summary: a gain for every heave metric that applies (anti-dive: a braked front axle;
  // not anti-lift or anti-squat), the two largest changes, the roll coefficients.
  std::vector<std::string> summary;
  for (Metric m : kCornerColumns)
    if (m != Metric::AntiLift && m != Metric::AntiSquat) summary.push_back(std::string(info(m).name) + "_gain");
  summary.insert(summary.end(), {"toe_max_abs_change", "camber_max_abs_change", "roll_camber", "roll_steer", "roll_center_migration"});
  EXPECT_EQ(keysOf(j["summary"]), summary);
  EXPECT_EQ(keysOf(j["roll"][0]),
            (std::vector<std::string>{"roll_angle", "roll_center_height", "travel_left", "travel_right", "camber_ground_left",
                                      "camber_ground_right", "toe_left", "toe_right", "roll_center_lateral", "track_change_left",
                                      "track_change_right"}));
  EXPECT_EQ(keysOf(j["cornering_roll_center"][0]), (std::vector<std::string>{"travel", "roll_angle", "lateral", "height"}));
  EXPECT_EQ(j["name"], "parallelogram");
  EXPECT_EQ(j["units"], "in");
  EXPECT_EQ(j["frame"], "slasim");
  EXPECT_EQ(j["side"], "left");
}

TEST(AnalysisJson, TheParallelogramsValuesInClosedForm) {
  const Design d = test::parallelogram();
  const Analysis a = test::analyzeDesign(d);
  const json j = parsed(d, a);
  // Ride height: a vertical kingpin through (20, y, 0), the contact patch 2 in outboard of it.
  const json& s = j["static"];
  EXPECT_EQ(s["camber"], 0.0);
  EXPECT_EQ(s["caster"], 0.0);
  EXPECT_EQ(s["kingpin_inclination"], 0.0);
  EXPECT_NEAR(s["scrub_radius"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(s["spindle_length"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(s["mechanical_trail"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(s["roll_center_height"].get<double>(), 0.0, 1e-12);
  // Parallel arms: both instant centres at infinity, so no FVSA length and null centres; the
  // anti-features that do not apply to a front axle are null.
  EXPECT_TRUE(s["fvsa_length"].is_null());
  EXPECT_TRUE(s["fvic"].is_null());
  EXPECT_TRUE(s["svic"].is_null());
  EXPECT_TRUE(s["anti_lift"].is_null());
  EXPECT_TRUE(s["anti_squat"].is_null());
  EXPECT_NEAR(s["anti_dive"].get<double>(), 0.0, 1e-12);
  // The exact roll-centre gain d(-(7 + 15 cos a) tan a)/dh at 0 is -22/15; camber never changes;
  // equal parallel arms lean with the body: roll camber -1.
  const json& sum = j["summary"];
  EXPECT_NEAR(sum["roll_center_height_gain"].get<double>(), -22.0 / 15.0, 1e-9);
  EXPECT_NEAR(sum["camber_gain"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(sum["camber_max_abs_change"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(sum["toe_max_abs_change"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(sum["roll_camber"].get<double>(), -1.0, 1e-9);
  EXPECT_TRUE(sum["fvsa_length_gain"].is_null());
  // Every position: travel h = 0.1 k, the knuckle moved by (15 cos(asin(h / 15)) - 15, h, 0).
  ASSERT_EQ(j["sweep"].size(), 61u);
  for (std::size_t k = 0; k < 61; ++k) {
    const json& e = j["sweep"][k];
    const double h = 0.1 * (static_cast<int>(k) - 30);
    SCOPED_TRACE(h);
    EXPECT_NEAR(e["travel"].get<double>(), h, 1e-12);
    const double x = 15.0 * std::sqrt(1.0 - h * h / 225.0);
    auto expectPoint = [&](const char* name, double px, double py, double pz) {
      const json& p = e["points"][name];
      ASSERT_EQ(p.size(), 3u) << name;
      EXPECT_NEAR(p[0].get<double>(), px, 1e-9) << name;
      EXPECT_NEAR(p[1].get<double>(), py, 1e-9) << name;
      EXPECT_NEAR(p[2].get<double>(), pz, 1e-9) << name;
    };
    expectPoint("upper_outer", 5.0 + x, 12.0 + h, 0.0);
    expectPoint("lower_outer", 5.0 + x, 4.0 + h, 0.0);
    expectPoint("tie_rod_outer", 5.0 + x, 8.0 + h, 3.0);
    expectPoint("tie_rod_inner", 5.0, 8.0, 3.0);
    expectPoint("wheel_center", 7.0 + x, 8.0 + h, 0.0);
    expectPoint("contact_patch", 7.0 + x, h, 0.0);
    EXPECT_NEAR(e["track_change"].get<double>(), 2.0 * (x - 15.0), 1e-9);
    EXPECT_TRUE(e["fvic"].is_null());
    EXPECT_TRUE(e["fvsa_length"].is_null());
  }
  // Roll: both wheels' lines run along their arms, parallel: no roll centre at any angle.
  ASSERT_EQ(j["roll"].size(), 21u);
  for (const json& e : j["roll"]) {
    EXPECT_TRUE(e["roll_center_height"].is_null());
    EXPECT_TRUE(e["roll_center_lateral"].is_null());
    EXPECT_NEAR(e["camber_ground_left"].get<double>(), -e["roll_angle"].get<double>(), 1e-9);
  }
  // ... nor a cornering roll centre: its travels and angles, with null places.
  ASSERT_EQ(j["cornering_roll_center"].size(), 31u);
  for (std::size_t k = 0; k < 31; ++k) {
    const json& e = j["cornering_roll_center"][k];
    EXPECT_NEAR(e["travel"].get<double>(), 0.1 * k, 1e-12);
    EXPECT_NEAR(e["roll_angle"].get<double>(), std::atan(0.1 * k / 22.0) * 180.0 / M_PI, 1e-12);
    EXPECT_TRUE(e["lateral"].is_null());
    EXPECT_TRUE(e["height"].is_null());
  }
}

// Which metrics a motion's entries carry for the baseline (a braked front axle with steering
// and c_factor, no spring linkage).
std::vector<Metric> baselineColumns(Motion motion) {
  std::vector<Metric> out;
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric m = static_cast<Metric>(i);
    if (!belongsTo(m, motion)) continue;
    const Needs n = info(m).needs;
    if (n == Needs::Actuation || n == Needs::Rocker || n == Needs::SpringRate || n == Needs::Bar || n == Needs::Strut) continue;
    out.push_back(m);
  }
  return out;
}

TEST(AnalysisJson, EveryNumberOfTheBaselineIsTheAnalysisAtFullPrecision) {
  const Design d = test::example("fsae_baseline");
  const Analysis a = test::analyzeDesign(d);
  const json j = parsed(d, a);
  expectMetrics(j["static"], a.ride(), baselineColumns(Motion::Heave));
  // The FVIC as a point in the plane of the contact point (z = 0 at ride height).
  const Homogeneous2<double>& f = a.ride().fvic;
  ASSERT_TRUE(j["static"]["fvic"].is_array());
  EXPECT_EQ(j["static"]["fvic"][0].get<double>(), f.x / f.w);
  EXPECT_EQ(j["static"]["fvic"][1].get<double>(), f.y / f.w);
  EXPECT_NEAR(j["static"]["fvic"][2].get<double>(), 0.0, 1e-15);
  EXPECT_TRUE(j["static"]["svic"].is_null());  // the pivot axes are parallel in side view
  EXPECT_NEAR(j["static"]["fvic"][0].get<double>(), -25.673, 1e-3);  // docs/output-files.md
  ASSERT_EQ(j["sweep"].size(), a.heave().sweep.positions.size());
  for (std::size_t k = 0; k < j["sweep"].size(); ++k) {
    EXPECT_EQ(j["sweep"][k]["travel"].get<double>(), a.heave().sweep.positions[k].at);
    expectMetrics(j["sweep"][k], a.heave().sweep.positions[k].metrics, baselineColumns(Motion::Heave));
  }
  ASSERT_TRUE(a.result(Motion::Steer) && a.result(Motion::Roll));
  ASSERT_EQ(j["steer"].size(), 41u);
  for (std::size_t k = 0; k < j["steer"].size(); ++k) {
    EXPECT_EQ(j["steer"][k]["rack"].get<double>(), a.result(Motion::Steer)->sweep.positions[k].at);
    expectMetrics(j["steer"][k], a.result(Motion::Steer)->sweep.positions[k].metrics, baselineColumns(Motion::Steer));
  }
  // No Ackermann with the rack centred: null there, a number elsewhere.
  EXPECT_TRUE(j["steer"][20]["ackermann"].is_null());
  EXPECT_TRUE(j["steer"][40]["ackermann"].is_number());
  ASSERT_EQ(j["roll"].size(), 21u);
  for (std::size_t k = 0; k < j["roll"].size(); ++k) {
    EXPECT_EQ(j["roll"][k]["roll_angle"].get<double>(), a.result(Motion::Roll)->sweep.positions[k].at);
    expectMetrics(j["roll"][k], a.result(Motion::Roll)->sweep.positions[k].metrics, baselineColumns(Motion::Roll));
  }
  // The summary: every item, in order, with its value.
  const std::vector<SummaryItem> items = summaryItems(d, a);
  const nlohmann::ordered_json ordered = io::analysisToJson(d, a);
  ASSERT_EQ(ordered["summary"].size(), items.size());
  std::size_t i = 0;
  for (const auto& [key, value] : ordered["summary"].items()) {
    EXPECT_EQ(key, items[i].name);
    ASSERT_TRUE(items[i].value) << key;
    EXPECT_EQ(value.get<double>(), *items[i].value) << key;
    ++i;
  }
  EXPECT_EQ(j["summary"]["camber_gain"].get<double>(), *a.statistic(Metric::Camber, Statistic::Gain));
  EXPECT_EQ(j["summary"]["steering_ratio"].get<double>(), *a.result(Motion::Steer)->statistic(Metric::SteeringRatio, Statistic::Static));
  ASSERT_EQ(j["cornering_roll_center"].size(), a.cornering.size());
  for (std::size_t k = 0; k < a.cornering.size(); ++k) {
    EXPECT_EQ(j["cornering_roll_center"][k]["lateral"].get<double>(), a.cornering[k].lateral);
    EXPECT_EQ(j["cornering_roll_center"][k]["height"].get<double>(), a.cornering[k].height);
  }
}

TEST(AnalysisJson, ASpringLinkageAddsItsMetricsAndPoints) {
  const Design d = test::example("fsae_pushrod");
  const Analysis a = test::analyzeDesign(d);
  const json j = parsed(d, a);
  for (const char* key : {"spring_length", "spring_travel", "rocker_angle", "motion_ratio", "wheel_rate"}) {
    ASSERT_TRUE(j["static"].contains(key)) << key;
    EXPECT_TRUE(j["static"][key].is_number()) << key;
  }
  EXPECT_EQ(j["static"]["wheel_rate"].get<double>(), a.ride()[Metric::WheelRate]);
  EXPECT_NEAR(j["static"]["spring_travel"].get<double>(), 0.0, 1e-12);
  const json& points = j["sweep"][0]["points"];
  for (const char* key : {"rod.outer", "rod.inner", "spring.rocker"}) EXPECT_TRUE(points.contains(key)) << key;
  EXPECT_FALSE(points.contains("spring.outer"));
  EXPECT_TRUE(j["summary"].contains("roll_stiffness_springs"));
  EXPECT_EQ(j["roll"][0].contains("spring_travel_left"), true);
}

// Moved from frames_units_test.cpp.
TEST(AnalysisJson, OutputPointsAreInTheInputFrame) {
  const Design d = test::example("fsae_baseline_iso_mm");
  const Analysis a = test::analyzeDesign(d);
  const auto j = io::analysisToJson(d, a);
  EXPECT_EQ(j["frame"], "iso8855");
  EXPECT_EQ(j["units"], "mm");
  // Ride-height wheel centre: slasim (25, 9.75, 0) in  ->  iso (0, 635, 247.65) mm.
  const auto& w = j["sweep"][25]["points"]["wheel_center"];
  EXPECT_NEAR(w[0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(w[1].get<double>(), 635.0, 1e-9);
  EXPECT_NEAR(w[2].get<double>(), 247.65, 1e-9);
  // At full jounce the contact patch is 50.8 mm up: iso z.
  EXPECT_NEAR(j["sweep"][50]["points"]["contact_patch"][2].get<double>(), 50.8, 1e-9);
}

TEST(PointWriter, MirrorsARightHandCornerThenTurnsToTheFilesFrame) {
  Design d;
  const Vec3<double> p{1.0, 2.0, 3.0};
  EXPECT_EQ(io::PointWriter(d)(p), nlohmann::ordered_json::parse("[1.0, 2.0, 3.0]"));
  d.side = Side::Right;
  EXPECT_EQ(io::PointWriter(d)(p), nlohmann::ordered_json::parse("[-1.0, 2.0, 3.0]"));
  // ISO 8855: x forward (slasim z), y left (slasim x), z up (slasim y).
  d.frame = Frame::Iso8855;
  EXPECT_EQ(io::PointWriter(d)(p), nlohmann::ordered_json::parse("[3.0, -1.0, 2.0]"));
  d.side = Side::Left;
  EXPECT_EQ(io::PointWriter(d)(p), nlohmann::ordered_json::parse("[3.0, 1.0, 2.0]"));
  // No -0 in a file: the mirror of 0 is 0.
  d.side = Side::Right;
  d.frame = Frame::Slasim;
  EXPECT_FALSE(std::signbit(io::PointWriter(d)({0.0, 1.0, 1.0})[0].get<double>()));
}

TEST(JsonNumber, NotFiniteIsNullAndMinusZeroIsZero) {
  EXPECT_TRUE(io::jsonNumber(std::numeric_limits<double>::quiet_NaN()).is_null());
  EXPECT_TRUE(io::jsonNumber(std::numeric_limits<double>::infinity()).is_null());
  EXPECT_TRUE(io::jsonNumber(-std::numeric_limits<double>::infinity()).is_null());
  EXPECT_TRUE(io::jsonNumber(std::optional<double>()).is_null());
  EXPECT_EQ(io::jsonNumber(std::optional<double>(2.5)).get<double>(), 2.5);
  const nlohmann::ordered_json z = io::jsonNumber(-0.0);
  EXPECT_FALSE(std::signbit(z.get<double>()));
  EXPECT_EQ(z.dump(), "0.0");
  EXPECT_EQ(io::jsonNumber(0.1).dump(), "0.1");
  EXPECT_EQ(io::jsonNumber(-1.2345678901234567).get<double>(), -1.2345678901234567);
}

TEST(JsonText, TwoSpacesANewlineAndInvalidUtf8Replaced) {
  nlohmann::ordered_json j = {{"a", 1}, {"b", {{"c", "x\xff"}}}};
  const std::string text = io::jsonText(j);
  EXPECT_EQ(text, "{\n  \"a\": 1,\n  \"b\": {\n    \"c\": \"x\xef\xbf\xbd\"\n  }\n}\n");
  EXPECT_TRUE(json::parse(text).is_object());
}

// The CSV, split into rows and cells.
std::vector<std::vector<std::string>> csvCells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    rows.push_back(cells);
  }
  return rows;
}

// Every row of a motion's CSV is its position: the variable, then each column's metric (an
// empty cell where undefined), each number the analysis' double.
void expectRows(const std::vector<std::vector<std::string>>& cells, const Sweep& s, const std::vector<Metric>& columns) {
  ASSERT_EQ(cells.size(), s.positions.size() + 1);
  for (std::size_t k = 0; k < s.positions.size(); ++k) {
    const std::vector<std::string>& row = cells[k + 1];
    ASSERT_EQ(row.size(), columns.size() + 1);
    EXPECT_EQ(std::strtod(row[0].c_str(), nullptr), s.positions[k].at);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Metrics<double>& m = s.positions[k].metrics;
      SCOPED_TRACE(std::string(info(columns[c]).name) + " at " + row[0]);
      EXPECT_NE(row[c + 1], "-0");
      if (!m.has(columns[c])) {
        EXPECT_EQ(row[c + 1], "");
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(row[c + 1].c_str(), &end);
      EXPECT_EQ(*end, '\0');
      EXPECT_EQ(v, m[columns[c]]);
    }
  }
}

TEST(AnalysisCsv, TheParallelogramsColumnsUnitsAndRows) {
  const Design d = test::parallelogram();
  const Analysis a = test::analyzeDesign(d);
  const std::string csv = io::analysisCsv(d, a);
  const std::vector<std::vector<std::string>> cells = csvCells(csv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "travel [in],camber [deg],toe [deg],caster [deg],kingpin_inclination [deg],mechanical_trail [in],scrub_radius [in],"
            "spindle_length [in],track_change [in],wheelbase_change [in],fvsa_length [in],roll_center_height [in],"
            "kinematic_roll_center_height [in],anti_dive [%],anti_lift [%],anti_squat [%],mechanical_trail_wheel [in],"
            "scrub_radius_wheel [in],camber_front_view [deg]");
  expectRows(cells, a.heave().sweep, kCornerColumns);
  // The first row by hand: full rebound, h = -3; FVSA and the rear axle's anti-features empty.
  const std::vector<std::string>& first = cells[1];
  EXPECT_EQ(first[0], "-3");
  EXPECT_NEAR(std::strtod(first[8].c_str(), nullptr), 30.0 * (std::sqrt(0.96) - 1.0), 1e-12);  // track change
  EXPECT_EQ(first[10], "");  // fvsa_length
  EXPECT_EQ(first[14], "");  // anti_lift
  EXPECT_EQ(first[15], "");  // anti_squat
  EXPECT_EQ(cells[31][0], "0");
  EXPECT_EQ(cells[31][1], "0");  // camber at ride height
}

TEST(AnalysisCsv, MillimetresSpringsSteerAndRoll) {
  // The millimetre copy of the baseline: lengths in mm, the rest as before.
  const Design mm = test::example("fsae_baseline_iso_mm");
  const Analysis am = test::analyzeDesign(mm);
  const std::string csv = io::analysisCsv(mm, am);
  EXPECT_EQ(csv.substr(0, csv.find(',', csv.find(',') + 1)), "travel [mm],camber [deg]");
  EXPECT_CONTAINS(csv.substr(0, csv.find('\n')), ",mechanical_trail [mm],");
  expectRows(csvCells(csv), am.heave().sweep, kCornerColumns);
  // The pushrod: its spring columns after the corner's, with their units.
  const Design pushrod = test::example("fsae_pushrod");
  const Analysis ap = test::analyzeDesign(pushrod);
  const std::string heave = io::analysisCsv(pushrod, ap);
  EXPECT_CONTAINS(heave.substr(0, heave.find('\n')),
                  ",camber_front_view [deg],spring_length [in],spring_travel [in],rocker_angle [deg],motion_ratio [in/in],wheel_rate [lbf/in]");
  std::vector<Metric> spring = kCornerColumns;
  spring.insert(spring.end(), {Metric::SpringLength, Metric::SpringTravel, Metric::RockerAngle, Metric::MotionRatio, Metric::WheelRate});
  expectRows(csvCells(heave), ap.heave().sweep, spring);
  // Steer and roll of the baseline.
  const Design d = test::example("fsae_baseline");
  const Analysis a = test::analyzeDesign(d);
  const std::string steer = io::motionCsv(d, *a.result(Motion::Steer));
  EXPECT_EQ(steer.substr(0, steer.find(',')), "rack [in]");
  EXPECT_CONTAINS(steer.substr(0, steer.find('\n')),
                  ",steer_left [deg],steer_right [deg],mean_steer [deg],ackermann [%],ackermann_error [deg],steering_wheel_angle [deg],"
                  "steering_ratio [deg/deg]");
  expectRows(csvCells(steer), a.result(Motion::Steer)->sweep, baselineColumns(Motion::Steer));
  const std::string roll = io::motionCsv(d, *a.result(Motion::Roll));
  EXPECT_EQ(roll.substr(0, roll.find('\n')),
            "roll_angle [deg],roll_center_height [in],travel_left [in],travel_right [in],camber_ground_left [deg],"
            "camber_ground_right [deg],toe_left [deg],toe_right [deg],roll_center_lateral [in],track_change_left [in],"
            "track_change_right [in]");
  expectRows(csvCells(roll), a.result(Motion::Roll)->sweep, baselineColumns(Motion::Roll));
}

TEST(DesignFile, KeysInTheExamplesOrderAndARoundTrip) {
  Design d = test::parallelogram();
  const nlohmann::ordered_json j = io::designToJson(d);
  EXPECT_EQ(keysOf(j), (std::vector<std::string>{"name", "units", "frame", "hardpoints", "vehicle", "analysis"}));
  EXPECT_EQ(j["hardpoints"]["upper_outer"], nlohmann::ordered_json::parse("[20.0, 12.0, 0.0]"));
  EXPECT_EQ(j["analysis"]["travel"], 6.0);
  EXPECT_EQ(j["analysis"]["steps"], 30);
  EXPECT_EQ(j["vehicle"]["wheelbase"], 60.0);
  // A right-hand corner says so, with its points on the right.
  d.side = Side::Right;
  const nlohmann::ordered_json r = io::designToJson(d);
  EXPECT_EQ(r["side"], "right");
  EXPECT_EQ(r["hardpoints"]["upper_outer"], nlohmann::ordered_json::parse("[-20.0, 12.0, 0.0]"));
  // The text reads back to the same design, every coordinate to the last bit.
  for (const char* name : {"fsae_baseline", "fsae_pushrod", "fsae_baseline_iso_mm"}) {
    const Design e = test::example(name);
    const Design back = io::parseDesign(io::designFileText(e), "back.json");
    for (int i = 0; i < kHardPointCount; ++i) {
      if (!e.points.has(static_cast<P>(i))) continue;
      EXPECT_EQ(back.hardpoints.points[i].x, e.hardpoints.points[i].x) << name << " " << kHardPointNames[i];
      EXPECT_EQ(back.hardpoints.points[i].y, e.hardpoints.points[i].y) << name << " " << kHardPointNames[i];
      EXPECT_EQ(back.hardpoints.points[i].z, e.hardpoints.points[i].z) << name << " " << kHardPointNames[i];
    }
    EXPECT_EQ(io::analysisJson(back, analyze(back)), io::analysisJson(e, analyze(e))) << name;
  }
}

}  // namespace
}  // namespace slasim
