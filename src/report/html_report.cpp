#include "slasim/report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "slasim/io/loads_writer.hpp"
#include "slasim/io/number_text.hpp"
#include "slasim/loads_analysis.hpp"
#include "slasim/report/design_plots.hpp"
#include "slasim/report/svg_plot.hpp"
#include "slasim/vehicle_analysis.hpp"

namespace slasim::report {

namespace {

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #222; margin: 24px auto; max-width: 1180px; padding: 0 16px; }
h1 { font-size: 22px; margin-bottom: 4px; }
h2 { font-size: 17px; border-bottom: 1px solid #ccc; padding-bottom: 3px; margin-top: 28px; }
p.meta { color: #555; margin-top: 0; font-size: 13px; }
table { border-collapse: collapse; font-size: 13px; margin: 8px 0; }
th, td { border: 1px solid #d0d0d0; padding: 3px 8px; text-align: right; }
th { background: #f2f2f2; }
td.name, th.name { text-align: left; }
td.yes { color: #1a7f37; font-weight: bold; }
td.no { color: #b42318; font-weight: bold; }
tr.differs td { font-weight: bold; }
.columns { display: flex; flex-wrap: wrap; gap: 24px; }
.grid { display: flex; flex-wrap: wrap; gap: 12px; }
figure { margin: 0; border: 1px solid #e4e4e4; }
figure svg { display: block; max-width: 100%; height: auto; }
footer { margin-top: 32px; color: #555; font-size: 12px; }
@media print { body { margin: 0; max-width: none; } figure, table { break-inside: avoid; } h2 { break-after: avoid; } }
)";

std::string esc(const std::string& s) { return xmlEscape(s); }

std::string num(double v, int decimals = 3) { return io::fixedText(v, decimals); }

std::string page(const std::string& title, const std::string& meta, const std::string& body) {
  return "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n<title>" +
         esc(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<header><h1>" + esc(title) +
         "</h1><p class=\"meta\">" + esc(meta) + "</p></header>\n" + body +
         "<footer>slasim 0.1.0: exact short-long-arm kinematics. Angles in degrees with ISO 8855 signs (toe-in "
         "positive; negative camber: top of the wheel toward the centreline); wheel travel is the contact point's vertical "
         "displacement from ride height, positive in jounce.</footer>\n</body>\n</html>\n";
}

std::string figures(const std::vector<std::string>& svgs) {
  std::string out = "<div class=\"grid\">\n";
  for (const std::string& s : svgs) out += "<figure>\n" + s + "</figure>\n";
  return out + "</div>\n";
}

std::string frameNote(const Design& d) {
  return fmt::format("frame {} ({}), lengths in {}", name(d.frame),
                     d.frame == Frame::Slasim ? "X left, Y up, Z forward" : "X forward, Y left, Z up", name(d.units));
}

std::string hardPointTable(const Design& d) {
  // Columns are the file frame's axes; say what each one is.
  const bool slasim = d.frame == Frame::Slasim;
  std::string t = fmt::format("<table class=\"hardpoints\"><tr><th class=\"name\">hard point</th><th>x, {} [{}]</th>"
                              "<th>y, {} [{}]</th><th>z, {} [{}]</th></tr>\n",
                              slasim ? "left" : "forward", name(d.units), slasim ? "up" : "left", name(d.units),
                              slasim ? "forward" : "up", name(d.units));
  for (int i = 0; i < kHardPointCount; ++i) {
    const HardPoint hp = static_cast<HardPoint>(i);
    const bool derived = hp == HardPoint::ContactPatch && !d.points.has(hp);
    if (!d.points.has(hp) && !derived) continue;
    const Vec3<double> core = d.hardpoints.points[i];
    const Vec3<double> p = fromSlasim(d.frame, d.side == Side::Right ? mirrored(core) : core);
    t += fmt::format("<tr><td class=\"name\">{}{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", kHardPointNames[i],
                     derived ? " (derived)" : "", num(p.x), num(p.y), num(p.z));
  }
  return t + "</table>\n";
}

std::string staticTable(const Design& d, const Analysis& a) {
  std::string t = "<table class=\"static\"><tr><th class=\"name\">at ride height</th><th>value</th><th class=\"name\">unit</th></tr>\n";
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric m = static_cast<Metric>(i);
    if (!applies(m, Motion::Heave, d) || m == Metric::TrackChange || m == Metric::WheelbaseChange) continue;
    const bool has = a.ride().has(m);
    t += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td><td class=\"name\">{}</td></tr>\n", esc(std::string(info(m).label)),
                     has ? num(a.ride()[m], tableDecimals(info(m).quantity)) : "n/a",
                     esc(unitName(info(m).quantity, d.units)));
  }
  return t + "</table>\n";
}

// The exact gains, ranges and the axle's coefficients (roll, steering, springs).
std::string gainTable(const Design& d, const Analysis& a) {
  std::string t = "<table class=\"gains\"><tr><th class=\"name\">summary</th><th>value</th><th class=\"name\">unit</th></tr>\n";
  auto row = [&](const std::string& label, const std::optional<double>& v, const std::string& unit) {
    t += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td><td class=\"name\">{}</td></tr>\n", esc(label), v ? num(*v) : "n/a",
                     esc(unit));
  };
  for (const SummaryItem& i : summaryItems(d, a)) {
    // Every gain is in the JSON; the table keeps those a designer reads.
    const Metric m = i.metric;
    if (i.summary == Summary::Gain && (m == Metric::TrackChange || m == Metric::WheelbaseChange || m == Metric::SpindleLength ||
                                       m == Metric::FvsaLength || m == Metric::SpringLength))
      continue;
    const auto customary = i.quantity ? customaryUnit(*i.quantity, d.units) : std::nullopt;
    row(i.label, i.value, customary && i.value ? fmt::format("{} ({} {})", i.unit, num(*i.value * customary->factor), customary->name) : i.unit);
  }
  const std::string rch_unit = unitName(info(Metric::RollCenterHeight).quantity, d.units);
  row("roll-centre height, lowest", a.statistic(Metric::RollCenterHeight, Statistic::Min), rch_unit);
  row("roll-centre height, highest", a.statistic(Metric::RollCenterHeight, Statistic::Max), rch_unit);
  return t + "</table>\n";
}

std::string vehicleNote(const Design& d) {
  return fmt::format("{} axle; brakes {}, drive {}; wheelbase {:g} {}, CG height {:g} {}, front brake bias {:g} %; travel ±{:g} {} in "
                     "{} positions",
                     name(d.vehicle.axle), name(d.vehicle.brakes), name(d.vehicle.drive), d.vehicle.wheelbase, name(d.units),
                     d.vehicle.cg_height, name(d.units), d.vehicle.brake_bias_front, 0.5 * d.analysis.travel, name(d.units),
                     2 * d.analysis.steps + 1);
}

std::vector<std::string> rendered(const std::vector<Plot>& plots) {
  std::vector<std::string> out;
  for (const Plot& p : plots) out.push_back(renderSvg(p));
  return out;
}

}  // namespace

std::string analysisReport(const Design& d, const Analysis& a) {
  std::string body = "<p class=\"meta\">" + esc(vehicleNote(d)) + "</p>\n<div class=\"columns\">\n<section><h2>Static values</h2>\n" +
                     staticTable(d, a) + "</section>\n<section><h2>Gains and ranges</h2>\n" + gainTable(d, a) +
                     "</section>\n<section><h2>Hard points (input)</h2>\n" + hardPointTable(d) + "</section>\n</div>\n";
  body += "<section><h2>Plots</h2>\n" + figures(rendered(designPlots(d, {{"design", &a, "#1f77b4", false}}))) + "</section>\n";
  return page(d.name, "slasim analyze report; " + frameNote(d), body);
}

std::string optimizeReport(const Problem& p, const OptimizeResult& r, const Analysis& start, const Analysis& end) {
  const Design& d = p.design;
  std::string t = "<table class=\"targets\"><tr><th class=\"name\">target</th><th>desired</th><th>start</th><th>result</th>"
                  "<th class=\"name\">unit</th><th>met</th></tr>\n";
  for (std::size_t j = 0; j < p.targets.size(); ++j) {
    const Target& g = p.targets[j];
    t += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"name\">{}</td><td class=\"{}\">{}</td></tr>\n",
                     esc(g.label()), esc(g.desired()), num(r.start_statistics[j], 4), num(r.result_statistics[j], 4),
                     g.ref().unit(d.units), r.met[j] ? "yes" : "no",
                     r.met[j]                                   ? "yes"
                     : r.robust[j] && g.met(r.result_statistics[j]) ? "no (at its quantile: see the robust table)"
                                                                     : fmt::format("no (short by {:.4g})", g.shortfall(r.result_statistics[j])));
  }
  t += "</table>\n";
  std::string m = fmt::format("<table class=\"movement\"><tr><th class=\"name\">coordinate</th><th>start [{0}]</th><th>result [{0}]</th>"
                              "<th>change [{0}]</th><th>of its range</th></tr>\n",
                              name(d.units));
  const std::vector<double> x0 = p.start();
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const double from = inFileFrame(d, p.variables[i], x0[i]), to = inFileFrame(d, p.variables[i], r.x[i]);
    m += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td><td>{}</td><td>{:+.3f}</td><td>{:.1f} %</td></tr>\n", esc(p.variables[i].label),
                     num(from), num(to), to - from, 100.0 * (to - from) / p.variables[i].halfRange());
  }
  m += fmt::format("</table>\n<p>Movement: {:.3f} {} (L2 norm of every moved point's change); {:.3f} relative to the allowed ranges. {} evaluations, "
                   "{:.2f} s.</p>\n",
                   r.movement_length, name(d.units), r.movement, r.evaluations, r.seconds);
  std::string stages = "<table class=\"stages\"><tr><th class=\"name\">stage</th><th>merit at start</th><th>merit at end</th>"
                       "<th>evaluations</th><th>time [s]</th><th class=\"name\">why it stopped</th></tr>\n";
  for (const StageSummary& st : r.stages)
    stages += fmt::format("<tr><td class=\"name\">{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{}</td><td>{:.3f}</td><td class=\"name\">{}: {}</td></tr>\n",
                          esc(st.stage), st.merit_start, st.merit_end, st.evaluations, st.seconds, esc(st.termination), esc(st.message));
  stages += "</table>\n";
  std::string extra;
  bool any_robust = false;
  for (const auto& c : r.robust) any_robust = any_robust || c.has_value();
  if (any_robust) {
    extra += "<section><h2>Robust targets: the quantile over the build spread</h2>\n<table class=\"robust\"><tr><th class=\"name\">target</th>"
             "<th>tolerance</th><th>quantile</th><th>linear estimate</th><th>Monte Carlo</th><th>± s.e.</th><th>samples</th><th class=\"name\">unit</th><th>met</th></tr>\n";
    for (std::size_t j = 0; j < p.targets.size(); ++j) {
      if (!r.robust[j]) continue;
      const RobustCheck& c = *r.robust[j];
      const RobustSpec& rs = *p.targets[j].robust;
      extra += fmt::format("<tr><td class=\"name\">{}</td><td>±{:g} {} {}</td><td>{:g}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"name\">{}</td>"
                           "<td class=\"{}\">{}</td></tr>\n",
                           esc(p.targets[j].label()), rs.tolerance, name(d.units), rs.distribution == Distribution::Uniform ? "uniform" : "normal",
                           rs.quantile, num(c.linear, 4), num(c.monte_carlo, 4), num(c.standard_error, 4), c.samples - c.failed,
                           esc(p.targets[j].ref().unit(d.units)), c.met ? "yes" : "no", c.met ? "yes" : "no");
    }
    extra += "</table>\n</section>\n";
  }
  if (!p.constraints.empty()) {
    extra += "<section><h2>Packaging constraints (margin: positive = inside)</h2>\n<table class=\"constraints\"><tr><th class=\"name\">constraint</th>"
             "<th>start margin</th><th>result margin</th><th class=\"name\">unit</th><th>met</th></tr>\n";
    for (std::size_t i = 0; i < p.constraints.size(); ++i) {
      const Constraint& k = p.constraints[i];
      extra += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td><td>{}</td><td class=\"name\">{}</td><td class=\"{}\">{}</td></tr>\n",
                           esc(k.label()), num(r.start_margins[i], 4), num(r.result_margins[i], 4), k.isAngle() ? "deg" : std::string(name(d.units)),
                           r.constraint_met[i] ? "yes" : "no", r.constraint_met[i] ? "yes" : "no");
    }
    extra += "</table>\n</section>\n";
  }
  std::string body = "<p class=\"meta\">" + esc(vehicleNote(d)) + "</p>\n<section><h2>Targets (judged by re-analysis of the result)</h2>\n" + t +
                     "</section>\n" + extra + "<section><h2>Movement of the hard points</h2>\n" + m + "</section>\n<section><h2>The search</h2>\n" +
                     stages + "</section>\n";
  const Design result = p.designAt(r.x);
  body += "<section><h2>Front view: start and result</h2>\n" +
          figures({renderSvg(frontViewPlot(d, start, "start design, front view", "plot-front-view-start")),
                   renderSvg(frontViewPlot(result, end, "result design, front view", "plot-front-view-result"))}) +
          "</section>\n";
  std::vector<Plot> plots = designPlots(result, {{"start", &start, "#8a8a8a", true}, {"result", &end, "#1f77b4", false}}, p.targets);
  plots.erase(plots.begin());  // the front view is above, side by side
  body += "<section><h2>Curves: start (grey, dashed) and result, with the target bands; the views are of the result</h2>\n" + figures(rendered(plots)) + "</section>\n";
  body += "<section><h2>Result hard points</h2>\n" + hardPointTable(result) + "</section>\n";
  return page(d.name + ": optimized", "slasim optimize report; " + frameNote(d), body);
}

std::string compareReport(const Design& da, const Analysis& a, const std::string& a_label, const Design& db, const Analysis& b,
                          const std::string& b_label, const Comparison& c) {
  auto table = [&](ComparisonSection section, const std::string& first_column) {
    std::string t = fmt::format("<table class=\"comparison\"><tr><th class=\"name\">{}</th><th>A</th><th>B</th><th>B − A</th>"
                                "<th class=\"name\">unit</th></tr>\n",
                                esc(first_column));
    for (const ComparisonRow& r : c.rows) {
      if (r.section != section) continue;
      const int decimals = r.unit == "%" ? 2 : 4;
      const std::optional<double> diff = r.difference();
      t += fmt::format("<tr{}><td class=\"name\">{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"name\">{}</td></tr>\n",
                       r.differs() ? " class=\"differs\"" : "", esc(r.label), r.a ? num(*r.a, decimals) : "n/a",
                       r.b ? num(*r.b, decimals) : "n/a", diff ? num(*diff, decimals) : "n/a", esc(r.unit));
    }
    return t + "</table>\n";
  };
  const std::size_t differing = c.differing();
  std::string body = fmt::format("<p class=\"meta\">A: {} ({})<br/>B: {} ({})</p>\n<p>{}</p>\n", esc(a_label), esc(da.name),
                                 esc(b_label), esc(db.name),
                                 differing == 0 ? "No differences: every hard point, static value and summary number is equal."
                                                : fmt::format("{} of {} values differ (bold).", differing, c.rows.size()));
  body += "<div class=\"columns\">\n<section><h2>Static values at ride height</h2>\n" + table(ComparisonSection::Static, "at ride height") +
          "</section>\n<section><h2>Gains and coefficients</h2>\n" + table(ComparisonSection::Summary, "summary") +
          "</section>\n<section><h2>Hard points (on A's axes and side)</h2>\n" + table(ComparisonSection::HardPoint, "coordinate") +
          "</section>\n</div>\n";
  body += "<section><h2>Front views</h2>\n" +
          figures({renderSvg(frontViewPlot(da, a, "A: " + a_label + ", front view", "plot-front-view-a")),
                   renderSvg(frontViewPlot(db, b, "B: " + b_label + ", front view", "plot-front-view-b"))}) +
          "</section>\n";
  std::vector<Plot> plots = designPlots(db, {{"A: " + a_label, &a, "#8a8a8a", true}, {"B: " + b_label, &b, "#1f77b4", false}});
  plots.erase(plots.begin());  // the front views are above, side by side
  body += "<section><h2>Curves: A (grey, dashed) and B; the views are of B</h2>\n" + figures(rendered(plots)) + "</section>\n";
  return page("Comparison: " + a_label + " and " + b_label, "slasim compare report; " + frameNote(da), body);
}

std::string paretoReport(const Problem& p, const ParetoFront& f) {
  const Design& d = p.design;
  const Target& a = p.targets[f.a];
  const Target& b = p.targets[f.b];
  Plot plot;
  plot.id = "plot-pareto";
  plot.title = "the trade-off: " + b.label() + " at each held " + a.label();
  plot.x_label = axisLabel("A: " + a.label(), a.ref().unit(d.units));
  plot.y_label = axisLabel("B: " + b.label(), b.ref().unit(d.units));
  Series met, unmet;
  met.name = "front (every other target and constraint met)";
  met.color = "#1f77b4";
  met.markers = true;
  unmet.name = "a point that misses another target";
  unmet.color = "#d62728";
  unmet.markers = true;
  unmet.width = 0.0;
  for (const ParetoPoint& pt : f.points) (pt.met ? met : unmet).points.emplace_back(pt.a, pt.b);
  plot.series = {met};
  if (!unmet.points.empty()) plot.series.push_back(unmet);
  // Where B is asked to be: the front shows how far from it each held A leaves B.
  plot.bands.push_back(targetBand(b, "B's target " + b.label() + " " + b.desired()));
  // One column per point and one row per coordinate, ten points to a table: a table as wide as
  // its points, not its coordinates, fits the page (and the printed page) with any number of them.
  constexpr std::size_t kPointsPerTable = 10;
  std::string t;
  for (std::size_t first = 0; first < f.points.size(); first += kPointsPerTable) {
    const std::size_t end = std::min(f.points.size(), first + kPointsPerTable);
    auto row = [&](const std::string& label, auto cell) {
      t += "<tr><td class=\"name\">" + esc(label) + "</td>";
      for (std::size_t k = first; k < end; ++k) t += cell(f.points[k]);
      t += "</tr>\n";
    };
    t += "<table class=\"pareto\"><tr><th class=\"name\">point</th>";
    for (std::size_t k = first; k < end; ++k) t += fmt::format("<th id=\"point-{0}\">{0}</th>", k + 1);
    t += "</tr>\n";
    row(axisLabel("A: " + a.label(), a.ref().unit(d.units)), [](const ParetoPoint& pt) { return "<td>" + num(pt.a, 4) + "</td>"; });
    row(axisLabel("B: " + b.label(), b.ref().unit(d.units)), [](const ParetoPoint& pt) { return "<td>" + num(pt.b, 4) + "</td>"; });
    row("others met", [](const ParetoPoint& pt) { return fmt::format("<td class=\"{0}\">{0}</td>", pt.met ? "yes" : "no"); });
    for (std::size_t i = 0; i < p.variables.size(); ++i)
      row(axisLabel(p.variables[i].label, std::string(name(d.units))),
          [&](const ParetoPoint& pt) { return "<td>" + num(inFileFrame(d, p.variables[i], pt.x[i])) + "</td>"; });
    t += "</table>\n";
  }
  const std::string body = fmt::format("<p>A held at {} values across its reachable range {} to {} {} (the designs that meet every other "
                                       "target and constraint within the bounds), B optimised at each; {:.2f} s.</p>\n",
                                       f.points.size(), num(f.a_min, 4), num(f.a_max, 4), esc(a.ref().unit(d.units)), f.seconds) +
                           figures({renderSvg(plot)}) + "<section><h2>The designs of the front</h2>\n" + t + "</section>\n";
  return page(d.name + ": trade-off", "slasim optimize --pareto report; " + frameNote(d), body);
}

std::string sensitivityReport(const Design& d, const Sensitivity& s) {
  std::vector<std::string> charts;
  for (std::size_t i = 0; i < s.statistics.size(); ++i) {
    std::vector<std::size_t> order(s.coordinates.size());
    std::iota(order.begin(), order.end(), 0);
    const std::vector<double>& row = s.jacobian[i];
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return std::abs(row[a]) > std::abs(row[b]); });
    // The ten largest influences; exact zeros are no influence and are left out.
    std::size_t shown = 0;
    while (shown < 10 && shown < order.size() && row[order[shown]] != 0.0) ++shown;
    BarChart c;
    c.id = "bars-" + s.statistics[i].label();
    c.title = fmt::format("{} = {} {}", s.statistics[i].label(), num(s.values[i], 4), s.statistics[i].unit(d.units));
    c.subtitle = shown == 0 ? std::string("no coordinate moves it")
                            : fmt::format("the {} most influential coordinates", shown);
    c.value_label = "d " + s.statistics[i].label() + " / d coordinate [" + s.statistics[i].derivativeUnit(d.units) + "]";
    c.category_label = fmt::format("coordinate [{} frame]", name(d.frame));
    for (std::size_t k = 0; k < shown; ++k) {
      c.labels.push_back(s.coordinates[order[k]]);
      c.values.push_back(row[order[k]] + 0.0);
    }
    charts.push_back(renderSvg(c));
  }
  const std::string body = "<p>Exact derivatives (automatic differentiation through the kinematics) of each statistic with respect to "
                           "each hard-point coordinate, ranked by magnitude.</p>\n" + figures(charts);
  return page(d.name + ": sensitivity", "slasim sensitivity report; " + frameNote(d), body);
}

std::string scanReport(const Design& d, const std::vector<StatisticRef>& statistics, const std::string& coordinate,
                       double design_value, const std::vector<ScanRow>& rows) {
  std::vector<std::string> charts;
  for (std::size_t i = 0; i < statistics.size(); ++i) {
    Plot p;
    p.id = "scan-" + statistics[i].label();
    p.title = statistics[i].label() + " against " + coordinate;
    p.x_label = axisLabel(coordinate, std::string(name(d.units)));
    p.y_label = axisLabel(statistics[i].label(), statistics[i].unit(d.units));
    p.marker_x = design_value;
    p.marker_label = "design";
    Series curve;
    curve.name = statistics[i].label();
    curve.markers = rows.size() <= 41;
    for (const ScanRow& r : rows)  // NaN: the pen lifts over a row that cannot be evaluated
      curve.points.emplace_back(r.value, r.feasibility == Feasibility::Ok ? r.statistics[i] : std::nan(""));
    p.series.push_back(curve);
    charts.push_back(renderSvg(p));
  }
  std::string failed;
  for (const ScanRow& r : rows)
    if (r.feasibility != Feasibility::Ok)
      failed += fmt::format("<tr><td>{}</td><td class=\"name\">{}</td></tr>\n", num(r.value, 4), esc(std::string(describe(r.feasibility))));
  std::string body = fmt::format("<p>{} moved from {} {} to {} {} in {} equal steps, every other point held; the dotted line is "
                                 "the design's own value, {} {}.</p>\n",
                                 esc(coordinate), num(rows.front().value, 4), name(d.units), num(rows.back().value, 4), name(d.units),
                                 rows.size() - 1, num(design_value, 4), name(d.units));
  if (!failed.empty())
    body += fmt::format("<section><h2>Values that cannot be evaluated</h2>\n<table><tr><th>{} [{}]</th><th class=\"name\">why</th></tr>\n{}"
                        "</table>\n</section>\n",
                        esc(coordinate), name(d.units), failed);
  body += figures(charts);
  return page(d.name + ": scan of " + coordinate, "slasim scan report; " + frameNote(d), body);
}

std::string toleranceReport(const Design& d, const std::vector<StatisticRef>& statistics, const ToleranceSpec& spec,
                            double tolerance, const ToleranceResult& r) {
  std::string t = "<table class=\"tolerance\"><tr><th class=\"name\">statistic</th><th>nominal</th><th>mean</th><th>std</th>"
                  "<th>linear std</th><th>p05</th><th>p95</th><th class=\"name\">unit</th></tr>\n";
  std::vector<std::string> charts;
  const int ok = r.samples - r.failed;
  for (std::size_t i = 0; i < statistics.size(); ++i) {
    const StatisticSummary& s = r.statistics[i];
    const std::string unit = statistics[i].unit(d.units);
    t += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"name\">{}</td></tr>\n",
                     statistics[i].label(), num(s.nominal, 4), num(s.mean, 4), s.constant ? std::string("0 (constant)") : num(s.std, 5),
                     num(s.linear_std, 5), num(s.p05, 4), num(s.p95, 4), unit);
    if (s.histogram.empty()) continue;
    Plot p;
    p.id = "hist-" + statistics[i].label();
    p.title = statistics[i].label() + ": samples and the linear prediction";
    p.x_label = axisLabel(statistics[i].label(), unit);
    p.y_label = axisLabel("samples per bin", "count");
    p.marker_x.reset();
    const double width = (s.max - s.min) / kHistogramBins;
    Series bars;
    bars.name = fmt::format("Monte Carlo ({} samples)", ok);
    bars.color = "#1f77b4";
    for (int b = 0; b < kHistogramBins; ++b) {
      const double x0 = s.min + b * width;
      bars.points.emplace_back(x0, b == 0 ? 0.0 : s.histogram[b - 1]);
      bars.points.emplace_back(x0, s.histogram[b]);
      bars.points.emplace_back(x0 + width, s.histogram[b]);
    }
    bars.points.emplace_back(s.max, 0.0);
    p.series.push_back(bars);
    if (s.linear_std > 0.0 && width > 0.0) {
      Series normal;
      normal.name = "linear prediction (normal, linear std)";
      normal.color = "#d62728";
      normal.dashed = true;
      for (int k = 0; k <= 80; ++k) {
        const double x = s.min + (s.max - s.min) * k / 80.0;
        const double z = (x - s.nominal) / s.linear_std;
        normal.points.emplace_back(x, ok * width * std::exp(-0.5 * z * z) / (s.linear_std * std::sqrt(2.0 * M_PI)));
      }
      p.series.push_back(normal);
    }
    charts.push_back(renderSvg(p));
  }
  t += "</table>\n";
  const std::string body =
      fmt::format("<p>{} samples; every coordinate perturbed independently, {} (tolerance {:g} {}). Failed: {} ({} cannot assemble, "
                  "{} degenerate, {} undefined).</p>\n",
                  r.samples, spec.distribution == Distribution::Uniform ? "uniform on ±T" : "normal with σ = T/3", tolerance,
                  name(d.units), r.failed, r.failed_by[static_cast<int>(Feasibility::CannotAssemble)],
                  r.failed_by[static_cast<int>(Feasibility::Degenerate)], r.failed_by[static_cast<int>(Feasibility::MetricUndefined)]) +
      t + figures(charts);
  return page(d.name + ": tolerance study", "slasim tolerance report; " + frameNote(d), body);
}

namespace {

constexpr const char* kCaseColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

// The corner in the front view (slasim x across, y up) at one position of one case: each member a
// line coloured by its force, its width by its share of the largest.
Plot loadedCornerPlot(const Design& d, const Analysis& a, const LoadsAnalysis& loads, std::size_t k, std::size_t i) {
  const Motion motion = loads.cases[k].motion();
  const SweepPosition& sp = a.result(motion)->sweep.positions[i];
  const CornerUnderLoad<double> under = cornerUnderLoad(a.corner, motion, sp.state, sp.at, loadsOnRightWheel(d, motion));
  const Pose<double>& pose = *under.pose;
  const LoadPosition& p = loads.cases[k].positions[i];
  const auto across = [&](const Vec3<double>& v) { return (d.side == Side::Right ? -v.x : v.x) + 0.0; };
  double largest = 0.0;
  for (int m = 0; m < kMemberCount; ++m)
    if (p.loads.has(static_cast<Member>(m))) largest = std::max(largest, std::abs(p.loads.force[m]));
  Plot plot;
  plot.id = fmt::format("loaded-corner-{}", k);
  plot.title = motion == Motion::Heave
                   ? fmt::format("{}: the corner at {:+.3f} {} (front view)", loads.cases[k].load_case.name, p.travel + 0.0, name(d.units))
                   : fmt::format("{}: the corner at {} (front view)", loads.cases[k].load_case.name, describePosition(motion, p.at, d.units));
  plot.x_label = axisLabel(d.side == Side::Right ? "across, to the right" : "across, to the left", std::string(name(d.units)));
  plot.y_label = axisLabel("up", std::string(name(d.units)));
  plot.equal_aspect = true;
  const auto line = [&](const std::string& label, const Vec3<double>& x0, const Vec3<double>& x1, const std::string& color, double width, bool dashed) {
    Series s;
    s.name = label;
    s.points = {{across(x0), x0.y + 0.0}, {across(x1), x1.y + 0.0}};
    s.color = color;
    s.width = width;
    s.dashed = dashed;
    plot.series.push_back(s);
  };
  // The knuckle and the wheel, grey, under the members.
  const auto at = [&](HardPoint h) { return pointAt(a.corner, pose, h); };
  const bool strut = a.corner.layout.suspension == Suspension::MacPherson;  // its knuckle up to strut_lower
  line("", at(HardPoint::LowerOuter), at(strut ? HardPoint::StrutLower : HardPoint::UpperOuter), "#999999", 3.0, false);
  line("", pose.wheel_center, under.contact, "#999999", 1.5, true);
  bool tension_named = false, compression_named = false;
  for (int m = 0; m < kMemberCount; ++m) {
    const Member member = static_cast<Member>(m);
    if (!p.loads.has(member)) continue;
    const auto [x0, x1] = memberEnds(a.corner, pose, member);
    const double f = p.loads.force[m];
    if (f == 0.0) {  // the drop link in heave (the bar untwisted): neither
      line("", x0, x1, "#999999", 1.0, false);
      continue;
    }
    const bool tension = f > 0.0;
    std::string label;
    if (tension && !tension_named) label = "tension", tension_named = true;
    if (!tension && !compression_named) label = "compression", compression_named = true;
    line(label, x0, x1, tension ? "#d62728" : "#1f77b4", 1.0 + 4.0 * (largest > 0.0 ? std::abs(f) / largest : 0.0), false);
  }
  // An arm that carries the rod is one body: its legs drawn grey.
  if (p.loads.rigid_arm) {
    const bool upper = p.loads.arm == Body::UpperArm;
    const Vec3<double> joint = at(upper ? HardPoint::UpperOuter : HardPoint::LowerOuter);
    for (HardPoint h : {upper ? HardPoint::UpperFrontInner : HardPoint::LowerFrontInner, upper ? HardPoint::UpperRearInner : HardPoint::LowerRearInner})
      line("", joint, at(h), "#555555", 2.5, false);
  }
  return plot;
}

}  // namespace

std::string loadsReport(const Design& d, const Analysis& a, const LoadsAnalysis& loads) {
  const std::string force = io::forceUnit(d.units), len(name(d.units));
  std::string body = "<p class=\"meta\">" + esc(vehicleNote(d)) + "</p>\n";
  bool other_motions = false;
  for (const CaseLoads& c : loads.cases) other_motions = other_motions || c.motion() != Motion::Heave;
  body += fmt::format("<p>Each load case is the ground's force on the tyre at the contact point, in chassis axes, held at every "
                      "position of the heave sweep{}; member forces in {} are positive in tension.</p>\n",
                      other_motions ? " (or of the steer or roll sweep its case names; there the position is given in that motion's variable)" : "",
                      force);
  // The table: member x case, peak tension and compression with where.
  std::string t = fmt::format("<table class=\"loads\"><tr><th class=\"name\">member</th><th class=\"name\">case</th><th>tension [{0}]</th>"
                              "<th>at [{1}]</th><th>compression [{0}]</th><th>at [{1}]</th><th>buckling SF</th><th>yield SF</th></tr>\n",
                              esc(force), len);
  const auto cell = [](const std::optional<Extreme>& e, int decimals) { return e ? num(e->value, decimals) : std::string("–"); };
  const auto where = [&](const std::optional<Extreme>& e, Motion motion) {
    if (!e) return std::string("");
    if (motion == Motion::Heave) return num(e->at, 3);
    return describePosition(motion, e->at, d.units);  // "rack +0.500 in", "+2.000 deg of roll"
  };
  for (int m = 0; m < kMemberCount; ++m) {
    const Member member = static_cast<Member>(m);
    if (!loads.has(member)) continue;
    for (std::size_t k = 0; k < loads.cases.size(); ++k) {
      const MemberSummary s = loads.caseSummary(k, member);
      const Motion motion = loads.cases[k].motion();
      t += fmt::format("<tr><td class=\"name\">{}</td><td class=\"name\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       k == 0 ? std::string(name(member)) : "", esc(loads.cases[k].load_case.name), cell(s.tension, 1), where(s.tension, motion),
                       cell(s.compression, 1), where(s.compression, motion), cell(s.buckling, 2), cell(s.yield, 2));
    }
  }
  body += "<section><h2>Peak forces</h2>\n" + t + "</table>\n</section>\n";

  std::vector<std::string> charts;
  // Each member's force against its cases' motion variable: wheel travel for the heave cases,
  // then the rack and the roll angle for the cases on those sweeps.
  for (int mi = 0; mi < kMotionCount; ++mi) {
    const Motion motion = static_cast<Motion>(mi);
    bool any = false;
    for (const CaseLoads& c : loads.cases) any = any || c.motion() == motion;
    if (!any) continue;
    for (int m = 0; m < kMemberCount; ++m) {
      const Member member = static_cast<Member>(m);
      // The drop link carries nothing in heave; in steer and roll it holds the twisted bar.
      if (!loads.has(member) || (member == Member::DropLink && motion == Motion::Heave)) continue;
      Plot p;
      if (motion == Motion::Heave) {
        p.id = "force-" + std::string(name(member));
        p.title = std::string(name(member)) + " force against wheel travel";
        p.x_label = axisLabel("wheel travel", len);
      } else {
        p.id = fmt::format("force-{}-{}", info(motion).name, name(member));
        p.title = fmt::format("{} force against {}", name(member), info(motion).label);
        p.x_label = axisLabel(std::string(info(motion).axis), unitName(info(motion).quantity, d.units));
      }
      p.y_label = axisLabel(std::string(name(member)) + " force, tension +", force);
      p.marker_x = 0.0;
      for (std::size_t k = 0; k < loads.cases.size(); ++k) {
        if (loads.cases[k].motion() != motion) continue;
        Series s;
        s.name = loads.cases[k].load_case.name;
        s.color = kCaseColors[k % (sizeof kCaseColors / sizeof kCaseColors[0])];
        for (const LoadPosition& lp : loads.cases[k].positions) s.points.emplace_back(lp.at, lp.loads.force[m] + 0.0);
        p.series.push_back(s);
      }
      charts.push_back(renderSvg(p));
    }
  }
  for (std::size_t k = 0; k < loads.cases.size(); ++k) {
    // The position of the case's largest member force.
    const auto& ps = loads.cases[k].positions;
    if (ps.empty()) continue;
    std::size_t worst = 0;
    double largest = -1.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (int m = 0; m < kMemberCount; ++m)
        if (ps[i].loads.has(static_cast<Member>(m)) && std::abs(ps[i].loads.force[m]) > largest) {
          largest = std::abs(ps[i].loads.force[m]);
          worst = i;
        }
    charts.push_back(renderSvg(loadedCornerPlot(d, a, loads, k, worst)));
  }
  body += "<section><h2>Forces over the travel, and each case at its worst</h2>\n" + figures(charts) + "</section>\n";
  return page(d.name + ": loads in the members", "slasim loads report; " + frameNote(d), body);
}

std::string vehicleReport(const VehicleDesign& v, const VehicleAnalysis& a) {
  const std::string len(name(v.units));
  const VehicleParameters& p = v.vehicle;
  std::string body = fmt::format(
      "<p class=\"meta\">front axle: {}; rear axle: {}; wheelbase {:g} {}, weight {:g} {}, {:g} % front, CG {:g} {} high; tyres {}.</p>\n",
      esc(v.source(Axle::Front).given), esc(v.source(Axle::Rear).given), p.wheelbase, len, p.weight, v.units == Units::Inch ? "lbf" : "N",
      p.weight_front, p.cg_height, len,
      p.tyre_rate ? fmt::format("{:g} {}", *p.tyre_rate, unitName(Quantity::Stiffness, v.units)) : std::string("rigid"));
  std::string t = "<table><tr><th class=\"name\">vehicle value</th><th>value</th><th class=\"name\">unit</th></tr>\n";
  for (const VehicleValueInfo& i : kVehicleValueInfo) {
    const std::optional<double> x = a.values ? a.values->get(i.value) : std::nullopt;
    t += fmt::format("<tr><td class=\"name\">{}</td><td>{}</td><td class=\"name\">{}</td></tr>\n", esc(std::string(i.label)),
                     x ? num(*x, i.decimals) : std::string("–"), esc(unitName(i.value, v.units)));
  }
  body += "<section><h2>The car at ride height</h2>\n" + t + "</table>\n</section>\n";

  // Both axles' heave curves on one plot each.
  std::vector<std::string> charts;
  for (Metric m : {Metric::Camber, Metric::Toe, Metric::KinematicRollCenterHeight, Metric::MotionRatio, Metric::WheelRate, Metric::TrackChange}) {
    Plot plot;
    plot.id = "axles-" + std::string(info(m).name);
    plot.title = std::string(info(m).label) + ", front and rear";
    plot.x_label = axisLabel("wheel travel", len);
    plot.y_label = axisLabel(std::string(info(m).label), unitName(info(m).quantity, v.units));
    plot.marker_x = 0.0;
    for (Axle axle : {Axle::Front, Axle::Rear}) {
      Series s;
      s.name = std::string(name(axle));
      s.color = paletteColor(axle == Axle::Front ? 0 : 1);
      s.dashed = axle == Axle::Rear;
      for (const SweepPosition& q : (axle == Axle::Front ? a.front : a.rear).heave().sweep.positions)
        s.points.emplace_back(q.at, q.metrics.has(m) ? q.metrics[m] : std::nan(""));
      plot.series.push_back(std::move(s));
    }
    charts.push_back(renderSvg(plot));
  }
  body += "<section><h2>Both axles in heave</h2>\n" + figures(charts) + "</section>\n";

  // The body's motions: each wheel's travel, and its camber relative to the body.
  charts.clear();
  for (const BodyMotionResult& r : a.body) {
    for (Metric m : {Metric::Camber, Metric::Toe}) {
      for (bool travel : {true, false}) {
        if (!travel && m == Metric::Toe && r.kind == BodyMotionKind::Heave) continue;
        if (travel && m == Metric::Toe) continue;
        Plot plot;
        plot.id = fmt::format("body-{}-{}", r.name, travel ? "travel" : info(m).name);
        const std::string what = travel ? "wheel travel" : std::string(info(m).label);
        plot.title = fmt::format("{} in body {}", what, r.name);
        plot.x_label = axisLabel("body " + r.name, r.kind == BodyMotionKind::Heave ? len : "deg");
        plot.y_label = axisLabel(what, travel ? len : unitName(info(m).quantity, v.units));
        plot.marker_x = 0.0;
        plot.marker_label = "ride";
        for (Wheel w : kWheels) {
          Series s;
          s.name = std::string(name(w));
          s.color = paletteColor(static_cast<std::size_t>(w));
          s.dashed = isRight(w);
          for (const BodyPosition& q : r.positions) {
            const WheelPosition& wp = q.wheels[static_cast<int>(w)];
            s.points.emplace_back(q.at, travel ? wp.travel : wp.metrics.has(m) ? wp.metrics[m] : std::nan(""));
          }
          plot.series.push_back(std::move(s));
        }
        charts.push_back(renderSvg(plot));
      }
    }
  }
  body += "<section><h2>The body's heave, pitch and roll</h2>\n<p>Heave is positive with the body toward the ground, pitch with the "
          "nose down, roll with the left side up (ISO 8855); each wheel's travel is relative to the body, positive in jounce; "
          "camber and toe are relative to the body.</p>\n" +
          figures(charts) + "</section>\n";
  return page(v.name + ": the whole car", fmt::format("slasim vehicle report; lengths in {}", len), body);
}

}  // namespace slasim::report
