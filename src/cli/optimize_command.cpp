// slasim optimize DESIGN.json TARGETS.json --out NEW.json [--json RESULT.json] [--seed N]
//                 [--max-evals N] [--mode smallest-change|least-squares]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/design_loading.hpp"
#include "cli/progress.hpp"
#include "cli/summary_printer.hpp"
#include "io/analysis_writer.hpp"
#include "io/design_reader.hpp"
#include "io/input_error.hpp"
#include "io/optimize_writer.hpp"
#include "io/output_file.hpp"
#include "io/targets_reader.hpp"
#include "report/html_report.hpp"
#include "slasim/analysis.hpp"
#include "slasim/optimize.hpp"

namespace slasim::cli {

namespace {

struct OptimizeArgs {
  std::string design, targets, out, json, report, mode = "smallest-change";
  unsigned seed = 1;
  int max_evals = 3000;
  bool strict = false;
};

std::string cell(double v, int decimals = 3) {
  if (!std::isfinite(v)) return "n/a";
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
  return fmt::format("{:.{}f}", v, decimals);
}

void printTables(std::FILE* out, const Problem& p, const OptimizeResult& r) {
  const Units u = p.design.units;
  fmt::print(out, "\n{:<28} {:>16} {:>10} {:>10}  {:<8} {}\n", "target", "desired", "start", "result", "unit", "met");
  for (std::size_t j = 0; j < p.targets.size(); ++j) {
    const Target& t = p.targets[j];
    fmt::print(out, "{:<28} {:>16} {:>10} {:>10}  {:<8} {}\n", t.label(), t.desired(), cell(r.start_statistics[j], 4),
               cell(r.result_statistics[j], 4), t.ref().unit(u),
               r.met[j] ? "yes" : fmt::format("NO (short by {:.4g})", t.shortfall(r.result_statistics[j])));
  }
  const std::vector<double> x0 = p.start();
  std::size_t width = 24;
  for (const Variable& v : p.variables) width = std::max(width, v.label.size());
  fmt::print(out, "\n{:<{}} {:>10} {:>10} {:>10} {:>12}   [{}]\n", "coordinate", width, "start", "result", "change", "of range", name(u));
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const Variable& v = p.variables[i];
    const double change = r.x[i] - x0[i];
    fmt::print(out, "{:<{}} {:>10} {:>10} {:>+10.3f} {:>11.1f}%\n", v.label, width, cell(x0[i]), cell(r.x[i]), change,
               100.0 * change / v.halfRange());
  }
  fmt::print(out, "movement: {:.3f} {} (L2 norm of every moved point's change), {:.3f} relative to the allowed ranges\n",
             r.movement_length, name(u), r.movement);
  // Why each stage stopped (as Ceres' Solver::Summary).
  std::size_t stage_width = 12;
  for (const StageSummary& s : r.stages) stage_width = std::max(stage_width, s.stage.size());
  fmt::print(out, "\n{:<{}} {:>11} {:>11} {:>7} {:>7}  {}\n", "stage", stage_width, "merit start", "merit end", "evals", "s", "why it stopped");
  for (const StageSummary& s : r.stages)
    fmt::print(out, "{:<{}} {:>11.4g} {:>11.4g} {:>7} {:>7.3f}  {}: {}\n", s.stage, stage_width, s.merit_start, s.merit_end, s.evaluations,
               s.seconds, s.termination, s.message);
  fmt::print(out, "{} evaluations in {:.2f} s{}\n", r.evaluations, r.seconds, r.cancelled ? " (stopped on request)" : "");
}

int runOptimize(const OptimizeArgs& a) {
  const Design design = loadDesign(a.design, a.strict);
  const Problem problem = io::readProblem(design, a.targets);
  // Check the output paths before the search, so that a mistake costs nothing.
  std::vector<std::string> planned = {a.out};
  if (!a.json.empty()) planned.push_back(a.json);
  if (!a.report.empty()) planned.push_back(a.report);
  io::checkOutputs(planned, {a.design, a.targets});
  // The start must be measurable: every target defined on a design that assembles.
  bool assembles = false;
  const std::vector<double> at_start = reanalyseTargets(problem, problem.start(), &assembles);
  if (!assembles)
    throw io::InputError(a.design, "", "the start design cannot be analysed over the travel of the targeted motions "
                                       "(`slasim analyze` says where it binds)");
  for (std::size_t j = 0; j < at_start.size(); ++j)
    if (!std::isfinite(at_start[j]))
      throw io::InputError(a.targets, fmt::format("targets[{}]", j),
                           fmt::format("{} has no finite value for the start design", problem.targets[j].label()));

  OptimizeOptions options;
  options.mode = a.mode == "least-squares" ? OptimizeMode::LeastSquares : OptimizeMode::SmallestChange;
  options.seed = a.seed;
  options.max_evaluations = a.max_evals;
  std::string invalid;
  if (!options.isValid(&invalid)) throw io::InputError("options", "", invalid);
  Progress progress;
  options.progress = [&](const OptimizeProgress& p) {
    progress.show(fmt::format("optimize: {:<28} {:>6} evaluations, best merit {:.3e}, {:.2f} s", p.stage, p.evaluations,
                              p.best_merit, p.seconds));
  };
  const OptimizeResult result = optimize(problem, options);
  progress.show(fmt::format("optimize: done, {} evaluations, {:.2f} s", result.evaluations, result.seconds), true);
  progress.finish();

  Design out = problem.designAt(result.x);
  out.name = design.name + " (optimized by slasim)";
  io::Outputs outputs = {{a.out, io::designFileText(out)}};
  if (!a.json.empty()) outputs.emplace_back(a.json, io::optimizeResultJson(problem, result, a.mode, a.seed));
  if (!a.report.empty()) outputs.emplace_back(a.report, report::optimizeReport(problem, result, analyze(design), analyze(out)));
  io::writeOutputs(outputs, {a.design, a.targets});

  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  fmt::print(console, "{}\nmode {}, seed {}; targets judged by re-analysis of the result\n", design.name, a.mode, a.seed);
  printTables(console, problem, result);
  printWritten(console, outputs);
  std::fflush(console);  // the verdict on stderr comes after the tables
  if (!result.result_assembles) {
    fmt::print(stderr, "error: no design found that assembles over the travel; wrote the start design\n");
    return kExitUnmet;
  }
  if (!result.all_met) {
    std::string unmet;
    for (std::size_t j = 0; j < problem.targets.size(); ++j) {
      if (result.met[j]) continue;
      const Target& t = problem.targets[j];
      unmet += fmt::format("{}{} short by {:.4g} {}", unmet.empty() ? "" : "; ", t.label(),
                           t.shortfall(result.result_statistics[j]),
                           t.ref().unit(design.units));
    }
    fmt::print(stderr, "not met (these targets conflict within the bounds; the best compromise was written): {}\n", unmet);
    return kExitUnmet;
  }
  return kExitOk;
}

}  // namespace

Command addOptimizeCommand(CLI::App& app) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* sub = app.add_subcommand(
      "optimize",
      "Move the hard-point coordinates listed in TARGETS, within their bounds, to meet its targets (SPEC §6).\n"
      "Default mode smallest-change: meet every target while moving the points least (movement relative\n"
      "to each variable's allowed range). least-squares: minimise the weighted, tolerance-scaled misses.\n"
      "Stages: NLopt GN_CRS2_LM global search, NLopt LD_SLSQP with exact gradients, Ceres refinement.\n"
      "Exit status 0 only when every target is met by re-analysis of the result.");
  sub->add_option("DESIGN", a->design, "starting design file (SPEC §2)")->required();
  sub->add_option("TARGETS", a->targets, "targets file (SPEC §6; see targets/)")->required();
  sub->add_option("--out", a->out, "write the new design here (design-file format)")->required();
  sub->add_option("--json", a->json, "write the result (targets, movement) as JSON here");
  sub->add_option("--report", a->report, "write an HTML report: start vs result curves with target bands, movement");
  sub->add_option("--seed", a->seed, "seed of the global search (same seed, same result)");
  sub->add_option("--max-evals", a->max_evals, "evaluation budget of the global stage")->check(CLI::Range(1, 10000000));
  sub->add_option("--mode", a->mode, "smallest-change (default) or least-squares")
      ->check(CLI::IsMember({"smallest-change", "least-squares"}));
  addStrictFlag(*sub, a->strict);
  return {sub, [a] { return runOptimize(*a); }};
}

}  // namespace slasim::cli
