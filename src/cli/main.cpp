// slasim: exact short-long-arm suspension kinematics from the command line.
#include <cstdio>
#include <exception>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "io/input_error.hpp"
#include "io/output_file.hpp"

int main(int argc, char** argv) {
  using namespace slasim::cli;
  CLI::App app{
      "slasim: exact kinematics of short-long-arm (double wishbone) suspensions.\n"
      "Frames and units follow the design file (docs/conventions.md): slasim frame X left, Y up, Z forward,\n"
      "or ISO 8855; lengths in in or mm; angles in degrees; ISO 8855 signs (toe-in positive,\n"
      "negative camber = top of the wheel inboard).",
      "slasim"};
  app.require_subcommand(1);
  // Usage errors on one line, like every other error.
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("error: ") + e.what() + " (see --help)\n"; });
  app.set_version_flag("--version", "slasim 0.1.0");
  const std::vector<Command> commands = {addAnalyzeCommand(app), addOptimizeCommand(app), addSensitivityCommand(app),
                                         addToleranceCommand(app), addScanCommand(app),
                                         addCompareCommand(app),  addServeCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const slasim::io::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const slasim::io::OutputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  return kExitBadInput;
}
