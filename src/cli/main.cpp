// slasim: exact short-long-arm suspension kinematics from the command line.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/output_file.hpp"

namespace {

// One error line on stderr. Not fmt::print, which throws when stderr cannot be written (2>
// /dev/full): the exit status is all that is left to say so.
void printError(const char* what) { std::fprintf(stderr, "error: %s\n", what); }

// The console summary goes through stdio, whose write errors show only when its buffer is
// flushed (or as an exception from fmt::print midway): `slasim analyze d.json > FILE` on a full
// disk must not exit 0 with an empty FILE. Returns the errno of the failure, or 0.
int consoleFailure() {
  errno = 0;
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) || std::fflush(stderr) != 0 || std::ferror(stderr);
  return failed ? (errno != 0 ? errno : EIO) : 0;
}

int consoleError(int e) {
  printError(fmt::format("cannot write the console output: {}", std::strerror(e)).c_str());
  return slasim::cli::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace slasim::cli;
  // Before anything is written: a SIGINT or SIGTERM then removes the temporary files of the
  // outputs being written, instead of leaving them beside the outputs.
  slasim::io::removeTemporariesOnSignal();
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
                                         addCompareCommand(app),  addLoadsCommand(app),
                                         addServeCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (const int failed = consoleFailure()) return consoleError(failed);  // --help > /dev/full
    return code == 0 ? 0 : kExitBadInput;
  }
  int code = kExitBadInput;
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) {
        code = c.run();
        break;
      }
  } catch (const std::exception& e) {
    // InputError, OutputError, or anything else: one line, bad input. A console that failed
    // midway says so below instead.
    if (const int failed = consoleFailure()) {
      const auto* thrown = dynamic_cast<const std::system_error*>(&e);  // fmt::print's, with the errno
      return consoleError(thrown ? thrown->code().value() : failed);
    }
    printError(e.what());
    return kExitBadInput;
  }
  if (const int failed = consoleFailure()) return consoleError(failed);
  return code;
}
