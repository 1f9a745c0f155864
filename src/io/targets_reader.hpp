// Reads a targets file (docs/targets-file.md) against a design into a Problem, or throws InputError.
#pragma once

#include <string>

#include "slasim/targets.hpp"

namespace slasim::io {

Problem readProblem(const Design& design, const std::string& targets_path);
Problem parseProblem(const Design& design, const std::string& text, const std::string& targets_path);

}  // namespace slasim::io
