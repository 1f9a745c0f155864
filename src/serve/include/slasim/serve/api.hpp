// The endpoints of `slasim serve` as plain functions from a request body to a reply: each reads
// its input through the project's strict readers and answers with the project's writers, so that
// the HTTP layer (server.cpp) only routes and the core does every computation. Designs are
// analysed through the facade (slasim/api.hpp), once while they are kept (AnalysisCache).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "slasim/serve/analysis_cache.hpp"
#include "slasim/serve/http_server.hpp"
#include "slasim/serve/optimize_jobs.hpp"
#include "slasim/serve/plots_history.hpp"
#include "slasim/analysis.hpp"
#include "slasim/design.hpp"
#include "slasim/vehicle_design.hpp"

namespace slasim::serve {

using Reply = HttpReply;  // status, body, content type, headers

// What the server was started with.
struct Session {
  Design design;                        // the design opened at start (the page's reference); a car's front axle
  std::string design_path;              // its file, the only one Save writes; empty: the built-in seed
  std::optional<nlohmann::json> targets;  // the --targets file, if given
  std::optional<VehicleDesign> vehicle;   // a vehicle file opened at start: the page edits its axles one at a time
};

class Api {
 public:
  explicit Api(Session session);

  // GET /api/session: the start design (design-file form), whether Save can write, the targets.
  Reply session() const;
  // GET /api/metadata: the registry (every metric, motion and summary value with its words and
  // units), from which the page labels its tables.
  Reply metadata() const;
  // POST /api/analyze: body a design; the analysis as `analyze --json` writes it (with_plots:
  // plus "plots": [{"id", "title", "svg"}] of the design alone).
  Reply analyze(const std::string& body, bool with_plots) const;
  // POST /api/plots: {"design", "reference"?, "targets"?, "since"?}: every plot with the reference
  // as the grey curve, the static values, gains and targets of both, and the time the server
  // took. The page sends the same reference with every edit: its analysis is kept, as the
  // design's is. Each reply is numbered ("plots_id"); a request naming the one the page shows
  // ("since") is sent each plot as the lines that changed (PlotsHistory).
  Reply plots(const std::string& body) const;
  // POST /api/optimize, GET and DELETE /api/optimize/ID.
  Reply startOptimize(const std::string& body);
  Reply optimizeStatus(const std::string& id) const;
  Reply cancelOptimize(const std::string& id);
  // POST /api/sensitivity: {"design", "metrics"?}, as `sensitivity --json`.
  Reply sensitivity(const std::string& body) const;
  // POST /api/scan: {"design", "point", "axis", "from", "to", "steps"?, "metrics"?}.
  Reply scan(const std::string& body) const;
  // POST /api/design-file, /api/report, /api/csv: body a design; the file to download.
  Reply designFile(const std::string& body) const;
  Reply report(const std::string& body) const;
  Reply csv(const std::string& body) const;
  // POST /api/loads: body a design with load cases; reply `slasim loads --json` (docs/loads.md).
  Reply loads(const std::string& body) const;
  // POST /api/save: body a design, written over the file the server was started with.
  Reply save(const std::string& body) const;
  // POST /api/vehicle: {"front": design, "rear": design} of the car the server was started with:
  // its values at ride height (docs/vehicle.md), each with its key, label and unit.
  Reply vehicle(const std::string& body) const;

  // The analyses made and those answered from the cache (for the tests).
  const AnalysisCache& analyses() const { return cache_; }

 private:
  // The whole analysis of `design`, from the cache or made: a motion that binds is bad input
  // naming its field under `prefix` ("design.analysis.travel"), as `analyze` refuses it.
  std::shared_ptr<const Analysed> complete(const Design& design, const std::string& prefix) const;

  Session session_;
  OptimizeJobs jobs_;
  AnalysisCache cache_;
  mutable PlotsHistory history_;
};

}  // namespace slasim::serve
