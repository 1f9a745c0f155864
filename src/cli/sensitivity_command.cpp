// slasim sensitivity DESIGN.json [--metrics LIST] [--json OUT] [--csv OUT] [--top N]
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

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
#include "slasim/api.hpp"
#include "slasim/io/number_text.hpp"
#include "slasim/io/vehicle_writer.hpp"
#include "slasim/vehicle_sensitivity.hpp"

namespace slasim::cli {

namespace {

struct SensitivityArgs {
  std::string design, metrics, json, csv, report;
  int top = 5;
  bool strict = false;
};

// A car: each value's largest influences among both axles' coordinates.
int runVehicleSensitivity(const SensitivityArgs& a) {
  if (!a.metrics.empty() || !a.csv.empty() || !a.report.empty())
    throw io::InputError(!a.metrics.empty() ? "--metrics" : !a.csv.empty() ? "--csv" : "--report", "",
                         "applies to a design file; a car's sensitivity covers every vehicle value (--json, --top)");
  const VehicleDesign v = loadVehicle(a.design, a.strict);
  const std::vector<std::string> inputs = vehicleInputs(a.design, v);  // an axle file is never overwritten either
  io::checkOutputs(givenOutputs({&a.json}), inputs);
  Feasibility why = Feasibility::Ok;
  const std::optional<VehicleSensitivity> s = vehicleSensitivity(v, &why);
  if (!s) throw io::InputError(a.design, "", std::string("cannot evaluate the car: ") + std::string(describe(why)));
  io::Outputs outputs;
  if (!a.json.empty()) outputs.emplace_back(a.json, io::vehicleSensitivityJson(v, *s));
  io::writeOutputs(outputs, inputs);
  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  fmt::print(console, "Exact derivatives of the car's values (per {} of each coordinate, file frames), the {} largest of both axles:\n",
             name(v.units), a.top);
  for (std::size_t r = 0; r < s->rows.size(); ++r) {
    struct Entry {
      double d;
      std::string label;
    };
    std::vector<Entry> entries;
    for (int axle = 0; axle < 2; ++axle)
      for (std::size_t i = 0; i < s->coordinates[axle].size(); ++i)
        if (s->jacobian[axle][r][i] != 0.0) entries.push_back({s->jacobian[axle][r][i], std::string(axle == 0 ? "front." : "rear.") + s->coordinates[axle][i].label});
    std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) { return std::abs(x.d) > std::abs(y.d); });
    const VehicleValue value = s->rows[r];
    fmt::print(console, "\n  {} = {} {}\n", info(value).key, io::fixedText(s->values[r], info(value).decimals), unitName(value, v.units));
    for (std::size_t k = 0; k < entries.size() && static_cast<int>(k) < a.top; ++k)
      fmt::print(console, "    {:<40} {:>12} {}/{}\n", entries[k].label, io::fixedText(entries[k].d, 3),
                 unitName(value, v.units), name(v.units));
  }
  printWritten(console, outputs);
  return kExitOk;
}

int runSensitivity(const SensitivityArgs& a) {
  if (api::isVehicleFile(a.design)) return runVehicleSensitivity(a);
  const Design design = loadDesign(a.design, a.strict);
  const std::vector<StatisticRef> statistics =
      a.metrics.empty() ? defaultStatistics(design.vehicle) : io::parseStatisticList(a.metrics, design, "--metrics");
  io::checkOutputs(givenOutputs({&a.json, &a.csv, &a.report}), {a.design});
  Feasibility why = Feasibility::Ok;
  const std::optional<Sensitivity> s = sensitivity(design, statistics, &why);
  if (!s) throw io::InputError(a.design, "", std::string("cannot evaluate the design: ") + std::string(describe(why)));

  io::Outputs outputs;
  if (!a.json.empty()) outputs.emplace_back(a.json, io::sensitivityJson(design, *s));
  if (!a.csv.empty()) outputs.emplace_back(a.csv, io::sensitivityCsv(design, *s));
  if (!a.report.empty()) outputs.emplace_back(a.report, report::sensitivityReport(design, *s));
  io::writeOutputs(outputs, {a.design});
  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;

  fmt::print(console, "{}\nexact derivatives (automatic differentiation) of each statistic with respect to the {} hard-point\n"
             "coordinates ({} frame); the {} most influential of each, largest first (exact zeros left out)\n",
             design.name, s->coordinates.size(), name(design.frame), a.top);
  for (std::size_t i = 0; i < statistics.size(); ++i) {
    const std::vector<double>& row = s->jacobian[i];
    std::vector<std::size_t> order(row.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return std::abs(row[x]) > std::abs(row[y]); });
    fmt::print(console, "\n{} = {:.4f} {}\n", statistics[i].label(), s->values[i] + 0.0, statistics[i].unit(design.units));
    for (int k = 0; k < a.top && k < static_cast<int>(order.size()) && row[order[k]] != 0.0; ++k)
      fmt::print(console, "  {:<24} {:>+12.5f} {}\n", s->coordinates[order[k]], row[order[k]] + 0.0, statistics[i].derivativeUnit(design.units));
  }
  printWritten(console, outputs);
  return kExitOk;
}

}  // namespace

Command addSensitivityCommand(CLI::App& app) {
  auto a = std::make_shared<SensitivityArgs>();
  CLI::App* sub = app.add_subcommand(
      "sensitivity",
      "Exact derivatives of summary statistics with respect to every hard-point coordinate (automatic\n"
      "differentiation through the kinematics, not finite differences), ranked by influence.");
  sub->add_option("DESIGN", a->design, "design file (docs/design-file.md)")->required();
  sub->add_option("--metrics", a->metrics,
                  "statistics to differentiate, metric.statistic separated by commas (e.g. camber.gain,toe.max_abs_change);\n"
                  "default: camber.static, camber.gain, toe.gain, roll_center_height.static and .gain, the anti-features,\n"
                  "caster, kingpin_inclination, scrub_radius, mechanical_trail (static)");
  addOutputOption(*sub, "--json", a->json, "write {units, coordinates, statistics, values, jacobian} (rows = statistics)");
  addOutputOption(*sub, "--csv", a->csv, "write the Jacobian, one row per statistic, one column per coordinate");
  addOutputOption(*sub, "--report", a->report, "write an HTML report: a ranked bar chart of influences per statistic");
  sub->add_option("--top", a->top, "how many coordinates to list per statistic")->check(CLI::Range(1, 30));
  addStrictFlag(*sub, a->strict);
  return {sub, [a] { return runSensitivity(*a); }};
}

}  // namespace slasim::cli
