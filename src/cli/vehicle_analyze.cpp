#include "vehicle_analyze.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "summary_printer.hpp"
#include "slasim/api.hpp"
#include "slasim/io/number_text.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/io/vehicle_writer.hpp"
#include "slasim/report/html_report.hpp"

namespace slasim::cli {

namespace {

// The car's values, one per line with its unit.
void printVehicleValues(std::FILE* out, const VehicleDesign& v, const VehicleAnalysis& a) {
  const VehicleParameters& p = v.vehicle;
  const std::string len(name(v.units));
  fmt::print(out, "\n== The car: {} ==\n", v.name);
  fmt::print(out, "wheelbase {:g} {}, weight {:g} {} ({:g} % front), CG {:g} {} high and {:.3f} {} behind the front axle\n", p.wheelbase, len,
             p.weight, v.units == Units::Inch ? "lbf" : "N", p.weight_front, p.cg_height, len, p.a(), len);
  fmt::print(out, "tyres {}, brake bias {:g} % front\n",
             p.tyre_rate ? fmt::format("{:g} {}", *p.tyre_rate, unitName(Quantity::Stiffness, v.units)) : std::string("rigid"),
             p.brake_bias_front.value_or(0.0));
  if (!a.values) return;
  std::size_t width = 0;
  for (const VehicleValueInfo& i : kVehicleValueInfo) width = std::max(width, i.label.size());
  for (const VehicleValueInfo& i : kVehicleValueInfo) {
    const std::optional<double> x = a.values->get(i.value);
    if (!x && (i.value == VehicleValue::AntiDive || i.value == VehicleValue::AntiSquat || i.value == VehicleValue::AntiLift)) continue;
    std::string line = fmt::format("  {:<{}}  {:>12} {}", i.label, width, x ? io::fixedText(*x, i.decimals) : std::string("n/a"),
                                   unitName(i.value, v.units));
    if (x && i.unit == VehicleUnit::Quantity)
      if (const auto customary = customaryUnit(i.quantity, v.units))
        line += fmt::format("  ({} {})", io::fixedText(*x * customary->factor, 1), customary->name);
    fmt::print(out, "{}\n", line);
  }
}

// Each body motion's ends: every wheel's travel there.
void printBodyMotions(std::FILE* out, const VehicleDesign& v, const VehicleAnalysis& a) {
  const std::string len(name(v.units));
  fmt::print(out, "\nBody motions (wheel travel, {}; + jounce):\n", len);
  fmt::print(out, "  {:<34} {:>11} {:>11} {:>11} {:>11}\n", "position", "front_left", "front_right", "rear_left", "rear_right");
  auto row = [&](const std::string& label, const BodyPosition& p) {
    fmt::print(out, "  {:<34}", label);
    for (const WheelPosition& w : p.wheels) fmt::print(out, " {:>11}", formatNumber(w.travel, 3));
    fmt::print(out, "\n");
  };
  for (const BodyMotionResult& r : a.body) {
    if (r.positions.empty()) continue;
    const std::string unit = r.kind == BodyMotionKind::Heave ? len : "deg";
    row(fmt::format("{} {:+g} {}", r.name, r.positions.front().at, unit), r.positions.front());
    row(fmt::format("{} {:+g} {}", r.name, r.positions.back().at, unit), r.positions.back());
  }
  for (const BodyMotionResult& r : a.motions)
    if (!r.positions.empty()) row(fmt::format("{} (last step)", r.name), r.positions.back());
}

}  // namespace

int analyzeVehicleFile(const std::string& path, const VehicleOutputs& o, bool strict) {
  const VehicleDesign v = loadVehicle(path, strict);
  const std::vector<std::string> inputs = vehicleInputs(path, v);
  io::checkOutputs(givenOutputs({&o.json, &o.csv, &o.report}), inputs);
  const VehicleAnalysis analysis = api::analyzeVehicle(v);
  api::requireWholeBodyMotions(v, analysis);
  printVehicleWarnings(api::vehicleWarnings(v, analysis), strict);

  io::Outputs outputs;
  if (!o.json.empty()) outputs.emplace_back(o.json, api::vehicleJson(v, analysis));
  if (!o.csv.empty()) outputs.emplace_back(o.csv, io::vehicleCsv(v, analysis));
  if (!o.report.empty()) outputs.emplace_back(o.report, report::vehicleReport(v, analysis));
  io::writeOutputs(outputs, inputs);

  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  fmt::print(console, "== Front axle: {} ==\n", v.source(Axle::Front).given);
  printAnalysisSummary(console, v.front, analysis.front);
  fmt::print(console, "\n== Rear axle: {} ==\n", v.source(Axle::Rear).given);
  printAnalysisSummary(console, v.rear, analysis.rear);
  printVehicleValues(console, v, analysis);
  printBodyMotions(console, v, analysis);
  printWritten(console, outputs);
  return kExitOk;
}

}  // namespace slasim::cli
