// slasim optimize DESIGN.json TARGETS.json --out NEW.json [--json RESULT.json] [--seed N]
//                 [--max-evals N] [--mode smallest-change|least-squares]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "progress.hpp"
#include "summary_printer.hpp"
#include "vehicle_optimize.hpp"
#include "slasim/api.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/optimize_writer.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/report/html_report.hpp"
#include "slasim/analysis.hpp"
#include "slasim/optimize.hpp"

namespace slasim::cli {

namespace {

struct OptimizeArgs {
  std::string design, targets, out, json, report, csv, pareto, mode = "smallest-change";
  int points = 10;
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
  std::size_t label_width = 28;  // wider for a long label (a target on a load case names the case)
  for (const Target& t : p.targets) label_width = std::max(label_width, t.label().size());
  fmt::print(out, "\n{:<{}} {:>16} {:>10} {:>10}  {:<8} {}\n", "target", label_width, "desired", "start", "result", "unit", "met");
  for (std::size_t j = 0; j < p.targets.size(); ++j) {
    const Target& t = p.targets[j];
    fmt::print(out, "{:<{}} {:>16} {:>10} {:>10}  {:<8} {}\n", t.label(), label_width, t.desired(), cell(r.start_statistics[j], 4),
               cell(r.result_statistics[j], 4), t.ref().unit(u),
               r.met[j]                                   ? "yes"
               : r.robust[j] && t.met(r.result_statistics[j]) ? "NO (at its quantile: see below)"
                                                               : fmt::format("NO (short by {:.4g})", t.shortfall(r.result_statistics[j])));
  }
  // Robust targets: the quantile by the linear estimate and by Monte Carlo.
  bool any_robust = false;
  for (const auto& c : r.robust) any_robust = any_robust || c.has_value();
  if (any_robust) {
    fmt::print(out, "\n{:<28} {:>10} {:>14} {:>22} {:>8}  {:<8} {}\n", "robust target", "quantile", "linear", "Monte Carlo ± s.e.",
               "samples", "unit", "met");
    for (std::size_t j = 0; j < p.targets.size(); ++j) {
      if (!r.robust[j]) continue;
      const Target& t = p.targets[j];
      const RobustCheck& c = *r.robust[j];
      fmt::print(out, "{:<28} {:>10} {:>14} {:>22} {:>8}  {:<8} {}\n", t.label(),
                 fmt::format("{:g}{}", t.robust->quantile, t.robust->distribution == Distribution::Uniform ? " unif" : " norm"),
                 cell(c.linear, 4), fmt::format("{} ± {}", cell(c.monte_carlo, 4), cell(c.standard_error, 4)), c.samples - c.failed,
                 t.ref().unit(u), c.met ? "yes" : "NO");
    }
  }
  if (!p.constraints.empty()) {
    std::size_t cw = 28;
    for (const Constraint& k : p.constraints) cw = std::max(cw, k.label().size());
    fmt::print(out, "\n{:<{}} {:>12} {:>12}  {:<6} {}\n", "constraint", cw, "start margin", "margin", "unit", "met");
    for (std::size_t i = 0; i < p.constraints.size(); ++i) {
      const Constraint& k = p.constraints[i];
      fmt::print(out, "{:<{}} {:>12} {:>12}  {:<6} {}\n", k.label(), cw, cell(r.start_margins[i], 4), cell(r.result_margins[i], 4),
                 k.isAngle() ? "deg" : std::string(name(u)), r.constraint_met[i] ? "yes" : "NO");
    }
  }
  const std::vector<double> x0 = p.start();
  std::size_t width = 24;
  for (const Variable& v : p.variables) width = std::max(width, v.label.size());
  fmt::print(out, "\n{:<{}} {:>10} {:>10} {:>10} {:>12}   [{}]\n", "coordinate", width, "start", "result", "change", "of range", name(u));
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const Variable& v = p.variables[i];
    const double from = inFileFrame(p.design, v, x0[i]), to = inFileFrame(p.design, v, r.x[i]);
    fmt::print(out, "{:<{}} {:>10} {:>10} {:>+10.3f} {:>11.1f}%\n", v.label, width, cell(from), cell(to), to - from,
               100.0 * std::abs(to - from) / v.halfRange() * (to >= from ? 1.0 : -1.0));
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

int runPareto(const OptimizeArgs& a, const Design& design, const Problem& problem, OptimizeOptions& options) {
  const std::size_t comma = a.pareto.find(',');
  if (comma == std::string::npos) throw io::InputError("--pareto", "", fmt::format("\"{}\" is not A,B (two targets)", a.pareto));
  const int ta = io::targetNamed(problem, a.pareto.substr(0, comma), a.targets, "--pareto");
  const int tb = io::targetNamed(problem, a.pareto.substr(comma + 1), a.targets, "--pareto");
  if (ta == tb) throw io::InputError("--pareto", "", fmt::format("names targets[{}] twice: a front needs two targets", ta));
  io::checkOutputs(givenOutputs({&a.out, &a.json, &a.report, &a.csv}), {a.design, a.targets});
  Progress progress;
  options.progress = [&](const OptimizeProgress& p) {
    progress.show(fmt::format("pareto: {:<36} {:>6} evaluations, {:.2f} s", p.stage, p.evaluations, p.seconds));
  };
  const ParetoFront front = paretoFront(problem, ta, tb, a.points, options);
  progress.finish();
  io::Outputs outputs;
  if (!a.json.empty()) outputs.emplace_back(a.json, io::paretoJson(problem, front));
  if (!a.csv.empty()) outputs.emplace_back(a.csv, io::paretoCsv(problem, front));
  if (!a.report.empty()) outputs.emplace_back(a.report, report::paretoReport(problem, front));
  // --out: the design of the front's point with the best B among those that meet the others.
  if (!a.out.empty()) {
    const ParetoPoint* pick = nullptr;
    const Target& b = problem.targets[tb];
    auto better = [&](const ParetoPoint& x, const ParetoPoint& y) {
      if (b.value) return std::abs(x.b - *b.value) < std::abs(y.b - *b.value);
      return b.max ? x.b < y.b : x.b > y.b;
    };
    for (const ParetoPoint& p : front.points)
      if (p.met && (!pick || better(p, *pick))) pick = &p;
    if (pick) {
      Design out = problem.designAt(pick->x);
      out.name = design.name + " (a point of slasim's Pareto front)";
      outputs.emplace_back(a.out, io::designFileText(out));
    }
  }
  io::writeOutputs(outputs, {a.design, a.targets});
  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  const Target& A = problem.targets[ta];
  const Target& B = problem.targets[tb];
  fmt::print(console, "{}\ntrade-off: {} (A, held) against {} (B, optimised); every other target and constraint held\n", design.name,
             A.label(), B.label());
  fmt::print(console, "A's reachable range: {} to {} {}\n\n", cell(front.a_min, 4), cell(front.a_max, 4), A.ref().unit(design.units));
  fmt::print(console, "{:>5} {:>14} {:>14}  {}\n", "point", fmt::format("A [{}]", A.ref().unit(design.units)),
             fmt::format("B [{}]", B.ref().unit(design.units)), "others met");
  int unmet = 0;
  for (std::size_t k = 0; k < front.points.size(); ++k) {
    const ParetoPoint& p = front.points[k];
    unmet += p.met ? 0 : 1;
    fmt::print(console, "{:>5} {:>14} {:>14}  {}\n", k + 1, cell(p.a, 4), cell(p.b, 4), p.met ? "yes" : "NO");
  }
  fmt::print(console, "{} points in {:.2f} s\n", front.points.size(), front.seconds);
  printWritten(console, outputs);
  std::fflush(console);
  if (unmet > 0) {
    fmt::print(stderr, "not met: {} of {} points miss another target or a constraint\n", unmet, front.points.size());
    return kExitUnmet;
  }
  return kExitOk;
}

int runOptimize(const OptimizeArgs& a) {
  if (api::isVehicleFile(a.design)) {
    if (!a.pareto.empty() || !a.report.empty() || !a.csv.empty())
      throw io::InputError(!a.pareto.empty() ? "--pareto" : !a.report.empty() ? "--report" : "--csv", "",
                           "applies to a design file; a car is optimized with --out and --json");
    return optimizeVehicleFile({a.design, a.targets, a.out, a.json, a.max_evals, a.strict});
  }
  const Design design = loadDesign(a.design, a.strict);
  const Problem problem = io::readProblem(design, a.targets);
  if (a.pareto.empty() && a.out.empty()) throw io::InputError("--out", "", "is required (the new design is written there)");
  if (a.pareto.empty() && !a.csv.empty()) throw io::InputError("--csv", "", "writes a Pareto front: give --pareto A,B");
  // Check the output paths before the search, so that a mistake costs nothing.
  if (a.pareto.empty()) io::checkOutputs(givenOutputs({&a.out, &a.json, &a.report}), {a.design, a.targets});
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
  if (!a.pareto.empty()) return runPareto(a, design, problem, options);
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
      const double short_by = result.robust[j] && t.met(result.result_statistics[j])
                                  ? robustShortfall(t, *result.robust[j])
                                  : t.shortfall(result.result_statistics[j]);
      unmet += fmt::format("{}{} short by {:.4g} {}{}", unmet.empty() ? "" : "; ", t.label(), short_by, t.ref().unit(design.units),
                           result.robust[j] && t.met(result.result_statistics[j]) ? " at its quantile" : "");
    }
    for (std::size_t i = 0; i < problem.constraints.size(); ++i)
      if (!result.constraint_met[i])
        unmet += fmt::format("{}{} violated by {:.4g} {}", unmet.empty() ? "" : "; ", problem.constraints[i].label(),
                             -result.result_margins[i], problem.constraints[i].isAngle() ? "deg" : std::string(name(design.units)));
    fmt::print(stderr, "not met (these {} conflict within the bounds; the best compromise was written): {}\n",
               problem.constraints.empty() ? "targets" : "targets and constraints", unmet);
    return kExitUnmet;
  }
  return kExitOk;
}

}  // namespace

Command addOptimizeCommand(CLI::App& app) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* sub = app.add_subcommand(
      "optimize",
      "Move the hard-point coordinates listed in TARGETS, within their bounds, to meet its targets and\n"
      "packaging constraints (docs/targets-file.md); robust targets are met at a quantile of the build spread.\n"
      "Default mode smallest-change: meet every target while moving the points least (movement relative\n"
      "to each variable's allowed range). least-squares: minimise the weighted, tolerance-scaled misses.\n"
      "Stages: NLopt GN_CRS2_LM global search, NLopt LD_SLSQP with exact gradients, Ceres refinement.\n"
      "Exit status 0 only when every target is met by re-analysis of the result.");
  sub->add_option("DESIGN", a->design, "starting design file (docs/design-file.md), or vehicle file (docs/vehicle.md) with targets on the car")->required();
  sub->add_option("TARGETS", a->targets, "targets file (docs/targets-file.md; see targets/)")->required();
  addOutputOption(*sub, "--out", a->out, "write the new design here (design-file format; with --pareto, the front's best point)");
  addOutputOption(*sub, "--json", a->json, "write the result (targets, movement) as JSON here");
  addOutputOption(*sub, "--report", a->report, "write an HTML report: start vs result curves with target bands, movement");
  sub->add_option("--seed", a->seed, "seed of the global search (same seed, same result)");
  sub->add_option("--max-evals", a->max_evals, "evaluation budget of the global stage")->check(CLI::Range(1, 10000000));
  sub->add_option("--pareto", a->pareto,
                  "trace the trade-off between two targets A,B (index in the file's targets, or metric.statistic):\n"
                  "A held at --points values across its reachable range, B optimised, every other target kept");
  sub->add_option("--points", a->points, "points of a Pareto front (default 10)")->check(CLI::Range(2, 1000));
  addOutputOption(*sub, "--csv", a->csv, "with --pareto: write the front (A, B, met, the moved coordinates) as CSV");
  sub->add_option("--mode", a->mode, "smallest-change (default) or least-squares")
      ->check(CLI::IsMember({"smallest-change", "least-squares"}));
  addStrictFlag(*sub, a->strict);
  return {sub, [a] { return runOptimize(*a); }};
}

}  // namespace slasim::cli
