#include "design_loading.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "slasim/api.hpp"
#include "slasim/plausibility.hpp"

namespace slasim::cli {

void addStrictFlag(CLI::App& sub, bool& strict) {
  sub.add_flag("--strict", strict, "treat the design's plausibility warnings (suspicious sizes, a brake bias of 0.65, ...) as errors");
}

Design loadDesign(const std::string& path, bool strict, const std::vector<DesignOverride>& overrides) {
  api::CheckedDesign read = api::readDesign(path);
  Design d = std::move(read.design);
  for (const DesignOverride& o : overrides) o.apply(d);
  // An option's value is checked with the design's own: its findings are the design's anew.
  const std::vector<Finding> findings = overrides.empty() ? std::move(read.warnings) : checkPlausibility(d);
  for (const Finding& f : findings) {
    std::string file = path, field = f.field;
    bool overridden = false;
    for (const DesignOverride& o : overrides)
      if (o.field == f.field) {
        file = o.option;
        field.clear();
        overridden = true;
      }
    // The reader refused the file's own errors; an option's value is checked here.
    if (f.error && overridden) throw io::InputError(file, field, f.message);
    if (f.error) continue;
    if (strict) throw io::InputError(file, field, f.message + " (a warning, an error with --strict)");
    fmt::print(stderr, "warning: {}\n", io::InputError(file, field, f.message).what());
  }
  return d;
}

void printVehicleWarnings(const std::vector<VehicleFinding>& findings, bool strict) {
  for (const VehicleFinding& f : findings) {
    if (strict) throw io::InputError(f.file, f.field, f.message + " (a warning, an error with --strict)");
    fmt::print(stderr, "warning: {}\n", io::InputError(f.file, f.field, f.message).what());
  }
}

VehicleDesign loadVehicle(const std::string& path, bool strict) {
  api::CheckedVehicle read = api::readVehicle(path);
  printVehicleWarnings(read.warnings, strict);
  return std::move(read.vehicle);
}

std::vector<std::string> vehicleInputs(const std::string& path, const VehicleDesign& v) {
  std::vector<std::string> inputs = {path};
  for (Axle axle : {Axle::Front, Axle::Rear})
    if (v.source(axle).prefix.empty()) inputs.push_back(v.source(axle).file);
  return inputs;
}

}  // namespace slasim::cli
