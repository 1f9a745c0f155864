// A car's analysis as files: JSON (both axles' analyses as `analyze --json` writes them, and the
// `vehicle` block: the car's values and the body motions with all four wheels) and CSV (one row
// per position of every body motion). docs/output-files.md.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "slasim/vehicle_analysis.hpp"
#include "slasim/vehicle_optimize.hpp"
#include "slasim/vehicle_sensitivity.hpp"

namespace slasim::io {

nlohmann::ordered_json vehicleToJson(const VehicleDesign& v, const VehicleAnalysis& a);
std::string vehicleJson(const VehicleDesign& v, const VehicleAnalysis& a);
std::string vehicleCsv(const VehicleDesign& v, const VehicleAnalysis& a);

// The car as a vehicle file, both axles inline (each in its own frame and side): what
// `optimize CAR.json --out NEW.json` writes, read back by the vehicle reader to the same car.
std::string vehicleFileText(const VehicleDesign& v);

// The car's values' derivatives by every coordinate of both axles (`sensitivity CAR.json --json`):
// per value, its value and unit, and per axle each coordinate's derivative (file frame).
std::string vehicleSensitivityJson(const VehicleDesign& v, const VehicleSensitivity& s);

// The result of optimizing a car: each target's start and result, each variable's, why it stopped.
std::string vehicleOptimizeJson(const VehicleProblem& p, const VehicleOptimizeResult& r);

}  // namespace slasim::io
