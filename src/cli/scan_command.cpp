// slasim scan DESIGN.json --point NAME --axis x|y|z --from A --to B [--steps N] [--csv OUT] [--json OUT] [--report OUT] [--metrics LIST]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "summary_printer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/io/study_inputs.hpp"
#include "slasim/io/study_writer.hpp"
#include "slasim/report/html_report.hpp"

namespace slasim::cli {

namespace {

struct ScanArgs {
  std::string design, point, axis, csv, json, report, metrics;
  double from = 0.0, to = 0.0;
  int steps = 20;
  bool strict = false;
};

int runScan(const ScanArgs& a) {
  const Design design = loadDesign(a.design, a.strict);
  const auto point = hardPointFromName(a.point);
  if (!point) throw io::InputError("--point", "", fmt::format("unknown hard point \"{}\" (expected one of: {})", a.point, hardPointList()));
  // A point the design does not give would leave every row the design's own.
  if (!design.points.has(*point))
    throw io::InputError("--point", "", *point == HardPoint::ContactPatch
                                            ? "the design derives its contact patch from the spin axis: scan wheel_center or the spindle"
                                            : fmt::format("the design has no {} point to move", a.point));
  if (*point == HardPoint::ContactPatch && a.axis != (design.frame == Frame::Slasim ? "x" : "y"))
    throw io::InputError("--point", "", "the contact patch may only move sideways (it stays on the ground below the wheel centre)");
  if (a.from == a.to) throw io::InputError("--from", "", "must differ from --to");
  if (!std::isfinite(a.to - a.from))
    throw io::InputError("--to", "", fmt::format("{:g} is too far from --from {:g}: the range overflows", a.to, a.from));
  const int file_axis = a.axis == "x" ? 0 : a.axis == "y" ? 1 : 2;
  const std::vector<StatisticRef> statistics =
      a.metrics.empty() ? defaultStatistics(design.vehicle) : io::parseStatisticList(a.metrics, design, "--metrics");
  io::checkOutputs(givenOutputs({&a.csv, &a.json, &a.report}), {a.design});
  const std::vector<ScanRow> rows = scan(design, statistics, *point, file_axis, a.from, a.to, a.steps);
  const std::string coordinate = a.point + "." + a.axis;

  int ok = 0;
  for (const ScanRow& r : rows) ok += r.feasibility == Feasibility::Ok ? 1 : 0;
  if (ok == 0)
    throw io::InputError(a.design, coordinate, fmt::format("no value in [{:g}, {:g}] can be evaluated: {}", a.from, a.to,
                                                           describe(rows.front().feasibility)));
  io::Outputs outputs;
  if (!a.csv.empty()) outputs.emplace_back(a.csv, io::scanCsv(design, statistics, coordinate, rows));
  if (!a.json.empty()) outputs.emplace_back(a.json, io::scanJson(design, statistics, coordinate, rows));
  if (!a.report.empty())
    outputs.emplace_back(a.report, report::scanReport(design, statistics, coordinate, scannedCoordinate(design, *point, file_axis), rows));
  io::writeOutputs(outputs, {a.design});
  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;

  fmt::print(console, "{}\n{} from {:g} to {:g} {} in {} steps\n\n", design.name, coordinate, a.from, a.to, name(design.units), a.steps);
  // Columns as wide as their labels.
  const std::size_t first = std::max<std::size_t>(12, coordinate.size());
  std::vector<std::size_t> widths;
  for (const StatisticRef& s : statistics) widths.push_back(std::max<std::size_t>(10, s.label().size()));
  std::string header = fmt::format("{:>{}}", coordinate, first);
  std::string units = fmt::format("{:>{}}", fmt::format("[{}]", name(design.units)), first);
  for (std::size_t i = 0; i < statistics.size(); ++i) {
    header += fmt::format("  {:>{}}", statistics[i].label(), widths[i]);
    units += fmt::format("  {:>{}}", "[" + statistics[i].unit(design.units) + "]", widths[i]);
  }
  fmt::print(console, "{}\n{}\n", header, units);
  for (const ScanRow& r : rows) {
    std::string line = fmt::format("{:>{}.4f}", r.value, first);
    if (r.feasibility != Feasibility::Ok) line += "  " + std::string(describe(r.feasibility));
    for (std::size_t i = 0; i < r.statistics.size(); ++i) line += fmt::format("  {:>{}.4f}", r.statistics[i] + 0.0, widths[i]);
    fmt::print(console, "{}\n", line);
  }
  std::fflush(console);
  // Where the design stops working, if it does.
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if ((rows[k].feasibility == Feasibility::Ok) == (rows[k - 1].feasibility == Feasibility::Ok)) continue;
    // The reason is that of the row which fails, on whichever side of the change it lies.
    const bool starts_failing = rows[k].feasibility != Feasibility::Ok;
    const ScanRow& failing = starts_failing ? rows[k] : rows[k - 1];
    fmt::print(stderr, "note: {} {} between {:g} and {:g} (at {:g}: {})\n", coordinate, starts_failing ? "stops working" : "works again",
               rows[k - 1].value, rows[k].value, failing.value, describe(failing.feasibility));
  }
  printWritten(console, outputs);
  return kExitOk;
}

}  // namespace

Command addScanCommand(CLI::App& app) {
  auto a = std::make_shared<ScanArgs>();
  CLI::App* sub = app.add_subcommand(
      "scan",
      "One-at-a-time study: the summary statistics as one hard-point coordinate moves over a range\n"
      "(e.g. roll-centre height against the lower outer joint's height). Values where the linkage cannot\n"
      "assemble are reported and skipped; the others are kept.");
  sub->add_option("DESIGN", a->design, "design file (docs/design-file.md)")->required();
  sub->add_option("--point", a->point, "hard point to move (e.g. lower_outer)")->required();
  sub->add_option("--axis", a->axis, "x, y or z, in the design's frame")->required()->check(CLI::IsMember({"x", "y", "z"}));
  sub->add_option("--from", a->from, "first value of the coordinate, design unit")->required()->check(kFinite);
  sub->add_option("--to", a->to, "last value of the coordinate, design unit")->required()->check(kFinite);
  sub->add_option("--steps", a->steps, "equal steps (rows = steps + 1, default 20)")->check(CLI::Range(1, 100000));
  addOutputOption(*sub, "--csv", a->csv, "write one row per value that can be evaluated, one column per statistic");
  addOutputOption(*sub, "--json", a->json, "write every value with its statistics (null, with the reason, where it cannot be evaluated)");
  addOutputOption(*sub, "--report", a->report, "write an HTML report: each statistic against the coordinate, the design's value marked");
  sub->add_option("--metrics", a->metrics, "statistics, metric.statistic separated by commas (default as sensitivity)");
  addStrictFlag(*sub, a->strict);
  return {sub, [a] { return runScan(*a); }};
}

}  // namespace slasim::cli
