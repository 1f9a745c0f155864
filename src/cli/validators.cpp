#include <cmath>
#include <string>

#include "cli/commands.hpp"

namespace slasim::cli {

namespace {

// Parses the whole string as a number; NaN when it is not one.
double parseNumber(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    return used == s.size() ? v : NAN;
  } catch (...) {
    return NAN;
  }
}

}  // namespace

const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      const double v = parseNumber(s);
      return std::isfinite(v) ? "" : "must be a finite number, not '" + s + "'";
    },
    "NUMBER");

const CLI::Validator kPositiveFinite(
    [](std::string& s) -> std::string {
      const double v = parseNumber(s);
      return std::isfinite(v) && v > 0.0 ? "" : "must be a positive finite number, not '" + s + "'";
    },
    "POSITIVE");

}  // namespace slasim::cli
