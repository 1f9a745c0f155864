// The serve API in-process (src/serve/api.*, request_checks.*, api_error.*, and handleRequest's
// routing in server.cpp), no sockets: every reply's numbers against the core's own analysis,
// sensitivity and scan of the same design; every refusal with its status and the field it names;
// the Host and Origin checks; the body checks. tests/serve_api_test.py drives the same endpoints
// over HTTP.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>
#include <map>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/study_writer.hpp"
#include "slasim/serve/api.hpp"
#include "serve/api_error.hpp"
#include "slasim/serve/request_checks.hpp"
#include "slasim/serve/server.hpp"
#include "slasim/studies.hpp"
#include "slasim/io/vehicle_reader.hpp"
#include "slasim/vehicle_analysis.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using json = nlohmann::json;
using serve::Api;
using serve::ApiError;
using serve::Reply;

std::string fileText(const Design& d) { return io::designFileText(d); }
json designJson(const Design& d) { return json::parse(fileText(d)); }

// The baseline as the server reads a body: through the design-file text.
Design baseline() { return io::parseDesign(fileText(test::example("fsae_baseline")), "design"); }

Api baselineApi(std::optional<json> targets = std::nullopt, std::string path = "") {
  return Api(serve::Session{test::example("fsae_baseline"), std::move(path), std::move(targets)});
}

struct Refusal {
  int status = 0;
  std::string field, message;
};

// The ApiError a call throws (a failure if it returns).
Refusal refusal(const std::function<Reply()>& call) {
  try {
    const Reply r = call();
    ADD_FAILURE() << "expected a refusal, got " << r.status << ": " << r.body.substr(0, 200);
  } catch (const ApiError& e) {
    return {e.status(), e.field(), e.what()};
  }
  return {};
}

json bodyOf(const Reply& r) {
  EXPECT_EQ(r.status, 200) << r.body.substr(0, 300);
  return json::parse(r.body);
}

// ---- /api/analyze, /api/csv, /api/design-file, /api/report --------------------------------

TEST(ServeAnalyze, TheReplyIsTheAnalysisOfTheDesign) {
  const Api api = baselineApi();
  const Design d = baseline();
  const Analysis a = analyze(d);
  const Reply r = api.analyze(fileText(d), false);
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "application/json");
  EXPECT_EQ(r.body, io::analysisJson(d, a));  // byte for byte what `analyze --json` writes
  const json j = json::parse(r.body);
  EXPECT_EQ(j["static"]["caster"].get<double>(), a.ride()[Metric::Caster]);
  EXPECT_NEAR(j["static"]["caster"].get<double>(), 5.336, 1e-3);  // the seed's printout
  EXPECT_EQ(j["summary"]["camber_gain"].get<double>(), *a.statistic(Metric::Camber, Statistic::Gain));
  EXPECT_EQ(j["sweep"].size(), 51u);
  EXPECT_EQ(j["steer"].size(), 41u);
  EXPECT_FALSE(j.contains("plots"));
}

TEST(ServeAnalyze, WithPlotsTheSameNumbersAndEverySvg) {
  const Api api = baselineApi();
  const Design d = baseline();
  const json j = bodyOf(api.analyze(fileText(d), true));
  ASSERT_TRUE(j["plots"].is_array());
  EXPECT_GT(j["plots"].size(), 10u);
  for (const json& p : j["plots"]) {
    EXPECT_TRUE(p["id"].is_string() && !p["id"].get<std::string>().empty());
    EXPECT_TRUE(p["title"].is_string());
    EXPECT_EQ(p["svg"].get<std::string>().rfind("<svg", 0), 0u) << p["id"];
  }
  json without = j;
  without.erase("plots");
  EXPECT_EQ(without, json::parse(io::analysisJson(d, analyze(d))));
}

TEST(ServeAnalyze, BadDesignsAreRefusedNamingTheField) {
  const Api api = baselineApi();
  json bad = designJson(baseline());
  bad["hardpoints"]["upper_outer"] = {1.0, 2.0};
  Refusal e = refusal([&] { return api.analyze(bad.dump(), false); });
  EXPECT_EQ(e.status, 400);
  EXPECT_EQ(e.field, "hardpoints.upper_outer");
  json unknown = designJson(baseline());
  unknown["colour"] = "red";
  e = refusal([&] { return api.analyze(unknown.dump(), false); });
  EXPECT_EQ(e.status, 400);
  EXPECT_EQ(e.field, "colour");
  EXPECT_CONTAINS(e.message, "unknown key");
  // Malformed JSON names no field but its place.
  e = refusal([&] { return api.analyze("{\"name\": ", false); });
  EXPECT_EQ(e.status, 400);
  EXPECT_EQ(e.field, "");
  EXPECT_CONTAINS(e.message, "line 1, column");
  // A travel the linkage cannot reach is bad input, as for `slasim analyze`.
  json far = designJson(baseline());
  far["analysis"]["travel"] = 60.0;  // +-30 in: beyond where the linkage binds
  far["analysis"]["steps"] = 6;
  e = refusal([&] { return api.analyze(far.dump(), false); });
  EXPECT_EQ(e.status, 400);
  EXPECT_EQ(e.field, "analysis.travel");
  // Too large.
  e = refusal([&] { return api.analyze(std::string(serve::kMaxBodyBytes + 1, ' '), false); });
  EXPECT_EQ(e.status, 413);
}

TEST(ServeDownloads, TheFilesOfTheDesignWithTheirNames) {
  const Api api = baselineApi();
  const Design d = baseline();
  const Analysis a = analyze(d);
  const Reply csv = api.csv(fileText(d));
  EXPECT_EQ(csv.status, 200);
  EXPECT_EQ(csv.body, io::analysisCsv(d, a));
  EXPECT_EQ(csv.content_type, "text/csv; charset=utf-8");
  // The name keeps letters, digits, - and _, one _ for each run of anything else, 60 at most.
  const std::string stem = "2009-10_Formula_Buckeyes_front_SLASIM_baseline_thesis_Tables";
  ASSERT_EQ(stem.size(), 60u);
  ASSERT_EQ(csv.headers.size(), 1u);
  EXPECT_EQ(csv.headers[0].first, "Content-Disposition");
  EXPECT_EQ(csv.headers[0].second, "attachment; filename=\"" + stem + ".csv\"");
  const Reply file = api.designFile(fileText(d));
  EXPECT_EQ(file.body, fileText(d));
  EXPECT_EQ(file.content_type, "application/json");
  EXPECT_EQ(file.headers[0].second, "attachment; filename=\"" + stem + ".json\"");
  const Reply report = api.report(fileText(d));
  EXPECT_EQ(report.status, 200);
  EXPECT_EQ(report.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(report.headers[0].second, "attachment; filename=\"" + stem + ".html\"");
  EXPECT_CONTAINS(report.body, "Formula Buckeyes");
  // A name with nothing to keep is "design".
  json odd = designJson(d);
  odd["name"] = "(( ))";
  EXPECT_EQ(api.designFile(odd.dump()).headers[0].second, "attachment; filename=\"design.json\"");
  odd["name"] = "a b";
  EXPECT_EQ(api.csv(odd.dump()).headers[0].second, "attachment; filename=\"a_b.csv\"");
  // A download of a bad design is refused like an analysis.
  json bad = designJson(d);
  bad["vehicle"]["axle"] = "middle";
  EXPECT_EQ(refusal([&] { return api.csv(bad.dump()); }).field, "vehicle.axle");
}

// ---- /api/session and /api/save ------------------------------------------------------------

TEST(ServeSession, TheStartDesignItsPointsAndStatistics) {
  const json targets = json::parse(R"({"units": "in", "frame": "slasim",
    "variables": [{"point": "upper_outer", "axis": "y", "range": 1.0}],
    "targets": [{"metric": "camber", "statistic": "static", "value": -1.5, "tolerance": 0.02}]})");
  const Api api = baselineApi(targets);
  const json s = bodyOf(api.session());
  const Design d = test::example("fsae_baseline");
  EXPECT_EQ(s["design"], json::parse(io::designToJson(d).dump()));
  EXPECT_TRUE(s["file"].is_null());
  EXPECT_EQ(s["can_save"], false);
  EXPECT_EQ(s["targets"], targets);
  ASSERT_EQ(s["points"].size(), static_cast<std::size_t>(kCornerPointCount));
  EXPECT_EQ(s["points"][0]["name"], "upper_front_inner");
  EXPECT_EQ(s["points"][0]["field"], "hardpoints.upper_front_inner");
  const std::vector<StatisticRef> defaults = defaultStatistics(d.vehicle);
  ASSERT_EQ(s["statistics"].size(), defaults.size());
  for (std::size_t i = 0; i < defaults.size(); ++i) EXPECT_EQ(s["statistics"][i], defaults[i].label());
  EXPECT_TRUE(bodyOf(baselineApi().session())["targets"].is_null());
}

TEST(ServeSave, WritesOnlyTheStartFileAndOnlyADesignThatAnalyses) {
  EXPECT_EQ(refusal([&] { return baselineApi().save(fileText(baseline())); }).status, 409);  // started without a file
  char path[] = "/tmp/slasim_serve_save_XXXXXX.json";
  const int fd = mkstemps(path, 5);
  ASSERT_GE(fd, 0);
  close(fd);
  {
    std::ofstream(path) << fileText(test::example("fsae_baseline"));
  }
  const Api api = baselineApi(std::nullopt, path);
  EXPECT_EQ(bodyOf(api.session())["can_save"], true);
  Design moved = baseline();
  moved.hardpoints[HardPoint::UpperOuter].y += 0.25;
  const json saved = bodyOf(api.save(fileText(moved)));
  EXPECT_EQ(saved["saved"], std::string(path).substr(5));  // the file's name
  const Design back = io::readDesign(path);
  EXPECT_EQ(back.hardpoints[HardPoint::UpperOuter].y, moved.hardpoints[HardPoint::UpperOuter].y);
  // A design that binds within its travel is not written over a good one.
  json far = designJson(moved);
  far["analysis"]["travel"] = 60.0;  // +-30 in: beyond where the linkage binds
  far["analysis"]["steps"] = 6;
  EXPECT_EQ(refusal([&] { return api.save(far.dump()); }).field, "analysis.travel");
  EXPECT_EQ(io::readDesign(path).hardpoints[HardPoint::UpperOuter].y, moved.hardpoints[HardPoint::UpperOuter].y);
  EXPECT_EQ(io::readDesign(path).analysis.travel, 4.0);
  std::remove(path);
}

// ---- /api/plots ----------------------------------------------------------------------------

json plotsBody(const json& design, std::optional<json> reference = std::nullopt, std::optional<json> targets = std::nullopt) {
  json b = {{"design", design}};
  if (reference) b["reference"] = *reference;
  if (targets) b["targets"] = *targets;
  return b;
}

TEST(ServePlots, StaticSummaryAndTargetRowsAreTheCoresNumbers) {
  const Api api = baselineApi();
  const Design d = baseline();
  const Design ref = test::example("fsae_improved");
  const Analysis a = analyze(d), r = analyze(ref);
  const json targets = json::parse(R"({"units": "in", "frame": "slasim", "variables": [],
    "variables": [{"point": "upper_outer", "axis": "y", "range": 1.0}],
    "targets": [{"metric": "camber", "statistic": "static", "value": -1.5, "tolerance": 0.02},
                {"metric": "toe", "statistic": "max_abs_change", "max": 0.05}]})");
  const Reply reply = api.plots(plotsBody(designJson(d), designJson(ref), targets).dump());
  const json j = bodyOf(reply);
  EXPECT_EQ(j["name"], d.name);
  EXPECT_EQ(j["units"], "in");
  // Static rows: each heave metric of the design at ride height beside the reference's.
  int rows = 0;
  for (const json& row : j["static"]) {
    const std::optional<Metric> m = metricFromName(row["name"].get<std::string>());
    ASSERT_TRUE(m) << row["name"];
    SCOPED_TRACE(row["name"].get<std::string>());
    if (a.ride().has(*m)) {
      EXPECT_EQ(row["value"].get<double>(), a.ride()[*m]);
    } else {
      EXPECT_TRUE(row["value"].is_null());
    }
    if (r.ride().has(*m)) {
      EXPECT_EQ(row["reference"].get<double>(), r.ride()[*m]);
    } else {
      EXPECT_TRUE(row["reference"].is_null());
    }
    EXPECT_EQ(row["unit"], unitName(info(*m).quantity, Units::Inch));
    ++rows;
  }
  EXPECT_GE(rows, 10);
  // Summary rows: every summary item of both.
  const std::vector<SummaryItem> items = summaryItems(d, a), ref_items = summaryItems(ref, r);
  ASSERT_EQ(j["summary"].size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(j["summary"][i]["name"], items[i].name);
    EXPECT_EQ(j["summary"][i]["unit"], items[i].unit);
    EXPECT_EQ(j["summary"][i]["value"].get<double>(), *items[i].value) << items[i].name;
  }
  EXPECT_EQ(j["summary"][0]["reference"].get<double>(), *ref_items[0].value);
  // Target rows: judged on the statistic, the baseline (camber 0) 1.48 deg short of -1.5 +- 0.02.
  ASSERT_EQ(j["targets"].size(), 2u);
  const json& camber = j["targets"][0];
  EXPECT_EQ(camber["label"], "camber.static");
  EXPECT_EQ(camber["unit"], "deg");
  EXPECT_EQ(camber["value"].get<double>(), *a.statistic(Metric::Camber, Statistic::Static));
  EXPECT_EQ(camber["reference"].get<double>(), *r.statistic(Metric::Camber, Statistic::Static));
  EXPECT_EQ(camber["met"], false);
  EXPECT_NEAR(camber["shortfall"].get<double>(), 1.48, 1e-12);
  const json& toe = j["targets"][1];
  EXPECT_EQ(toe["value"].get<double>(), *a.statistic(Metric::Toe, Statistic::MaxAbsChange));
  EXPECT_NEAR(toe["shortfall"].get<double>(), *a.statistic(Metric::Toe, Statistic::MaxAbsChange) - 0.05, 1e-12);
  // Timing and the plots, after everything else.
  for (const char* k : {"parse_ms", "analyze_ms", "plots_ms", "server_ms"}) EXPECT_GE(j["timing"][k].get<double>(), 0.0) << k;
  EXPECT_GT(j["plots"].size(), 10u);
  ASSERT_EQ(reply.headers.size(), 1u);
  EXPECT_EQ(reply.headers[0].first, "Server-Timing");
  EXPECT_CONTAINS(reply.headers[0].second, "total;dur=");
}

// The corner's drawing is the linkage's own list (cornerSegments): every segment by the design
// fields of its two points, in order, with its kind; the spring linkage's after the linkage's.
TEST(ServeDrawing, TheSegmentsOfTheLinkageAndTheSpringLinkage) {
  const json s = bodyOf(baselineApi().session());
  ASSERT_EQ(s["drawing"].size(), kDoubleWishboneSegments.size());
  for (std::size_t i = 0; i < kDoubleWishboneSegments.size(); ++i) {
    EXPECT_EQ(s["drawing"][i]["a"], io::designField(kDoubleWishboneSegments[i].a));
    EXPECT_EQ(s["drawing"][i]["b"], io::designField(kDoubleWishboneSegments[i].b));
    EXPECT_EQ(s["drawing"][i]["kind"], std::string(name(kDoubleWishboneSegments[i].kind)));
  }
  EXPECT_EQ(s["drawing"][0], json::parse(R"({"a": "hardpoints.upper_front_inner", "b": "hardpoints.upper_outer", "kind": "arm"})"));
  EXPECT_EQ(s["drawing"][9]["kind"], "tie_rod");
  const Design pushrod = io::parseDesign(fileText(test::example("fsae_pushrod")), "design");
  const json j = bodyOf(baselineApi().plots(plotsBody(designJson(pushrod)).dump()));
  const std::vector<LinkageSegment> expected = cornerSegments(pushrod.layout);
  ASSERT_EQ(expected.size(), 18u);  // eleven of the linkage, the rod, rocker axis, two rocker arms, spring, drop link, bar axis
  ASSERT_EQ(j["drawing"].size(), expected.size());
  EXPECT_EQ(j["drawing"][11], json::parse(R"({"a": "actuation.rod.outer", "b": "actuation.rod.inner", "kind": "rod"})"));
  EXPECT_EQ(j["drawing"][17], json::parse(R"({"a": "actuation.anti_roll_bar.axis[0]", "b": "actuation.anti_roll_bar.axis[1]", "kind": "axis"})"));
}

// A strut design is edited like a wishbone one: its drawing is the strut's segments, and a
// moved top mount comes back with the numbers the analysis of the moved design gives.
TEST(ServeDrawing, AStrutIsDrawnAndEditedLikeAWishbone) {
  const Design strut = io::parseDesign(fileText(test::example("macpherson_front")), "design");
  Design moved = strut;
  moved.hardpoints[HardPoint::StrutTop].x += 10.0;  // the top mount 10 mm outboard (slasim x): less kingpin inclination
  const json j = bodyOf(baselineApi().plots(plotsBody(designJson(moved)).dump()));
  ASSERT_EQ(j["drawing"].size(), kMacPhersonSegments.size());
  EXPECT_EQ(j["drawing"][4], json::parse(R"({"a": "hardpoints.strut_lower", "b": "hardpoints.strut_top", "kind": "strut"})"));
  const Analysis now = analyze(moved);
  bool found = false;
  for (const json& row : j["static"]) {
    if (row["name"] != "kingpin_inclination") continue;
    EXPECT_EQ(row["value"].get<double>(), now.ride()[Metric::KingpinInclination]);
    found = true;
  }
  EXPECT_TRUE(found);
  EXPECT_LT(now.ride()[Metric::KingpinInclination], analyze(strut).ride()[Metric::KingpinInclination] - 0.5);
}

TEST(ServePlots, WithoutAReferenceTheStartDesignIsTheReference) {
  const Api api = baselineApi();
  Design moved = baseline();
  moved.hardpoints[HardPoint::LowerOuter].y += 0.3;
  const Analysis start = analyze(baseline()), now = analyze(moved);
  const json j = bodyOf(api.plots(plotsBody(designJson(moved)).dump()));
  for (const json& row : j["static"]) {
    if (row["name"] != "roll_center_height") continue;
    EXPECT_EQ(row["value"].get<double>(), now.ride()[Metric::RollCenterHeight]);
    EXPECT_EQ(row["reference"].get<double>(), start.ride()[Metric::RollCenterHeight]);
    EXPECT_GT(std::abs(row["value"].get<double>() - row["reference"].get<double>()), 0.1);
  }
  EXPECT_TRUE(j["targets"].empty());
}

// The text of each plot of a reply, by id: its "svg", or its "lines" made in the text of the same
// plot in `shown` (the reply the request named as "since").
std::map<std::string, std::string> plotTexts(const json& reply, const std::map<std::string, std::string>& shown) {
  std::map<std::string, std::string> out;
  for (const json& p : reply["plots"]) {
    const std::string id = p["id"];
    if (p.contains("svg")) {
      out[id] = p["svg"];
      continue;
    }
    std::vector<std::string> lines;
    std::istringstream text(shown.at(id));
    for (std::string line; std::getline(text, line, '\n');) lines.push_back(line);
    if (!shown.at(id).empty() && shown.at(id).back() == '\n') lines.emplace_back();
    for (const json& change : p["lines"]) lines.at(change[0].get<std::size_t>()) = change[1].get<std::string>();
    std::string joined;
    for (std::size_t i = 0; i < lines.size(); ++i) joined += (i ? "\n" : "") + lines[i];
    out[id] = joined;
  }
  return out;
}

TEST(ServePlots, SinceAReplyEachPlotIsItsChangedLinesAndTheyMakeTheWholePlot) {
  const Api api = baselineApi();
  const json first = bodyOf(api.plots(plotsBody(designJson(baseline())).dump()));
  const std::map<std::string, std::string> shown = plotTexts(first, {});
  Design moved = baseline();
  moved.hardpoints[HardPoint::UpperOuter].y += 0.01;
  const json whole = bodyOf(api.plots(plotsBody(designJson(moved)).dump()));
  json body = plotsBody(designJson(moved));
  body["since"] = first["plots_id"];
  const Reply delta = api.plots(body.dump());
  const json changes = bodyOf(delta);
  // The same plots, text for text, as the whole reply has them.
  EXPECT_EQ(plotTexts(changes, shown), plotTexts(whole, {}));
  int as_lines = 0;
  for (const json& p : changes["plots"]) as_lines += p.contains("lines");
  EXPECT_GE(as_lines, 15);  // of 21: a flat curve's axes move, and a plot with another line count is sent whole
  EXPECT_LT(delta.body.size(), api.plots(plotsBody(designJson(moved)).dump()).body.size() / 2);
  // Each reply has its own id; one the server never gave, or a number, gets whole plots or a refusal.
  EXPECT_NE(changes["plots_id"], first["plots_id"]);
  body["since"] = "0-1";
  for (const json& p : bodyOf(api.plots(body.dump()))["plots"]) EXPECT_TRUE(p.contains("svg")) << p["id"];
  body["since"] = 7;
  EXPECT_EQ(refusal([&] { return api.plots(body.dump()); }).field, "since");
}

TEST(ServePlots, RefusalsNameTheMemberAndTheFieldInIt) {
  const Api api = baselineApi();
  const json d = designJson(baseline());
  EXPECT_EQ(refusal([&] { return api.plots(json({{"design", 5}}).dump()); }).field, "design");
  EXPECT_EQ(refusal([&] { return api.plots(json::object().dump()); }).field, "design");
  json extra = plotsBody(d);
  extra["colour"] = 1;
  EXPECT_EQ(refusal([&] { return api.plots(extra.dump()); }).field, "colour");
  json bad = d;
  bad["hardpoints"]["wheel_center"] = "here";
  Refusal e = refusal([&] { return api.plots(plotsBody(bad).dump()); });
  EXPECT_EQ(e.status, 400);
  EXPECT_EQ(e.field, "design.hardpoints.wheel_center");
  EXPECT_EQ(refusal([&] { return api.plots(plotsBody(d, bad).dump()); }).field, "reference.hardpoints.wheel_center");
  EXPECT_EQ(refusal([&] { return api.plots(plotsBody(d, json::array()).dump()); }).field, "reference");
  const json targets = json::parse(R"({"units": "in", "frame": "slasim",
    "variables": [{"point": "upper_outer", "axis": "y", "range": 1.0}],
    "targets": [{"metric": "cambre", "statistic": "static", "value": -1.5, "tolerance": 0.02}]})");
  EXPECT_EQ(refusal([&] { return api.plots(plotsBody(d, std::nullopt, targets).dump()); }).field, "targets.targets[0].metric");
  EXPECT_EQ(refusal([&] { return api.plots("[1, 2]"); }).message, "the request body must be a JSON object, not an array");
}

// ---- /api/sensitivity and /api/scan ----------------------------------------------------------

TEST(ServeSensitivity, TheReplyIsTheCoresSensitivity) {
  const Api api = baselineApi();
  const Design d = baseline();
  const json body = {{"design", designJson(d)}, {"metrics", {"camber.gain", "roll.camber_ground_left.gain"}}};
  const Reply r = api.sensitivity(body.dump());
  const std::vector<StatisticRef> stats = {{Motion::Heave, Metric::Camber, Statistic::Gain},
                                           {Motion::Roll, Metric::CamberGroundLeft, Statistic::Gain}};
  const std::optional<Sensitivity> s = sensitivity(d, stats);
  ASSERT_TRUE(s);
  EXPECT_EQ(r.body, io::sensitivityJson(d, *s));
  const json j = bodyOf(r);
  const Analysis a = analyze(d);
  EXPECT_NEAR(j["values"][0].get<double>(), *a.statistic(Metric::Camber, Statistic::Gain), 1e-12);
  EXPECT_NEAR(j["values"][1].get<double>(), *a.statistic(Motion::Roll, Metric::CamberGroundLeft, Statistic::Gain), 1e-12);
  EXPECT_EQ(j["coordinates"].size(), 30u);
  // Without "metrics": the defaults.
  const json all = bodyOf(api.sensitivity(json({{"design", designJson(d)}}).dump()));
  EXPECT_EQ(all["statistics"].size(), defaultStatistics(d.vehicle).size());
}

TEST(ServeSensitivity, RefusalsNameTheField) {
  const Api api = baselineApi();
  const json d = designJson(baseline());
  auto fieldOf = [&](const json& metrics) {
    return refusal([&] { return api.sensitivity(json({{"design", d}, {"metrics", metrics}}).dump()); }).field;
  };
  EXPECT_EQ(fieldOf(json::array()), "metrics");
  EXPECT_EQ(fieldOf({"camber.gain,toe.static"}), "metrics[0]");
  EXPECT_EQ(fieldOf({"camber.gain", 3}), "metrics[1]");
  EXPECT_CONTAINS(fieldOf({"camber.slant"}), "metrics");
  EXPECT_EQ(refusal([&] { return api.sensitivity(json({{"design", d}, {"points", 1}}).dump()); }).field, "points");
}

TEST(ServeScan, EachRowIsTheReanalysedDesign) {
  const Api api = baselineApi();
  const Design d = baseline();
  const json body = {{"design", designJson(d)}, {"point", "upper_outer"}, {"axis", "y"}, {"from", 14.5}, {"to", 15.3},
                     {"steps", 2}, {"metrics", {"camber.gain", "roll_center_height.static"}}};
  const json j = bodyOf(api.scan(body.dump()));
  EXPECT_EQ(j["coordinate"], "upper_outer.y");
  EXPECT_EQ(j["statistics"], json({"camber.gain", "roll_center_height.static"}));
  EXPECT_EQ(j["statistic_units"], json({"deg/in", "in"}));
  ASSERT_EQ(j["rows"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const json& row = j["rows"][k];
    const double y = 14.5 + 0.4 * k;
    EXPECT_NEAR(row["value"].get<double>(), y, 1e-12);
    ASSERT_EQ(row["feasible"], true);
    EXPECT_TRUE(row["why"].is_null());
    // The design moved there and analysed from scratch.
    Design moved = d;
    moved.hardpoints[HardPoint::UpperOuter].y = y;
    const Analysis a = analyze(moved);
    EXPECT_NEAR(row["statistics"][0].get<double>(), *a.statistic(Metric::Camber, Statistic::Gain), 1e-9);
    EXPECT_NEAR(row["statistics"][1].get<double>(), *a.statistic(Metric::RollCenterHeight, Statistic::Static), 1e-9);
  }
}

TEST(ServeScan, RefusalsNameTheField) {
  const Api api = baselineApi();
  const json base = {{"design", designJson(baseline())}, {"point", "upper_outer"}, {"axis", "y"}, {"from", 14.5}, {"to", 15.3}};
  auto fieldOf = [&](const char* key, const json& value) {
    json b = base;
    if (value.is_null()) {
      b.erase(key);
    } else {
      b[key] = value;
    }
    return refusal([&] { return api.scan(b.dump()); });
  };
  EXPECT_EQ(fieldOf("point", "upper_ball").field, "point");
  EXPECT_CONTAINS(fieldOf("point", "upper_ball").message, "unknown hard point \"upper_ball\"");
  EXPECT_EQ(fieldOf("point", "rod.outer").field, "point");  // the baseline has no rod
  EXPECT_EQ(fieldOf("point", "contact_patch").field, "point");  // only sideways (x in the slasim frame)
  EXPECT_EQ(fieldOf("axis", "w").field, "axis");
  EXPECT_EQ(fieldOf("to", 14.5).field, "to");
  EXPECT_EQ(fieldOf("steps", 0).field, "steps");
  EXPECT_EQ(fieldOf("steps", 1001).field, "steps");
  EXPECT_EQ(fieldOf("from", json()).field, "from");  // missing
  EXPECT_EQ(fieldOf("from", "low").field, "from");
  // Nowhere in the range can the design be evaluated: the coordinate is named.
  // (the wheel centre below the contact patch: degenerate at every value)
  json nowhere = base;
  nowhere["point"] = "wheel_center";
  nowhere["from"] = -5.0;
  nowhere["to"] = -1.0;
  const Refusal none = refusal([&] { return api.scan(nowhere.dump()); });
  EXPECT_EQ(none.status, 400);
  EXPECT_EQ(none.field, "wheel_center.y");
  EXPECT_CONTAINS(none.message, "no value in [-5, -1] can be evaluated");
}

// ---- /api/optimize ------------------------------------------------------------------------------

// The parallelogram with the contact patch free by +-1 in and static camber -1 deg: the smallest
// change puts the contact patch at 22 + 8 tan(1 deg) (optimize_test's known optimum).
json smallProblem() {
  return json::parse(R"({"units": "in", "frame": "slasim",
    "variables": [{"point": "contact_patch", "axis": "x", "range": 1.0}],
    "targets": [{"metric": "camber", "statistic": "static", "value": -1.0, "tolerance": 0.01},
                {"metric": "scrub_radius", "statistic": "static", "max": 5.0}]})");
}

Design smallDesign() {
  Design d = test::parallelogram();
  d.analysis.travel = 2.0;
  d.analysis.steps = 4;
  return d;
}

json waitFor(Api& api, const std::string& id) {
  for (int i = 0; i < 600; ++i) {
    const json s = bodyOf(api.optimizeStatus(id));
    if (s["state"] != "running") return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ADD_FAILURE() << "job " << id << " still running after 30 s";
  return {};
}

TEST(ServeOptimize, AJobRunsToTheKnownOptimum) {
  Api api(serve::Session{smallDesign(), "", std::nullopt});
  const json body = {{"design", designJson(smallDesign())}, {"targets", smallProblem()}, {"options", {{"max_evaluations", 200}}}};
  const Reply started = api.startOptimize(body.dump());
  EXPECT_EQ(started.status, 202);
  const std::string id = json::parse(started.body)["job"];
  ASSERT_EQ(started.headers.size(), 1u);
  EXPECT_EQ(started.headers[0].first, "Location");
  EXPECT_EQ(started.headers[0].second, "/api/optimize/" + id);
  const json s = waitFor(api, id);
  EXPECT_EQ(s["state"], "done");
  EXPECT_EQ(s["job"], id);
  const json& result = s["result"];
  EXPECT_EQ(result["all_met"], true);
  EXPECT_NEAR(result["variables"][0]["result"].get<double>(), 22.0 + 8.0 * std::tan(M_PI / 180.0), 1e-6);
  EXPECT_NEAR(result["targets"][0]["result"].get<double>(), -1.0, 1e-6);
  // The new design in the file's form, which reads and analyses to the target.
  const Design out = io::designFromJson(result["design"], "result.design");
  EXPECT_NEAR(*analyze(out).statistic(Metric::Camber, Statistic::Static), -1.0, 1e-6);
  // A front between the two targets.
  const json front = {{"design", designJson(smallDesign())}, {"targets", smallProblem()},
                      {"options", {{"max_evaluations", 200}}}, {"pareto", {{"a", "camber.static"}, {"b", 1}, {"points", 3}}}};
  const json f = waitFor(api, json::parse(api.startOptimize(front.dump()).body)["job"]);
  EXPECT_EQ(f["state"], "done");
  EXPECT_EQ(f["result"]["pareto"]["points"].size(), 3u);
}

TEST(ServeOptimize, RefusalsNameTheField) {
  Api api(serve::Session{smallDesign(), "", std::nullopt});
  const json design = designJson(smallDesign());
  auto with = [&](const json& extra) {
    json b = {{"design", design}, {"targets", smallProblem()}};
    b.update(extra);
    return refusal([&] { return api.startOptimize(b.dump()); });
  };
  EXPECT_EQ(refusal([&] { return api.startOptimize(json({{"design", design}}).dump()); }).field, "targets");
  EXPECT_EQ(with({{"options", {{"seed", -1}}}}).field, "options.seed");
  EXPECT_EQ(with({{"options", {{"max_evaluations", 0}}}}).field, "options.max_evaluations");
  EXPECT_EQ(with({{"options", {{"mode", "fastest"}}}}).field, "options.mode");
  EXPECT_EQ(with({{"options", {{"threads", 2}}}}).field, "options.threads");
  EXPECT_EQ(with({{"pareto", {{"a", 0}, {"b", 0}}}}).field, "pareto.b");
  EXPECT_EQ(with({{"pareto", {{"a", -1}, {"b", 1}}}}).field, "pareto.a");
  EXPECT_EQ(with({{"pareto", {{"a", 0}, {"b", 7}}}}).field, "pareto.b");
  EXPECT_EQ(with({{"pareto", {{"a", "toe.gain"}, {"b", 1}}}}).field, "pareto.a");
  EXPECT_EQ(with({{"pareto", {{"a", 0.5}, {"b", 1}}}}).field, "pareto.a");
  EXPECT_EQ(with({{"pareto", {{"a", 0}, {"b", 1}, {"points", 2}}}}).field, "pareto.points");
  json bad = smallProblem();
  bad["variables"][0]["point"] = "upper_ball";
  EXPECT_EQ(with({{"targets", bad}}).field, "targets.variables[0].point");
  // Unknown jobs.
  EXPECT_EQ(refusal([&] { return api.optimizeStatus("999"); }).status, 404);
  EXPECT_EQ(refusal([&] { return api.cancelOptimize("999"); }).status, 404);
}

// ---- request_checks, api_error -----------------------------------------------------------------

TEST(OriginPolicy, OnlyThisServersNamesAndPages) {
  const serve::OriginPolicy p(8765, "");
  EXPECT_TRUE(p.hostAllowed("127.0.0.1:8765"));
  EXPECT_TRUE(p.hostAllowed("LocalHost:8765"));
  EXPECT_FALSE(p.hostAllowed("127.0.0.1:8766"));
  EXPECT_FALSE(p.hostAllowed("127.0.0.1"));
  EXPECT_FALSE(p.hostAllowed("evil.example:8765"));
  EXPECT_FALSE(p.hostAllowed(""));
  EXPECT_TRUE(p.originAllowed("", false));  // no Origin: a script, or the page itself
  EXPECT_TRUE(p.originAllowed("http://localhost:8765", true));
  EXPECT_TRUE(p.originAllowed("HTTP://127.0.0.1:8765", true));
  EXPECT_FALSE(p.originAllowed("null", true));
  EXPECT_FALSE(p.originAllowed("", true));
  EXPECT_FALSE(p.originAllowed("https://localhost:8765", true));
  EXPECT_FALSE(p.originAllowed("http://localhost:8765.evil.example", true));
  // --host adds one name, in URL form.
  const serve::OriginPolicy v6(80, "::1");
  EXPECT_TRUE(v6.hostAllowed("[::1]:80"));
  EXPECT_TRUE(v6.originAllowed("http://[::1]:80", true));
  EXPECT_FALSE(v6.hostAllowed("::1:80"));
  const serve::OriginPolicy named(9000, "Box.Local");
  EXPECT_TRUE(named.hostAllowed("box.local:9000"));
  EXPECT_EQ(serve::urlHost("127.0.0.1"), "127.0.0.1");
  EXPECT_EQ(serve::urlHost("::1"), "[::1]");
  EXPECT_EQ(serve::urlHost("[::1]"), "[::1]");
}

TEST(ParseBody, AnObjectOfAtMostOneMegabyte) {
  EXPECT_EQ(serve::parseBody(R"({"a": [1, 2]})")["a"][1], 2);
  auto refused = [](const std::string& body) { return refusal([&] { serve::parseBody(body); return Reply{}; }); };
  const Refusal big = refused(std::string(serve::kMaxBodyBytes + 1, ' '));
  EXPECT_EQ(big.status, 413);
  EXPECT_EQ(big.message, "request body larger than 1 MB");
  EXPECT_NO_THROW(serve::parseBody("{}" + std::string(serve::kMaxBodyBytes - 2, ' ')));  // exactly 1 MB
  EXPECT_EQ(refused("3").message, "the request body must be a JSON object, not a number");
  const Refusal twice = refused(R"({"a": 1, "a": 2})");
  EXPECT_EQ(twice.status, 400);
  EXPECT_EQ(twice.field, "a");
  EXPECT_CONTAINS(twice.message, "key given twice");
  const Refusal broken = refused("{\n  \"a\": }");
  EXPECT_EQ(broken.status, 400);
  EXPECT_EQ(broken.field, "");
  EXPECT_CONTAINS(broken.message, "line 2, column");
}

TEST(ApiError, ReaderMessagesLoseTheirLabelAndKeepTheirField) {
  const ApiError a = serve::fromInputError(io::InputError("design", "hardpoints.upper_outer", "must be an array"), "design", "");
  EXPECT_EQ(a.status(), 400);
  EXPECT_EQ(a.field(), "hardpoints.upper_outer");
  EXPECT_STREQ(a.what(), "must be an array");
  const ApiError b = serve::fromInputError(io::InputError("design", "hardpoints.upper_outer", "must be an array"), "design", "design");
  EXPECT_EQ(b.field(), "design.hardpoints.upper_outer");
  const ApiError c = serve::fromInputError(io::InputError("design", "", "malformed JSON: at line 3, column 5: oops"), "design", "");
  EXPECT_EQ(c.field(), "");
  EXPECT_STREQ(c.what(), "malformed JSON: at line 3, column 5: oops");
  const ApiError d = serve::fromInputError(io::InputError("design", "", "no field here"), "design", "reference");
  EXPECT_EQ(d.field(), "reference");
  // The error body, with the place of a malformed body as numbers.
  const json e = json::parse(serve::errorBody("malformed JSON: at line 3, column 5: oops", ""));
  EXPECT_EQ(e, json({{"error", "malformed JSON: at line 3, column 5: oops"}, {"field", ""}, {"line", 3}, {"column", 5}}));
  const json f = json::parse(serve::errorBody("must be a number", "hardpoints.upper_outer[1]"));
  EXPECT_EQ(f, json({{"error", "must be a number"}, {"field", "hardpoints.upper_outer[1]"}}));
}

// ---- handleRequest: the checks before any route, and the routes -----------------------------------

serve::HttpRequest request(const std::string& method, const std::string& target, const std::string& body = "",
                           std::vector<std::pair<std::string, std::string>> headers = {{"host", "127.0.0.1:8765"}}) {
  serve::HttpRequest r;
  r.method = method;
  const auto q = target.find('?');
  r.path = target.substr(0, q);
  r.query = q == std::string::npos ? "" : target.substr(q + 1);
  r.headers = std::move(headers);
  r.body = body;
  return r;
}

TEST(HandleRequest, ForeignHostsAndOriginsAreRefusedBeforeAnyRoute) {
  Api api = baselineApi();
  const serve::OriginPolicy policy(8765, "");
  const serve::HttpReply no_host = serve::handleRequest(api, policy, request("GET", "/api/session", "", {}));
  EXPECT_EQ(no_host.status, 403);
  EXPECT_TRUE(no_host.close);
  EXPECT_EQ(json::parse(no_host.body)["field"], "Host");
  const serve::HttpReply rebound =
      serve::handleRequest(api, policy, request("GET", "/api/session", "", {{"host", "attacker.example:8765"}}));
  EXPECT_EQ(rebound.status, 403);
  EXPECT_CONTAINS(json::parse(rebound.body)["error"].get<std::string>(), "attacker.example:8765");
  const serve::HttpReply other = serve::handleRequest(
      api, policy, request("POST", "/api/analyze", fileText(baseline()), {{"host", "127.0.0.1:8765"}, {"origin", "http://evil.example"}}));
  EXPECT_EQ(other.status, 403);
  EXPECT_TRUE(other.close);
  EXPECT_EQ(json::parse(other.body)["field"], "Origin");
}

TEST(HandleRequest, RoutesEachEndpointAndTurnsRefusalsIntoJson) {
  Api api = baselineApi();
  const serve::OriginPolicy policy(8765, "");
  auto send = [&](const std::string& method, const std::string& target, const std::string& body = "") {
    return serve::handleRequest(api, policy, request(method, target, body));
  };
  const Design d = baseline();
  const serve::HttpReply analysed = send("POST", "/api/analyze", fileText(d));
  EXPECT_EQ(analysed.status, 200);
  EXPECT_FALSE(analysed.close);
  EXPECT_EQ(analysed.body, io::analysisJson(d, analyze(d)));
  EXPECT_TRUE(json::parse(send("POST", "/api/analyze?plots=1", fileText(d)).body).contains("plots"));
  EXPECT_FALSE(json::parse(send("POST", "/api/analyze?plots=0", fileText(d)).body).contains("plots"));
  EXPECT_EQ(send("GET", "/api/session").status, 200);
  EXPECT_EQ(send("HEAD", "/api/session").status, 200);
  EXPECT_EQ(send("POST", "/api/csv", fileText(d)).body, io::analysisCsv(d, analyze(d)));
  // Refusals as {"error", "field"} with their status.
  json bad = designJson(d);
  bad["hardpoints"]["upper_outer"] = {1.0, 2.0};
  const serve::HttpReply refused = send("POST", "/api/analyze", bad.dump());
  EXPECT_EQ(refused.status, 400);
  EXPECT_EQ(json::parse(refused.body)["field"], "hardpoints.upper_outer");
  const json malformed = json::parse(send("POST", "/api/analyze", "{\n\n  \"name\": ,").body);
  EXPECT_EQ(malformed["line"], 3);
  EXPECT_TRUE(malformed["column"].is_number());
  EXPECT_EQ(send("GET", "/api/analyze").status, 405);
  EXPECT_EQ(send("DELETE", "/api/session").status, 405);
  EXPECT_EQ(send("GET", "/api/optimize/12").status, 404);  // no such job
  EXPECT_EQ(send("GET", "/api/nothing").status, 404);
  EXPECT_EQ(send("POST", "/api/save", fileText(d)).status, 409);
  // The page, with its content policy.
  const serve::HttpReply page = send("GET", "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.content_type.rfind("text/html", 0), 0u);
  ASSERT_FALSE(page.headers.empty());
  EXPECT_EQ(page.headers[0].first, "Content-Security-Policy");
}

// ---- /api/vehicle (slasim serve CAR.json) ----------------------------------------------------

TEST(ServeVehicle, TheValuesAreTheCarsAndFollowAnEditedAxle) {
  const VehicleDesign car = io::readVehicle(test::examplePath("fsae_car"));
  serve::Session session{car.front, "", std::nullopt};
  session.vehicle = car;
  const Api api(std::move(session));
  const json s = bodyOf(api.session());
  EXPECT_FALSE(s["can_save"].get<bool>());
  ASSERT_TRUE(s["vehicle"].is_object());
  const VehicleAnalysis a = analyzeVehicle(car);
  auto valueOf = [](const json& reply, const std::string& key) {
    for (const json& v : reply["values"])
      if (v["key"] == key) return v["value"].get<double>();
    ADD_FAILURE() << "no " << key;
    return 0.0;
  };
  const json at_start = bodyOf(api.vehicle(json{{"front", s["vehicle"]["front"]}, {"rear", s["vehicle"]["rear"]}}.dump()));
  for (const VehicleValueInfo& i : kVehicleValueInfo)
    if (a.values->has(i.value)) EXPECT_NEAR(valueOf(at_start, std::string(i.key)), (*a.values)[i.value], 1e-9) << i.key;
  // A stiffer rear spring moves the roll stiffness toward the rear.
  json rear = s["vehicle"]["rear"];
  rear["actuation"]["spring"]["rate"] = 400.0;
  const json stiffer = bodyOf(api.vehicle(json{{"front", s["vehicle"]["front"]}, {"rear", rear}}.dump()));
  EXPECT_LT(valueOf(stiffer, "roll_stiffness_distribution"), valueOf(at_start, "roll_stiffness_distribution") - 1.0);
  // Errors name the axle's field; an axle in the other slot is refused.
  rear["hardpoints"]["upper_outer"] = "up";
  const Refusal bad = refusal([&] { return api.vehicle(json{{"front", s["vehicle"]["front"]}, {"rear", rear}}.dump()); });
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(bad.field, "rear.hardpoints.upper_outer");
  json longer = s["vehicle"]["front"];
  longer["vehicle"]["wheelbase"] = 80.0;
  const Refusal wheelbase = refusal([&] { return api.vehicle(json{{"front", longer}, {"rear", s["vehicle"]["rear"]}}.dump()); });
  EXPECT_EQ(wheelbase.field, "front.vehicle.wheelbase");
  const Refusal swapped = refusal([&] { return api.vehicle(json{{"front", s["vehicle"]["rear"]}, {"rear", s["vehicle"]["rear"]}}.dump()); });
  EXPECT_EQ(swapped.field, "front.vehicle.axle");
}

TEST(ServeVehicle, AServerOfADesignHasNoCar) {
  const Api api = baselineApi();
  EXPECT_TRUE(bodyOf(api.session())["vehicle"].is_null());
  EXPECT_EQ(refusal([&] { return api.vehicle("{}"); }).status, 409);
}

}  // namespace
}  // namespace slasim
