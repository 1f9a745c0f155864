// Reports: the plots carry the data (curve points map back to the analysed values within a
// pixel), every plot has unit-labelled axes, and the HTML is well-formed and self-contained.
#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "slasim/io/targets_reader.hpp"
#include "slasim/report/design_plots.hpp"
#include "slasim/report/html_report.hpp"
#include "slasim/report/svg_plot.hpp"
#include "slasim/optimize.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using report::Axes;

struct Parsed {
  pugi::xml_document doc;
  bool ok = false;
  std::string error;
};

void parse(const std::string& text, Parsed& p) {
  const pugi::xml_parse_result r = p.doc.load_string(text.c_str(), pugi::parse_default | pugi::parse_doctype);
  p.ok = bool(r);
  p.error = r.description();
}

Axes axesOf(const pugi::xml_node& svg) {
  Axes a;
  a.x_min = svg.attribute("data-x-min").as_double();
  a.x_max = svg.attribute("data-x-max").as_double();
  a.y_min = svg.attribute("data-y-min").as_double();
  a.y_max = svg.attribute("data-y-max").as_double();
  a.left = svg.attribute("data-left").as_double();
  a.top = svg.attribute("data-top").as_double();
  a.width = svg.attribute("data-width").as_double();
  a.height = svg.attribute("data-height").as_double();
  return a;
}

// The (x, y) pixel points of a path "M x y L x y ...".
std::vector<std::pair<double, double>> pathPoints(const std::string& d) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(d);
  std::string command;
  double x, y;
  while (in >> command) {
    // "M12.3" or "L12.3": the number follows the letter directly.
    x = std::stod(command.substr(1));
    in >> y;
    out.emplace_back(x, y);
  }
  return out;
}

pugi::xml_node plotById(const pugi::xml_document& doc, const std::string& id) {
  return doc.find_node([&](const pugi::xml_node& n) { return std::string(n.name()) == "svg" && n.attribute("id").value() == id; });
}

void expectCurveMatches(const pugi::xml_document& doc, const std::string& id, const std::string& series, const Sweep& sweep, Metric m) {
  const pugi::xml_node svg = plotById(doc, id);
  ASSERT_TRUE(svg) << id;
  const Axes axes = axesOf(svg);
  const pugi::xml_node path = svg.find_node([&](const pugi::xml_node& n) {
    return std::string(n.name()) == "path" && n.attribute("data-series").value() == series;
  });
  ASSERT_TRUE(path) << id << " " << series;
  const auto points = pathPoints(path.attribute("d").value());
  ASSERT_EQ(points.size(), sweep.positions.size()) << id;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const SweepPosition& p = sweep.positions[k];
    EXPECT_NEAR(points[k].first, axes.px(p.at), 1.0) << id << " position " << k;
    EXPECT_NEAR(points[k].second, axes.py(p.metrics[m]), 1.0) << id << " position " << k;
  }
}

void expectCurveMatches(const pugi::xml_document& doc, const std::string& id, const std::string& series, const Analysis& a,
                        Metric m) {
  expectCurveMatches(doc, id, series, a.heave().sweep, m);
}

// Parses `html` into `p` (it must be well-formed) and checks it: no outside resources, every
// plot's axes labelled with their units. Call it through ASSERT_NO_FATAL_FAILURE.
void expectSelfContainedAndLabelled(const std::string& html, Parsed& p) {
  parse(html, p);
  ASSERT_TRUE(p.ok) << "not well-formed: " << p.error;
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  // No URL but the XML namespace names and internal references (url(#clip), #anchors).
  for (std::size_t at = html.find("http"); at != std::string::npos; at = html.find("http", at + 1)) {
    const std::string around = html.substr(at, 40);
    EXPECT_TRUE(around.rfind("http://www.w3.org/2000/svg", 0) == 0 || around.rfind("http://www.w3.org/1999/xhtml", 0) == 0) << around;
  }
  for (std::size_t at = html.find("url("); at != std::string::npos; at = html.find("url(", at + 1))
    EXPECT_EQ(html.compare(at, 5, "url(#"), 0);
  for (const char* attribute : {"src", "href", "xlink:href"})
    EXPECT_TRUE(p.doc.find_node([&](const pugi::xml_node& n) { return !n.attribute(attribute).empty(); }) == pugi::xml_node())
        << attribute;
  // Every plot: both axes labelled, with a unit in brackets.
  int plots = 0;
  for (const pugi::xpath_node& node : p.doc.select_nodes("//svg")) {
    const pugi::xml_node svg = node.node();
    ++plots;
    int labels = 0;
    for (const pugi::xml_node& t : svg.children("text")) {
      const std::string cls = t.attribute("class").value();
      if (cls.find("axis-label") == std::string::npos) continue;
      ++labels;
      const std::string text = t.child_value();
      EXPECT_NE(text.find('['), std::string::npos) << text;
      EXPECT_NE(text.find(']'), std::string::npos) << text;
    }
    EXPECT_EQ(labels, 2) << svg.attribute("id").value();
  }
  EXPECT_GT(plots, 0);
}

TEST(Report, AnalysisReportPlotsCarryTheData) {
  const Design d = test::example("fsae_baseline");
  const Analysis a = test::analyzeDesign(d);
  const std::string html = report::analysisReport(d, a);
  Parsed p;
  ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
  expectCurveMatches(p.doc, "plot-camber", "design", a, Metric::Camber);
  expectCurveMatches(p.doc, "plot-toe", "design", a, Metric::Toe);
  expectCurveMatches(p.doc, "plot-roll_center_height", "design", a, Metric::RollCenterHeight);
  expectCurveMatches(p.doc, "plot-mechanical_trail", "design", a, Metric::MechanicalTrail);
  for (const char* id : {"plot-front-view", "plot-oblique", "plot-caster", "plot-kingpin_inclination", "plot-scrub_radius",
                         "plot-cornering-roll-center", "plot-anti_dive"})
    EXPECT_TRUE(plotById(p.doc, id)) << id;
  EXPECT_NE(html.find(d.name), std::string::npos);
  EXPECT_NE(html.find("upper_front_inner"), std::string::npos);
  EXPECT_NE(html.find("5.336"), std::string::npos);  // caster, with its unit in the table
}

TEST(Report, CompareReportOverlaysBothDesigns) {
  const Design da = test::example("fsae_baseline"), db = test::example("fsae_improved");
  const Analysis a = test::analyzeDesign(da), b = test::analyzeDesign(db);
  const std::string html = report::compareReport(da, a, "base.json", db, b, "improved.json", compare(da, a, db, b));
  Parsed p;
  ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
  // A grey under B, each curve its own design's.
  expectCurveMatches(p.doc, "plot-camber", "A: base.json", a, Metric::Camber);
  expectCurveMatches(p.doc, "plot-camber", "B: improved.json", b, Metric::Camber);
  expectCurveMatches(p.doc, "plot-toe", "B: improved.json", b, Metric::Toe);
  for (const char* id : {"plot-front-view-a", "plot-front-view-b"}) EXPECT_TRUE(plotById(p.doc, id)) << id;
  EXPECT_NE(html.find("47 of 69 values differ"), std::string::npos);
  EXPECT_NE(html.find("-1.4688"), std::string::npos);  // the improved design's static camber
}

TEST(Report, SteerRollAndSpringPlotsCarryTheData) {
  const Design d = test::example("fsae_pushrod");
  const Analysis a = test::analyzeDesign(d);
  const std::string html = report::analysisReport(d, a);
  Parsed p;
  ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
  expectCurveMatches(p.doc, "plot-kinematic_roll_center_height", "design", a, Metric::KinematicRollCenterHeight);
  expectCurveMatches(p.doc, "plot-motion_ratio", "design", a, Metric::MotionRatio);
  expectCurveMatches(p.doc, "plot-wheel_rate", "design", a, Metric::WheelRate);
  expectCurveMatches(p.doc, "plot-steer-angles", "steer angle, left wheel", a.result(Motion::Steer)->sweep, Metric::SteerLeft);
  expectCurveMatches(p.doc, "plot-steer-angles", "steer angle, right wheel", a.result(Motion::Steer)->sweep, Metric::SteerRight);
  expectCurveMatches(p.doc, "plot-roll-camber-ground", "camber to the ground, left", a.result(Motion::Roll)->sweep, Metric::CamberGroundLeft);
  expectCurveMatches(p.doc, "plot-roll-bar_twist", "design", a.result(Motion::Roll)->sweep, Metric::BarTwist);
  for (const char* id : {"plot-linkage", "plot-top-view", "plot-rolled-axle", "plot-roll-center-path", "plot-steer-ackermann",
                         "plot-steer-camber-against-steer", "plot-steer-caster-against-steer", "plot-roll-toe"})
    EXPECT_TRUE(plotById(p.doc, id)) << id;
  EXPECT_NE(html.find("rod.inner"), std::string::npos);  // the actuation points in the hard-point table
  EXPECT_EQ(html.find(">spindle<"), std::string::npos);  // and no point the design does not give
}

TEST(Report, RearAndMillimetreReportsAreWellFormed) {
  for (const char* name : {"rear_inboard_drive", "fsae_baseline_iso_mm"}) {
    const Design d = test::example(name);
    const Analysis a = test::analyzeDesign(d);
    const std::string html = report::analysisReport(d, a);
    Parsed p;
    ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
    if (d.units == Units::Millimetre) {
      EXPECT_NE(html.find("camber [deg]"), std::string::npos);
      // A millimetre gain keeps three significant digits: -0.04807 deg/mm is -0.0481, not -0.048.
      ASSERT_NEAR(a.heave().gains[Metric::Camber], -0.04807, 5e-6);
      EXPECT_NE(html.find("camber gain</td><td>-0.0481<"), std::string::npos);
    }
    if (d.vehicle.axle == Axle::Rear) {
      EXPECT_NE(html.find("id=\"plot-anti_squat\""), std::string::npos);
    }
  }
}

TEST(Report, OptimizeReportOverlaysStartAndResultWithTargetBands) {
  const Design d = test::example("fsae_baseline");
  const Problem problem = io::readProblem(d, std::string(SLASIM_SOURCE_DIR) + "/targets/fsae_improved.json");
  const OptimizeResult r = optimize(problem, {});
  const Design out = problem.designAt(r.x);
  const Analysis start = test::analyzeDesign(d), end = test::analyzeDesign(out);
  const std::string html = report::optimizeReport(problem, r, start, end);
  Parsed p;
  ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
  expectCurveMatches(p.doc, "plot-camber", "start", start, Metric::Camber);
  expectCurveMatches(p.doc, "plot-camber", "result", end, Metric::Camber);
  expectCurveMatches(p.doc, "plot-toe", "result", end, Metric::Toe);
  const pugi::xml_node camber = plotById(p.doc, "plot-camber");
  EXPECT_TRUE(camber.find_node([](const pugi::xml_node& n) { return std::string(n.attribute("class").value()) == "band"; }));
  EXPECT_TRUE(plotById(p.doc, "plot-front-view-start") && plotById(p.doc, "plot-front-view-result"));
  EXPECT_NE(html.find("tie_rod_inner.y"), std::string::npos);  // the movement table
}

TEST(Report, SensitivityBarsCarryTheJacobian) {
  const Design d = test::example("fsae_baseline");
  const std::optional<Sensitivity> s = sensitivity(d, defaultStatistics(d.vehicle));
  ASSERT_TRUE(s);
  const std::string html = report::sensitivityReport(d, *s);
  Parsed p;
  ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
  const pugi::xml_node svg = plotById(p.doc, "bars-camber.gain");
  ASSERT_TRUE(svg);
  double largest = 0.0;
  for (double v : s->jacobian[1]) largest = std::max(largest, std::abs(v));
  const pugi::xml_node bar = svg.find_child_by_attribute("rect", "class", "bar");
  EXPECT_NEAR(std::abs(bar.attribute("data-value").as_double()), largest, 1e-12);
  // Static camber depends on the wheel's two points only: the round-off derivatives on the
  // other 28 coordinates are exact zeros, and no bar.
  const pugi::xml_node camber = plotById(p.doc, "bars-camber.static");
  ASSERT_TRUE(camber);
  int bars = 0;
  for (const pugi::xml_node& r : camber.children("rect")) bars += std::string(r.attribute("class").value()) == "bar";
  EXPECT_EQ(bars, 2);
  int zeros = 0;
  for (double v : s->jacobian[0]) zeros += v == 0.0;
  EXPECT_EQ(zeros, 28);
}

TEST(SvgPlot, TickLabelsShowTheStepsDecimals) {
  report::BarChart c;
  c.id = "c";
  c.title = "t";
  c.labels = {"a", "b"};
  c.values = {-6.0, 6.0};  // ticks every 2.5
  const std::string svg = report::renderSvg(c);
  EXPECT_CONTAINS(svg, ">2.5</text>");
  EXPECT_CONTAINS(svg, ">-2.5</text>");
  c.values = {-0.06, 0.06};  // every 0.025
  EXPECT_CONTAINS(report::renderSvg(c), ">0.025</text>");
}

TEST(SvgPlot, LongTitlesShrinkToFit) {
  report::BarChart c;
  c.id = "c";
  c.labels = {"a"};
  c.values = {1.0};
  c.title = "short";
  EXPECT_CONTAINS(report::renderSvg(c), "font-size=\"14.0\" font-weight=\"bold\">short<");
  c.title = std::string(80, 'x');  // a long statistic name, value and unit
  const std::string svg = report::renderSvg(c);
  const std::size_t at = svg.find("class=\"title\"");
  ASSERT_NE(at, std::string::npos);
  const double size = std::stod(svg.substr(svg.find("font-size=\"", at) + 11));
  EXPECT_LT(size, 14.0);
  EXPECT_LE(80 * 0.64 * size, c.width - 16.0 + 1e-9);
}

TEST(Report, ToleranceHistogramsAreWellFormed) {
  const Design d = test::example("fsae_baseline");
  ToleranceSpec spec;
  spec.tolerance.fill(0.01);
  spec.samples = 500;
  const std::vector<StatisticRef> stats = defaultStatistics(d.vehicle);
  const ToleranceResult r = toleranceStudy(d, stats, spec);
  const std::string html = report::toleranceReport(d, stats, spec, 0.01, r);
  Parsed p;
  ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
  EXPECT_NE(html.find("hist-camber.gain"), std::string::npos);
}

TEST(SvgPlot, NiceTicksAreRound) {
  const std::vector<double> t = report::niceTicks(-2.1, 2.1, 6);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), -2.0);
  EXPECT_DOUBLE_EQ(t.back(), 2.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 1.0);
  EXPECT_EQ(report::xmlEscape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}

// The band rectangles of a rendered plot along one axis, in pixels: (top, bottom) along "y",
// (left, right) along "x".
std::vector<std::pair<double, double>> bandSpans(const pugi::xml_node& svg, const std::string& along = "y") {
  const char* size = along == "y" ? "height" : "width";
  std::vector<std::pair<double, double>> out;
  for (const pugi::xpath_node& node : svg.select_nodes(".//rect[@class='band']")) {
    const pugi::xml_node r = node.node();
    out.emplace_back(r.attribute(along.c_str()).as_double(), r.attribute(along.c_str()).as_double() + r.attribute(size).as_double());
  }
  return out;
}

bool hasNonFinite(const std::string& svg) {
  return svg.find("nan") != std::string::npos || svg.find("inf") != std::string::npos;
}

// A plot rendered, checked for non-finite numbers and parsed into `p`: its <svg> element.
pugi::xml_node renderedSvg(const report::Plot& plot, Parsed& p) {
  const std::string svg = report::renderSvg(plot);
  EXPECT_FALSE(hasNonFinite(svg)) << svg;
  parse(svg, p);
  return p.doc.child("svg");
}

TEST(SvgPlot, OneSidedBandsRunToThePlotsEdge) {
  report::Plot plot;
  plot.id = "p";
  plot.series.push_back({"curve", {{-1.0, -0.5}, {0.0, 0.0}, {1.0, 0.5}}});
  plot.bands.push_back({0.25, std::numeric_limits<double>::quiet_NaN(), "at least 0.25"});
  plot.bands.push_back({std::numeric_limits<double>::quiet_NaN(), -0.25, "at most -0.25"});
  Parsed p;
  const pugi::xml_node root = renderedSvg(plot, p);
  ASSERT_TRUE(p.ok) << p.error;
  const Axes a = axesOf(root);
  const auto bands = bandSpans(root);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_NEAR(bands[0].first, a.top, 0.01);  // >= 0.25: from the top edge down to 0.25
  EXPECT_NEAR(bands[0].second, a.py(0.25), 0.01);
  EXPECT_NEAR(bands[1].first, a.py(-0.25), 0.01);  // <= -0.25: from -0.25 down to the bottom edge
  EXPECT_NEAR(bands[1].second, a.top + a.height, 0.01);
  // The axes are the curve's, not stretched by a missing edge.
  EXPECT_LT(a.y_max, 1.0);
  EXPECT_GT(a.y_min, -1.0);
}

TEST(SvgPlot, AxesEndOnAQuarterTickStepAndStayWhenACurveMovesALittle) {
  // A curve from -2.2 to 2.2 in x and 0 to 1.3 in y: padded 5 % and 8 % ([-2.42, 2.42] and
  // [-0.104, 1.404]), then out to a quarter of the tick step (1 in x, 0.5 in y): [-2.5, 2.5] and
  // [-0.125, 1.5].
  report::Plot plot;
  plot.id = "p";
  plot.series.push_back({"curve", {{-2.2, 0.0}, {0.0, 0.9}, {2.2, 1.3}}});
  const report::Axes a = report::axesOf(plot);
  EXPECT_DOUBLE_EQ(a.x_min, -2.5);
  EXPECT_DOUBLE_EQ(a.x_max, 2.5);
  EXPECT_DOUBLE_EQ(a.y_min, -0.125);
  EXPECT_DOUBLE_EQ(a.y_max, 1.5);
  // The same curve a thousandth higher: the axes, and every line of the SVG but the curve's, as
  // they were.
  report::Plot moved = plot;
  for (auto& point : moved.series[0].points) point.second += 1e-3;
  const report::Axes b = report::axesOf(moved);
  EXPECT_EQ(b.y_min, a.y_min);
  EXPECT_EQ(b.y_max, a.y_max);
  std::istringstream before(report::renderSvg(plot)), after(report::renderSvg(moved));
  int changed = 0, lines = 0;
  for (std::string x, y; std::getline(before, x) && std::getline(after, y); ++lines) changed += x != y;
  EXPECT_GT(lines, 20);
  EXPECT_EQ(changed, 1);
}

TEST(SvgPlot, AxesStayFiniteWhateverTheBandsAndPoints) {
  // A max of 1e308 once gave data-y-min="-inf" and "-nan" points.
  report::Plot plot;
  plot.id = "p";
  plot.series.push_back({"curve", {{-1.0, -0.5}, {0.0, 1e308}, {1.0, 0.5}, {2.0, -std::numeric_limits<double>::infinity()}}});
  plot.bands.push_back({-1e308, 1e308, "huge"});
  plot.bands.push_back({-std::numeric_limits<double>::max(), 0.0, "huge below"});
  Parsed p;
  const pugi::xml_node root = renderedSvg(plot, p);
  ASSERT_TRUE(p.ok) << p.error;
  const Axes a = axesOf(root);
  for (double v : {a.x_min, a.x_max, a.y_min, a.y_max}) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LT(a.y_max, 1.0);  // the curve's finite points set the range
  for (const auto& [top, bottom] : bandSpans(root)) {
    EXPECT_GE(top, a.top - 0.01);
    EXPECT_LE(bottom, a.top + a.height + 0.01);
  }
  const pugi::xml_node path = root.find_node([](const pugi::xml_node& n) { return std::string(n.name()) == "path"; });
  EXPECT_EQ(pathPoints(path.attribute("d").value()).size(), 2u);  // the points beyond the axes are left out
}

TEST(Report, MinOrMaxOnlyTargetsDrawFiniteBands) {
  // The shipped pair: spring travel at most 2 in and at least -2 in, one-sided bands.
  const Design d = test::example("fsae_pushrod");
  const Problem problem = io::readProblem(d, std::string(SLASIM_SOURCE_DIR) + "/targets/fsae_motion_ratio.json");
  const Analysis a = test::analyzeDesign(d);
  const std::vector<report::Plot> plots = report::designPlots(d, {{"design", &a, "#1f77b4"}}, problem.targets);
  bool found = false;
  for (const report::Plot& plot : plots) {
    const std::string svg = report::renderSvg(plot);
    EXPECT_FALSE(hasNonFinite(svg)) << plot.id;
    if (plot.id != "plot-spring_travel") continue;
    found = true;
    Parsed p;
    parse(svg, p);
    ASSERT_TRUE(p.ok) << p.error;
    const pugi::xml_node root = p.doc.child("svg");
    const Axes axes = axesOf(root);
    const auto bands = bandSpans(root);
    ASSERT_EQ(bands.size(), 2u);
    EXPECT_NEAR(bands[0].first, axes.py(2.0), 0.01);  // max 2: from 2 to the bottom edge
    EXPECT_NEAR(bands[0].second, axes.top + axes.height, 0.01);
    EXPECT_NEAR(bands[1].first, axes.top, 0.01);  // min -2: from the top edge to -2
    EXPECT_NEAR(bands[1].second, axes.py(-2.0), 0.01);
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace slasim

namespace slasim {
namespace {

TEST(Report, AWindowedTargetsBandCoversItsWindowOnly) {
  // Bump steer at most 0.05 deg over [-1, 1] in of the baseline's +-2 in: the band spans the
  // window, 2 of the axis's 4.4 in (the travel and 5 % padding each side), not the whole travel.
  const Design d = test::example("fsae_baseline");
  const Analysis a = test::analyzeDesign(d);
  Target windowed;
  windowed.metric = Metric::Toe;
  windowed.statistic = Statistic::MaxAbsChange;
  windowed.max = 0.05;
  windowed.window = Window{-1.0, 1.0};
  Target whole = windowed;
  whole.window.reset();
  const report::Plot plot = report::metricPlot({{"design", &a, "#1f77b4"}}, Motion::Heave, Metric::Toe, d.units, {windowed, whole});
  Parsed p;
  parse(report::renderSvg(plot), p);
  ASSERT_TRUE(p.ok) << p.error;
  const pugi::xml_node root = p.doc.child("svg");
  const Axes axes = axesOf(root);
  const auto x = bandSpans(root, "x");
  const auto y = bandSpans(root);
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0].first, axes.left + axes.width * (-1.0 - axes.x_min) / (axes.x_max - axes.x_min), 0.01);
  EXPECT_NEAR(x[0].second, axes.left + axes.width * (1.0 - axes.x_min) / (axes.x_max - axes.x_min), 0.01);
  EXPECT_NEAR(x[0].second - x[0].first, axes.px(1.0) - axes.px(-1.0), 0.01);
  EXPECT_NEAR(x[1].first, axes.left, 0.01);  // no window: the whole travel
  EXPECT_NEAR(x[1].second, axes.left + axes.width, 0.01);
  // Both about the static toe (0): 0.05 deg either way.
  for (const auto& [top, bottom] : y) {
    EXPECT_NEAR(top, axes.py(0.05), 0.01);
    EXPECT_NEAR(bottom, axes.py(-0.05), 0.01);
  }
}

TEST(Report, TheFrontViewDrawsHalfTheTravelExactly) {
  // The baseline's 25 steps of 0.08 in have no position at 1 in; the front view's half jounce and
  // half rebound are solved there, the ends are the sweep's.
  const Design d = test::example("fsae_baseline");
  const Analysis a = test::analyzeDesign(d);
  Parsed p;
  parse(report::renderSvg(report::frontViewPlot(d, a, "front", "front")), p);
  ASSERT_TRUE(p.ok) << p.error;
  const pugi::xml_node root = p.doc.child("svg");
  const Axes axes = axesOf(root);
  const std::vector<std::pair<std::string, double>> expected = {
      {"ride height", 0.0}, {"half jounce, +1.00 in", 1.0}, {"full jounce, +2.00 in", 2.0},
      {"half rebound, -1.00 in", -1.0}, {"full rebound, -2.00 in", -2.0}};
  for (const auto& [label, travel] : expected) {
    const pugi::xml_node path = root.find_node([&](const pugi::xml_node& n) {
      return std::string(n.name()) == "path" && n.attribute("data-series").value() == label;
    });
    ASSERT_TRUE(path) << label;
    // The fifth segment is the wheel's vertical diameter from its contact point, whose height
    // above the ride-height ground is the travel.
    const auto points = pathPoints(path.attribute("d").value());
    ASSERT_GE(points.size(), 10u) << label;
    const double height = axes.y_min + (axes.top + axes.height - points[8].second) / axes.height * (axes.y_max - axes.y_min);
    EXPECT_NEAR(height, travel, 2e-3) << label;
  }
}

TEST(Report, GreyDashedIsTheReferenceDesignOnly) {
  // The compare report says A is grey and dashed: no view of B (oblique, top, linkage) uses it.
  const Design da = test::example("fsae_baseline"), db = test::example("fsae_pushrod");
  const Analysis a = test::analyzeDesign(da), b = test::analyzeDesign(db);
  Parsed p;
  parse(report::compareReport(da, a, "base.json", db, b, "pushrod.json", compare(da, a, db, b)), p);
  ASSERT_TRUE(p.ok) << p.error;
  int grey = 0;
  for (const pugi::xpath_node& node : p.doc.select_nodes("//path[@class='series']")) {
    const pugi::xml_node path = node.node();
    const std::string stroke = path.attribute("stroke").value();
    const bool is_grey = stroke == "#8a8a8a" || stroke == "#9a9a9a";
    if (!is_grey || path.attribute("stroke-dasharray").empty()) continue;
    ++grey;
    EXPECT_EQ(std::string(path.attribute("data-series").value()).rfind("A: ", 0), 0u)
        << path.parent().parent().attribute("id").value() << ": " << path.attribute("data-series").value();
  }
  EXPECT_GT(grey, 10);
  // The oblique view draws B at ride height and in full jounce.
  const pugi::xml_node oblique = plotById(p.doc, "plot-oblique");
  ASSERT_TRUE(oblique);
  EXPECT_TRUE(oblique.select_node(".//path[@data-series='full jounce, +2.00 in']"));
  EXPECT_TRUE(oblique.select_node(".//path[@data-series='ride height'][@stroke='#1f77b4']"));
}

TEST(Report, TheParetoTableFitsThePageAndBsTargetIsDrawn) {
  // 15 coordinates and 12 points: tables of at most ten points, one row per coordinate, so no
  // table grows with the coordinates; B's target (roll camber -0.6 +- 0.05) is a band.
  const Design d = test::example("fsae_baseline");
  Problem problem = io::readProblem(d, std::string(SLASIM_SOURCE_DIR) + "/targets/fsae_tradeoff.json");
  std::vector<Variable> coordinates = allCoordinates(d);
  coordinates.resize(15);
  problem.variables = coordinates;
  ParetoFront front;
  front.a = 1;  // camber.gain
  front.b = 5;  // roll.camber_ground_left.gain
  const std::vector<double> x0 = problem.start();
  for (int k = 0; k < 12; ++k) {
    ParetoPoint pt;
    pt.a = -2.4 + 0.2 * k;
    pt.b = 0.06 - 0.09 * k;
    pt.met = k % 4 != 0;
    pt.x = x0;
    pt.x[k] += 0.125;
    front.points.push_back(pt);
  }
  front.a_min = front.points.front().a;
  front.a_max = front.points.back().a;
  const std::string html = report::paretoReport(problem, front);
  Parsed p;
  ASSERT_NO_FATAL_FAILURE(expectSelfContainedAndLabelled(html, p));
  const pugi::xpath_node_set tables = p.doc.select_nodes("//table[@class='pareto']");
  ASSERT_EQ(tables.size(), 2u);
  std::size_t columns = 0;
  for (const pugi::xpath_node& t : tables) {
    const pugi::xpath_node_set rows = t.node().select_nodes("tr");
    EXPECT_EQ(rows.size(), 1u + 3u + 15u);  // points; A, B, others met; each coordinate
    const std::size_t n = rows.first().node().select_nodes("th").size();
    EXPECT_LE(n, 11u);
    columns += n - 1;
  }
  EXPECT_EQ(columns, 12u);
  // Point 11 (the second table's first column) moved coordinate 10 by 0.125 in.
  const pugi::xml_node second = tables[1].node();
  EXPECT_EQ(coordinates[10].label, "lower_front_inner.y");
  const pugi::xml_node row = second.select_node("tr[td[1]='lower_front_inner.y [in]']").node();
  ASSERT_TRUE(row);
  EXPECT_NEAR(row.select_node("td[2]").node().text().as_double(), d.hardpoints[HardPoint::LowerFrontInner].y + 0.125, 1e-9);
  EXPECT_NEAR(row.select_node("td[3]").node().text().as_double(), d.hardpoints[HardPoint::LowerFrontInner].y, 1e-9);
  EXPECT_NEAR(second.select_node("tr[td[1]='A: camber.gain [deg/in]']/td[2]").node().text().as_double(), -0.4, 1e-9);
  // B's band: -0.6 +- 0.05 deg/deg.
  const pugi::xml_node plot = plotById(p.doc, "plot-pareto");
  ASSERT_TRUE(plot);
  const Axes axes = axesOf(plot);
  const auto bands = bandSpans(plot);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_NEAR(bands[0].first, axes.py(-0.55), 0.01);
  EXPECT_NEAR(bands[0].second, axes.py(-0.65), 0.01);
  EXPECT_NE(html.find("B's target roll.camber_ground_left.gain -0.6 ± 0.05"), std::string::npos);
}

}  // namespace
}  // namespace slasim
