// The subcommands of the slasim executable: each registers its options on the CLI11 app and
// returns the action to run once the arguments are parsed.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace slasim::cli {

using Action = std::function<int()>;

struct Command {
  CLI::App* app;  // the subcommand
  Action run;     // runs it once the arguments are parsed; returns the exit code
};

// Exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitUnmet = 1;     // ran, but the result falls short (targets or constraints unmet)
inline constexpr int kExitBadInput = 2;  // bad input or arguments: nothing was written

// Option checks that, unlike CLI11's PositiveNumber, refuse NaN and infinities.
extern const CLI::Validator kFinite;          // a finite number
extern const CLI::Validator kPositiveFinite;  // a finite number > 0

// Adds an output-file option to a command: its path may be "-" (standard output) and is never
// empty (an empty one would read as "not given" and the command would write nothing).
CLI::Option* addOutputOption(CLI::App& command, const std::string& name, std::string& path, const std::string& help);

// The output paths given among a command's output options (an option not given is empty), for
// io::checkOutputs before the work starts.
inline std::vector<std::string> givenOutputs(const std::vector<const std::string*>& options) {
  std::vector<std::string> given;
  for (const std::string* o : options)
    if (!o->empty()) given.push_back(*o);
  return given;
}

Command addAnalyzeCommand(CLI::App& app);
Command addOptimizeCommand(CLI::App& app);
Command addSensitivityCommand(CLI::App& app);
Command addToleranceCommand(CLI::App& app);
Command addScanCommand(CLI::App& app);
Command addServeCommand(CLI::App& app);
Command addCompareCommand(CLI::App& app);
Command addLoadsCommand(CLI::App& app);

}  // namespace slasim::cli
