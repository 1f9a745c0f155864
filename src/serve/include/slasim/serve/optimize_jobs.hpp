// Optimize runs in the background for the page: one at a time, on a thread of its own, with
// its progress readable while it runs and a stop that the search polls at every evaluation.
// A job is either optimize(problem, options) or paretoFront(problem, a, b, points, options).
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "slasim/optimize.hpp"
#include "slasim/targets.hpp"

namespace slasim::serve {

// A trade-off front between two of the problem's targets (indices, already checked).
struct ParetoRequest {
  int a = 0, b = 1;
  int points = 10;
};

class OptimizeJobs {
 public:
  OptimizeJobs() = default;
  OptimizeJobs(const OptimizeJobs&) = delete;
  OptimizeJobs& operator=(const OptimizeJobs&) = delete;
  ~OptimizeJobs();  // stops a running search and waits for it

  // Starts optimize(problem, options), or paretoFront when `pareto` is given, and returns the
  // job's id; empty when a job still runs. `options.progress` and `options.should_stop` are the
  // runner's own.
  std::optional<std::string> start(Problem problem, OptimizeOptions options, const std::string& mode_name,
                                   std::optional<ParetoRequest> pareto = std::nullopt);

  // {"job", "state", "progress": {...}, "result": {...} | null, "error"?} as JSON text; empty
  // for an unknown id.
  std::optional<std::string> status(const std::string& id) const;

  // Asks the job to stop and waits up to `wait` for it to end; false for an unknown id.
  bool cancel(const std::string& id, std::chrono::milliseconds wait);

 private:
  struct Job;
  mutable std::mutex mutex_;
  std::map<long, std::shared_ptr<Job>> jobs_;  // the latest few, by id
  std::shared_ptr<Job> running_;               // the one whose thread is (or was last) running
  std::thread worker_;
  long next_id_ = 1;
};

}  // namespace slasim::serve
