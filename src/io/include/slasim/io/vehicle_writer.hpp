// A car's analysis as files: JSON (both axles' analyses as `analyze --json` writes them, and the
// `vehicle` block: the car's values and the body motions with all four wheels) and CSV (one row
// per position of every body motion). docs/output-files.md.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "slasim/vehicle_analysis.hpp"

namespace slasim::io {

nlohmann::ordered_json vehicleToJson(const VehicleDesign& v, const VehicleAnalysis& a);
std::string vehicleJson(const VehicleDesign& v, const VehicleAnalysis& a);
std::string vehicleCsv(const VehicleDesign& v, const VehicleAnalysis& a);

}  // namespace slasim::io
