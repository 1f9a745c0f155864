// slasim tolerance DESIGN.json --tolerance T [--per-point FILE] [--distribution uniform|normal]
//                  [--samples N] [--seed S] [--json OUT] [--threads N] [--metrics LIST]
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "progress.hpp"
#include "summary_printer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/io/study_inputs.hpp"
#include "slasim/io/study_writer.hpp"
#include "slasim/report/html_report.hpp"

namespace slasim::cli {

namespace {

struct ToleranceArgs {
  std::string design, per_point, distribution = "uniform", json, report, metrics;
  double tolerance = 0.0;
  int samples = 10000;
  std::uint64_t seed = 1;
  int threads = 0;
  bool strict = false;
};

int runTolerance(const ToleranceArgs& a) {
  const Design design = loadDesign(a.design, a.strict);
  const std::vector<StatisticRef> statistics =
      a.metrics.empty() ? defaultStatistics(design.vehicle) : io::parseStatisticList(a.metrics, design, "--metrics");
  // A manufacturing tolerance is a small fraction of the corner: one as large as the wheel is a
  // typo (and 1e308 would overflow every spread computed from it).
  const double radius = makeCorner(design.hardpoints, design.layout).tyre_radius;
  if (a.tolerance > radius)
    throw io::InputError("--tolerance", "", fmt::format("{:g} {} is larger than the wheel itself (its loaded radius is {:g} {})",
                                                        a.tolerance, name(design.units), radius, name(design.units)));
  ToleranceSpec spec;
  spec.tolerance = io::readTolerances(a.tolerance, a.per_point, radius);
  spec.distribution = a.distribution == "normal" ? Distribution::Normal : Distribution::Uniform;
  spec.samples = a.samples;
  spec.seed = a.seed;
  spec.threads = a.threads;
  io::checkOutputs(givenOutputs({&a.json, &a.report}), {a.design, a.per_point});
  Progress progress;
  spec.progress = [&](int done, int total) {
    const int width = 30, filled = total > 0 ? width * done / total : width;
    progress.show(fmt::format("tolerance: [{}{}] {}/{} samples", std::string(filled, '#'), std::string(width - filled, '.'),
                              done, total),
                  done == total);
  };
  ToleranceResult r;
  try {
    r = toleranceStudy(design, statistics, spec);
  } catch (const std::runtime_error& e) {
    throw io::InputError(a.design, "", e.what());
  }
  progress.finish();
  // No non-finite number reaches an output: name the statistic whose spread is not finite.
  for (std::size_t i = 0; i < statistics.size(); ++i) {
    const StatisticSummary& st = r.statistics[i];
    for (double v : {st.nominal, st.mean, st.std, st.linear_std, st.min, st.max, st.p05, st.p95})
      if (!std::isfinite(v))
        throw io::InputError(a.design, "", fmt::format("{} has no finite spread at this tolerance", statistics[i].label()));
  }
  io::Outputs outputs;
  if (!a.json.empty()) outputs.emplace_back(a.json, io::toleranceJson(design, statistics, spec, a.tolerance, r));
  if (!a.report.empty()) outputs.emplace_back(a.report, report::toleranceReport(design, statistics, spec, a.tolerance, r));
  io::writeOutputs(outputs, {a.design, a.per_point});

  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  fmt::print(console, "{}\n{} samples, every coordinate perturbed independently: {} (tolerance {:g} {}{})\n", design.name, r.samples,
             spec.distribution == Distribution::Uniform ? "uniform on ±T" : "normal, sigma = T/3", a.tolerance, name(design.units),
             a.per_point.empty() ? "" : ", per point from " + a.per_point);
  fmt::print(console, "failed: {} of {} samples (cannot assemble {}, degenerate {}, undefined {})\n\n", r.failed, r.samples,
             r.failed_by[static_cast<int>(Feasibility::CannotAssemble)], r.failed_by[static_cast<int>(Feasibility::Degenerate)],
             r.failed_by[static_cast<int>(Feasibility::MetricUndefined)]);
  fmt::print(console, "{:<28} {:>10} {:>10} {:>10} {:>10} {:>8} {:>10} {:>10} {:>10} {:>10}  {}\n", "statistic", "nominal", "mean", "std",
             "linear std", "ratio", "min", "max", "p05", "p95", "unit");
  for (std::size_t i = 0; i < statistics.size(); ++i) {
    const StatisticSummary& s = r.statistics[i];
    // Constant: no coordinate moves it, and its ratio would be 0/0. A linear std of 0 under a
    // spread that is not round-off: the statistic moves at second order only.
    const std::string ratio = s.constant ? "constant" : s.linear_std > 0 ? fmt::format("{:.3f}", s.std / s.linear_std) : "n/a";
    fmt::print(console, "{:<28} {:>10.4f} {:>10.4f} {:>10.5f} {:>10.5f} {:>8} {:>10.4f} {:>10.4f} {:>10.4f} {:>10.4f}  {}\n",
               statistics[i].label(), s.nominal, s.mean, s.std, s.linear_std, ratio, s.min, s.max, s.p05, s.p95,
               statistics[i].unit(design.units));
  }
  fmt::print(console, "\nratio = Monte Carlo std / linear std (from the exact Jacobian): near 1 where the linear estimate holds; "
                      "constant: no coordinate moves the statistic\n");
  printWritten(console, outputs);
  return kExitOk;
}

}  // namespace

Command addToleranceCommand(CLI::App& app) {
  auto a = std::make_shared<ToleranceArgs>();
  CLI::App* sub = app.add_subcommand(
      "tolerance",
      "Monte Carlo of manufacturing tolerance: every hard-point coordinate perturbed independently, the\n"
      "design re-analysed; per statistic the mean, std, min, max, 5th and 95th percentiles beside the linear\n"
      "prediction from the exact Jacobian. Samples that cannot assemble are counted and reported.");
  sub->add_option("DESIGN", a->design, "design file (docs/design-file.md)")->required();
  sub->add_option("--tolerance", a->tolerance, "T in the design's unit: uniform on +-T, or 3 sigma for normal")
      ->required()
      ->check(kPositiveFinite);
  sub->add_option("--per-point", a->per_point,
                  "JSON file of per-point tolerances overriding T: {\"upper_outer\": 0.005, \"tie_rod_inner\": [x, y, z]}");
  sub->add_option("--distribution", a->distribution, "uniform (default) or normal")->check(CLI::IsMember({"uniform", "normal"}));
  sub->add_option("--samples", a->samples, "number of samples (default 10000; at most 10^7, 80 bytes each per statistic)")
      ->check(CLI::Range(1, 10000000));
  sub->add_option("--seed", a->seed, "seed: the same seed gives the same result on any number of threads");
  sub->add_option("--threads", a->threads, "worker threads (default: all cores)")->check(CLI::Range(0, 256));
  addOutputOption(*sub, "--json", a->json, "write {samples, failed, tolerance, distribution, statistics} here");
  addOutputOption(*sub, "--report", a->report, "write an HTML report: histograms with the linear prediction");
  sub->add_option("--metrics", a->metrics, "statistics to study, metric.statistic separated by commas (default as sensitivity)");
  addStrictFlag(*sub, a->strict);
  return {sub, [a] { return runTolerance(*a); }};
}

}  // namespace slasim::cli
