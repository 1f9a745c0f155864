#include "vehicle_optimize.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "slasim/api.hpp"
#include "slasim/io/number_text.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/io/vehicle_writer.hpp"
#include "slasim/vehicle_optimize.hpp"

namespace slasim::cli {

int optimizeVehicleFile(const VehicleOptimizeArgs& a) {
  const VehicleDesign car = loadVehicle(a.vehicle, a.strict);
  const VehicleProblem problem = io::readVehicleProblem(car, a.targets);
  if (a.out.empty()) throw io::InputError("--out", "", "is required (the new vehicle file is written there)");
  std::vector<std::string> inputs = vehicleInputs(a.vehicle, car);
  inputs.push_back(a.targets);
  io::checkOutputs(givenOutputs({&a.out, &a.json}), inputs);
  VehicleOptimizeOptions options;
  options.max_evaluations = a.max_evals;
  const VehicleOptimizeResult r = optimizeVehicle(problem, options);
  if (r.feasibility != Feasibility::Ok) throw io::InputError(a.vehicle, "", r.termination);

  VehicleDesign out = problem.vehicleAt(r.x);
  out.name = car.name + " (optimized by slasim)";
  io::Outputs outputs = {{a.out, io::vehicleFileText(out)}};
  if (!a.json.empty()) outputs.emplace_back(a.json, io::vehicleOptimizeJson(problem, r));
  io::writeOutputs(outputs, inputs);

  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  fmt::print(console, "optimize {}: {} ({} evaluations, {:.2f} s)\n", car.name, r.termination, r.evaluations, r.seconds);
  fmt::print(console, "\n{:<30} {:>16} {:>12} {:>12}  {:<12} {}\n", "target", "desired", "start", "result", "unit", "met");
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const VehicleTarget& t = problem.targets[j];
    fmt::print(console, "{:<30} {:>16} {:>12} {:>12}  {:<12} {}\n", t.label(), t.goal.desired(), io::fixedText(r.start_values[j], 3),
               io::fixedText(r.result_values[j], 3), unitName(t.value, car.units),
               r.met[j] ? "yes" : fmt::format("NO (short by {:.4g})", t.goal.shortfall(r.result_values[j])));
  }
  fmt::print(console, "\n{:<36} {:>12} {:>12}\n", "variable", "start", "result");
  std::size_t k = 0;
  for (int axle = 0; axle < 2; ++axle) {
    const Design& d = axle == 0 ? car.front : car.rear;
    for (const Variable& v : problem.variables[axle]) {
      fmt::print(console, "{:<36} {:>12} {:>12}\n", v.label, io::fixedText(inFileFrame(d, v, r.start[k]), 4),
                 io::fixedText(inFileFrame(d, v, r.x[k]), 4));
      ++k;
    }
  }
  if (!outputs.empty()) {
    fmt::print(console, "\n");
    for (const auto& [path, content] : outputs) fmt::print(console, "wrote {}\n", path == "-" ? "standard output" : path);
  }
  return r.all_met ? kExitOk : kExitUnmet;
}

}  // namespace slasim::cli
