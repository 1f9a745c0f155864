// slasim serve [DESIGN.json] [--targets T.json] [--port N] [--host H]
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "slasim/api.hpp"
#include "slasim/io/json_reader.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/serve/api.hpp"
#include "slasim/serve/assets.hpp"
#include "slasim/serve/server.hpp"
#include "slasim/analysis.hpp"

namespace slasim::cli {

namespace {

struct ServeArgs {
  std::string design, targets, host = "127.0.0.1";
  int port = 8765;
};

int runServe(const ServeArgs& a, const CLI::App& sub) {
  serve::Session session;
  const std::string label = a.design.empty() ? "fsae_baseline.json (built in)" : a.design;
  // A design file is read as every command reads it, its plausibility warnings on stderr.
  if (!a.design.empty() && api::isVehicleFile(a.design)) {
    // A car: the page edits its axles one at a time, the front first, and shows the car's values.
    // Save writes design files only; a car's edits are downloaded (or optimized with `optimize`).
    VehicleDesign vehicle = loadVehicle(a.design, false);
    api::requireWholeBodyMotions(vehicle, api::analyzeVehicle(vehicle));
    session.design = vehicle.front;
    session.vehicle = std::move(vehicle);
  } else {
    session.design = a.design.empty() ? api::parseDesign(serve::seedDesignText(), label).design : loadDesign(a.design, false);
    session.design_path = a.design;
  }
  // The start design is every plot's reference: it must analyse, as for `analyze`.
  const Analysis start = api::analyze(session.design);
  api::requireWholeMotions(label, session.design, start, "analysis.travel");
  if (!a.targets.empty()) {
    io::readProblem(session.design, a.targets);  // refused here, before the page shows it
    session.targets = io::parseJsonFile(a.targets);
  }

  serve::ServeOptions options;
  options.host = a.host;
  options.host_given = sub.count("--host") > 0;
  options.port = a.port;
  serve::Api api(std::move(session));
  serve::serve(api, options, [](const std::string& url) {
    // Scripts and tests read the port from this line (with --port 0), so it goes out at once.
    fmt::print("slasim serve: {}\n", url);
    std::fflush(stdout);
    fmt::print(stderr, "serving until interrupted (Ctrl+C)\n");
  });
  return kExitOk;
}

}  // namespace

Command addServeCommand(CLI::App& app) {
  auto a = std::make_shared<ServeArgs>();
  CLI::App* sub = app.add_subcommand(
      "serve",
      "Open a design in the browser: a local web page (docs/serve-api.md) with the hard points as a table and\n"
      "in front, side and top views to drag, every plot redrawn as you edit (the start design in grey),\n"
      "targets, optimize, sensitivity and scans. Listens on 127.0.0.1 only, unless --host says otherwise.\n"
      "Save writes back to DESIGN only when asked; without DESIGN the seed baseline opens.");
  sub->add_option("DESIGN", a->design, "design file to open (docs/design-file.md), or a vehicle file (docs/vehicle.md: the page edits its axles one at a time); default: the built-in examples/fsae_baseline.json");
  sub->add_option("--targets", a->targets, "targets file to show and optimize against (docs/targets-file.md; see targets/)");
  sub->add_option("--port", a->port, "TCP port (default 8765); 0 picks a free one (the URL line says which)")
      ->check(CLI::Range(0, 65535));
  sub->add_option("--host", a->host, "address to listen on (default 127.0.0.1); the page answers to this name as well")
      ->check(CLI::Validator(
          [](std::string& host) {
            // An empty name would listen on whatever the resolver picks and print "http://:PORT/".
            return host.empty() ? std::string("must name an address or host name (127.0.0.1, ::1, localhost)") : std::string();
          },
          "ADDRESS"));
  return {sub, [a, sub] { return runServe(*a, *sub); }};
}

}  // namespace slasim::cli
