// Reads a targets file (docs/targets-file.md) against a design into a Problem, or throws InputError.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "slasim/targets.hpp"

namespace slasim::io {

Problem readProblem(const Design& design, const std::string& targets_path);
Problem parseProblem(const Design& design, const std::string& text, const std::string& targets_path);
// Targets already parsed (a member of a request body): errors name `label` as the file.
Problem problemFromJson(const Design& design, const nlohmann::json& j, const std::string& label);

// A target named by a user (`optimize --pareto A,B`, the serve API's "pareto"): by its index in
// the targets file's `targets` (0-based, digits only) or its label (metric.statistic, or
// motion.metric.statistic); a label two targets share is ambiguous. Throws InputError(where, "",
// why), `targets_name` naming the targets in the message.
int targetNamed(const Problem& problem, const std::string& given, const std::string& targets_name, const std::string& where);

}  // namespace slasim::io
