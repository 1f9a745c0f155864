// Reads a targets file (docs/targets-file.md) against a design into a Problem, or throws InputError.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "slasim/targets.hpp"
#include "slasim/vehicle_problem.hpp"

namespace slasim::io {

Problem readProblem(const Design& design, const std::string& targets_path);
Problem parseProblem(const Design& design, const std::string& text, const std::string& targets_path);
// Targets already parsed (a member of a request body): errors name `label` as the file.
Problem problemFromJson(const Design& design, const nlohmann::json& j, const std::string& label);

// A targets file read against a vehicle file: variables with an "axle" ("front" | "rear"), targets
// with "motion": "vehicle" on the car's values (docs/vehicle.md).
VehicleProblem readVehicleProblem(const VehicleDesign& vehicle, const std::string& targets_path);

// A target named by a user (`optimize --pareto A,B`, the serve API's "pareto"): by its index in
// the targets file's `targets` (0-based, digits only) or its label (metric.statistic, or
// motion.metric.statistic); a label two targets share is ambiguous. Throws InputError(where, "",
// why), `targets_name` naming the targets in the message.
int targetNamed(const Problem& problem, const std::string& given, const std::string& targets_name, const std::string& where);

}  // namespace slasim::io
