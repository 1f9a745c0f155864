// slasim analyze DESIGN.json [--json OUT] [--csv OUT] [--steps N] [--travel T]
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/summary_printer.hpp"
#include "io/analysis_writer.hpp"
#include "io/design_reader.hpp"
#include "io/input_error.hpp"
#include "io/output_file.hpp"
#include "report/html_report.hpp"
#include "slasim/analysis.hpp"

namespace slasim::cli {

namespace {

struct AnalyzeOptions {
  std::string design;
  std::string json;
  std::string csv;
  std::string report;
  int steps = 0;
  double travel = 0.0;
};

const CLI::Validator kPositiveFinite(
    [](std::string& s) -> std::string {
      double v = 0.0;
      try {
        v = std::stod(s);
      } catch (...) {
        return "must be a number, not '" + s + "'";
      }
      return std::isfinite(v) && v > 0.0 ? "" : "must be a positive finite number, not " + s;
    },
    "POSITIVE");

int runAnalyze(const AnalyzeOptions& o, const CLI::App& sub) {
  Design design = io::readDesign(o.design);
  if (sub.count("--steps")) design.analysis.steps = o.steps;
  if (sub.count("--travel")) design.analysis.travel = o.travel;
  const Analysis analysis = analyze(design.hardpoints, design.vehicle, design.analysis);
  if (!analysis.sweep.complete()) {
    const std::string field = sub.count("--travel") ? "--travel" : "analysis.travel";
    throw io::InputError(o.design, field, describeSweepLimits(analysis.sweep, design.analysis.travel, design.units));
  }

  // Render everything first, then write: a failure leaves no partial output behind.
  io::Outputs outputs;
  if (!o.json.empty()) outputs.emplace_back(o.json, io::analysisJson(design, analysis));
  if (!o.csv.empty()) outputs.emplace_back(o.csv, io::analysisCsv(design, analysis));
  if (!o.report.empty()) outputs.emplace_back(o.report, report::analysisReport(design, analysis));
  io::writeOutputs(outputs, {o.design});

  printAnalysisSummary(stdout, design, analysis);
  printWritten(outputs);
  return kExitOk;
}

}  // namespace

Command addAnalyzeCommand(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze",
      "Sweep a design through rebound and jounce and report every metric of SPEC §4 at every position:\n"
      "static values, exact gains at ride height, the sweep table and the cornering roll centre.");
  sub->add_option("DESIGN", o->design, "design file (JSON, SPEC §2; see examples/)")->required();
  sub->add_option("--json", o->json, "write the full results (SPEC §7, full precision) to this file");
  sub->add_option("--csv", o->csv, "write one row per sweep position, one column per metric (units in the header)");
  sub->add_option("--report", o->report, "write a self-contained HTML report (tables and every plot, inline SVG)");
  sub->add_option("--steps", o->steps, "steps in each direction, overriding analysis.steps (positions = 2N+1)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--travel", o->travel, "total travel in the design's unit, overriding analysis.travel (sweep = +-T/2)")
      ->check(kPositiveFinite);
  return {sub, [o, sub] { return runAnalyze(*o, *sub); }};
}

}  // namespace slasim::cli
