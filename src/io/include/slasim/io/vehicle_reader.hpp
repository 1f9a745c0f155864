// Reads a vehicle file (docs/vehicle-file.md): a front and a rear axle, each a design file's
// path (relative to the vehicle file) or an inline design, the car's weight, CG and tyres, and
// the body motions to run. Throws InputError naming the file and the field.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "slasim/vehicle_design.hpp"

namespace slasim::io {

// Whether parsed JSON is a vehicle file rather than a design file: it has `front` or `rear`.
bool isVehicleJson(const nlohmann::json& j);
// ... a file, by its content (false when it cannot be read or parsed: the design reader says why).
bool isVehicleFile(const std::string& path);

VehicleDesign readVehicle(const std::string& path);
// `base_dir` is where axle paths are resolved from (the vehicle file's folder).
VehicleDesign vehicleFromJson(const nlohmann::json& j, const std::string& label, const std::string& base_dir);

}  // namespace slasim::io
