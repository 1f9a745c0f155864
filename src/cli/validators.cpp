#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "commands.hpp"

namespace slasim::cli {

namespace {

// Parses the whole string as a number; NaN when it is not one. strtod, not stod: stod refuses
// a number below the smallest normal double (2e-308) as out of range, which would call a tiny
// positive number not positive; whether it is plausible is for the option's own check to say.
double parseNumber(const std::string& s) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return NAN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? v : NAN;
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

CLI::Option* addOutputOption(CLI::App& command, const std::string& name, std::string& path, const std::string& help) {
  static const CLI::Validator not_empty(
      [](std::string& s) -> std::string { return s.empty() ? "is empty: give a file, or - for standard output" : ""; }, "PATH");
  return command.add_option(name, path, help)->check(not_empty);
}

}  // namespace slasim::cli
