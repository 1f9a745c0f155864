// Reading a command's design file: strict parsing, then the plausibility warnings on stderr
// (one line each), or as errors with --strict.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "slasim/design.hpp"

namespace slasim::cli {

// Adds --strict to a subcommand; `strict` is set when given.
void addStrictFlag(CLI::App& sub, bool& strict);

// Reads the design; prints each plausibility warning as "warning: FILE: FIELD: MESSAGE" on
// stderr, or with `strict` throws the first as an InputError.
Design loadDesign(const std::string& path, bool strict);

}  // namespace slasim::cli
