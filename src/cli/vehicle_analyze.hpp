// `slasim analyze CAR.json`: a vehicle file's analysis (both axles, the car's values, the body's
// motions), with the outputs that apply to a car.
#pragma once

#include <string>

namespace slasim::cli {

struct VehicleOutputs {
  std::string json, csv, report;
};

// Reads, analyses and prints the car; writes the outputs asked for. Returns the exit code.
int analyzeVehicleFile(const std::string& path, const VehicleOutputs& outputs, bool strict);

}  // namespace slasim::cli
