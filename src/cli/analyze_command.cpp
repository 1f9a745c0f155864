// slasim analyze DESIGN.json [--json OUT] [--csv OUT] [--steer-csv OUT] [--roll-csv OUT] (a CSV option per motion)
//                [--report OUT] [--steps N] [--travel T] [--rack R]
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "summary_printer.hpp"
#include "vehicle_analyze.hpp"
#include "slasim/api.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/report/html_report.hpp"
#include "slasim/analysis.hpp"

namespace slasim::cli {

namespace {

struct AnalyzeArgs {
  std::string design;
  std::string json, report;
  std::array<std::string, kMotionCount> csv;  // each motion's sweep as CSV (its registry row's csv_option)
  int steps = 0;
  double travel = 0.0;
  double rack = 0.0;
  bool strict = false;
};

// Every motion must reach its whole range: a binding linkage is bad input, named by where.
void requireComplete(const AnalyzeArgs& o, const CLI::App& sub, const Design& design, const Analysis& a) {
  const bool at_rack = a.heave().sweep.positions.empty();
  const std::string range = at_rack ? "--rack" : sub.count("--travel") ? "--travel" : "analysis.travel";
  api::requireWholeMotions(o.design, design, a, range);
}

int runAnalyze(const AnalyzeArgs& o, const CLI::App& sub) {
  if (api::isVehicleFile(o.design)) {
    // A car: the outputs that apply to it; the design-only options name themselves.
    for (const char* option : {"--steps", "--travel", "--rack"})
      if (sub.count(option)) throw io::InputError(option, "", "applies to a design file; a vehicle file sets its motions in its analysis block");
    for (const MotionInfo& row : kMotionInfo)
      if (row.motion != Motion::Heave && !o.csv[static_cast<int>(row.motion)].empty())
        throw io::InputError(std::string(row.csv_option), "", "applies to a design file; a vehicle file's --csv holds every body motion");
    return analyzeVehicleFile(o.design, {o.json, o.csv[static_cast<int>(Motion::Heave)], o.report}, o.strict);
  }
  std::vector<DesignOverride> overrides;
  if (sub.count("--steps")) overrides.push_back({"analysis.steps", "--steps", [&o](Design& d) { d.analysis.steps = o.steps; }});
  if (sub.count("--travel")) overrides.push_back({"analysis.travel", "--travel", [&o](Design& d) { d.analysis.travel = o.travel; }});
  const Design design = loadDesign(o.design, o.strict, overrides);
  if (sub.count("--rack")) {
    if (!design.steering) throw io::InputError("--rack", "", "the design has no steering block (steering.rack_travel)");
    const double half = 0.5 * design.steering->rack_travel;
    if (std::abs(o.rack) > half + 1e-12)
      // Shortest round-trip digits: 1.0000001 must not read as 1 (beyond ±1).
      throw io::InputError("--rack", "", fmt::format("{} lies beyond the rack travel ±{} {}", o.rack, half, name(design.units)));
  }
  std::vector<const std::string*> paths = {&o.json, &o.report};
  for (const MotionInfo& row : kMotionInfo) {
    const std::string& path = o.csv[static_cast<int>(row.motion)];
    if (!path.empty() && !hasMotion(row.motion, design))
      throw io::InputError(std::string(row.csv_option), "", fmt::format("the design has no {} motion ({} is not given)", row.name, row.range_field));
    paths.push_back(&path);
  }
  io::checkOutputs(givenOutputs(paths), {o.design});
  const Analysis analysis = api::analyze(design, slasim::AnalyzeOptions{o.rack});
  requireComplete(o, sub, design, analysis);

  // Render everything first, then write: a failure leaves no partial output behind.
  io::Outputs outputs;
  if (!o.json.empty()) outputs.emplace_back(o.json, api::analysisJson(design, analysis));
  for (const MotionResult& r : analysis.motions) {
    const std::string& path = o.csv[static_cast<int>(r.motion())];
    if (path.empty()) continue;
    outputs.emplace_back(path, r.motion() == Motion::Heave ? io::analysisCsv(design, analysis) : io::motionCsv(design, r));
  }
  if (!o.report.empty()) outputs.emplace_back(o.report, report::analysisReport(design, analysis));
  io::writeOutputs(outputs, {o.design});

  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  printAnalysisSummary(console, design, analysis, o.rack);
  printWritten(console, outputs);
  return kExitOk;
}

}  // namespace

Command addAnalyzeCommand(CLI::App& app) {
  auto o = std::make_shared<AnalyzeArgs>();
  CLI::App* sub = app.add_subcommand(
      "analyze",
      "Sweep a design through rebound and jounce, roll its axle and (with a steering block) steer it, and\n"
      "report every metric at every position (docs/metrics.md): static values, exact gains, the roll and\n"
      "steering coefficients, the sweep table and the cornering roll centre.\n"
      "Given a vehicle file (docs/vehicle.md), both axles, the car's ride and roll rates and balance, and the\n"
      "body's heave, pitch and roll with all four wheels.");
  sub->add_option("DESIGN", o->design, "design file (JSON, docs/design-file.md; see examples/) or vehicle file (docs/vehicle.md)")->required();
  addOutputOption(*sub, "--json", o->json, "write the full results (docs/output-files.md, full precision) to this file; - for standard output");
  for (const MotionInfo& row : kMotionInfo)
    addOutputOption(*sub, std::string(row.csv_option), o->csv[static_cast<int>(row.motion)],
                    fmt::format("write the {} sweep as CSV: one row per position of the {}, one column per metric (units in the header)",
                                row.name, row.label));
  addOutputOption(*sub, "--report", o->report, "write a self-contained HTML report (tables and every plot, inline SVG)");
  sub->add_option("--steps", o->steps, "steps in each direction, overriding analysis.steps (positions = 2N+1)")
      ->check(CLI::Range(1, kMaxSweepSteps));
  sub->add_option("--travel", o->travel, "total travel in the design's unit, overriding analysis.travel (sweep = +-T/2)")
      ->check(kPositiveFinite);
  sub->add_option("--rack", o->rack, "run the heave sweep with the rack displaced by R (design unit, + toward the vehicle's left)")
      ->check(kFinite);
  addStrictFlag(*sub, o->strict);
  return {sub, [o, sub] { return runAnalyze(*o, *sub); }};
}

}  // namespace slasim::cli
