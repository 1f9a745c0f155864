// Reading a command's design file: strict parsing, then the plausibility warnings on stderr
// (one line each), or as errors with --strict.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "slasim/design.hpp"
#include "slasim/plausibility.hpp"
#include "slasim/vehicle_design.hpp"

namespace slasim::cli {

// Adds --strict to a subcommand; `strict` is set when given.
void addStrictFlag(CLI::App& sub, bool& strict);

// A design-file value replaced by a command-line option (--travel for analysis.travel): the
// design is checked with the option's value, and a warning about it names the option.
struct DesignOverride {
  std::string field;   // "analysis.travel"
  std::string option;  // "--travel"
  std::function<void(Design&)> apply;
};

// Reads the design and applies `overrides`; prints each plausibility warning as
// "warning: FILE: FIELD: MESSAGE" on stderr, or with `strict` throws the first as an InputError.
Design loadDesign(const std::string& path, bool strict, const std::vector<DesignOverride>& overrides = {});

// The same for a vehicle file: prints each warning of the car (or of an axle, naming its own file)
// as "warning: FILE: FIELD: MESSAGE", or with `strict` throws the first as an InputError.
void printVehicleWarnings(const std::vector<VehicleFinding>& findings, bool strict);
VehicleDesign loadVehicle(const std::string& path, bool strict);

// The files a car is read from, which no output may overwrite: the vehicle file and each axle
// given by a path of its own.
std::vector<std::string> vehicleInputs(const std::string& path, const VehicleDesign& v);

}  // namespace slasim::cli
