#include "slasim/serve/optimize_jobs.hpp"

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/optimize_writer.hpp"

namespace slasim::serve {

namespace {

constexpr std::size_t kJobsKept = 8;  // finished jobs stay readable for a while, not for ever

using ojson = nlohmann::ordered_json;

// What a finished search leaves for its job's status.
struct Outcome {
  std::string result;  // JSON text
  bool cancelled = false;
  int evaluations = 0;
  double seconds = 0.0;
  double merit = std::nan("");  // the search's last word, not its last report
};

Outcome runOptimize(const Problem& problem, const OptimizeOptions& options, const std::string& mode_name) {
  const OptimizeResult r = optimize(problem, options);
  // As `optimize --json` writes it, plus the new design in the design-file form.
  ojson j = ojson::parse(io::optimizeResultJson(problem, r, mode_name, options.seed));
  Design out = problem.designAt(r.x);
  out.name = problem.design.name + " (optimized by slasim)";
  j["design"] = io::designToJson(out);
  Outcome o;
  o.result = io::jsonText(j);
  o.cancelled = r.cancelled;
  o.evaluations = r.evaluations;
  o.seconds = r.seconds;
  if (!r.stages.empty()) o.merit = r.stages.back().merit_end;
  return o;
}

// The front as `optimize --pareto --json` writes it (every point with its design), plus every
// target's and constraint's value at the start and at each point, so that a page can say which
// of the others a point misses.
std::string frontJson(const Problem& problem, const ParetoFront& front) {
  ojson j = ojson::parse(io::paretoJson(problem, front));
  const Units u = problem.design.units;
  const std::vector<double> x0 = problem.start();
  const std::vector<double> start = reanalyseTargets(problem, x0);
  const std::vector<double> start_margins = constraintMargins(problem, x0);
  auto met = [&](std::size_t t, double v) { return std::isfinite(v) && problem.targets[t].met(v); };
  ojson targets = ojson::array(), constraints = ojson::array();
  for (std::size_t t = 0; t < problem.targets.size(); ++t) {
    const Target& target = problem.targets[t];
    targets.push_back({{"label", target.label()},
                       {"desired", target.desired()},
                       {"unit", target.ref().unit(u)},
                       {"start", io::jsonNumber(start[t])},
                       {"start_met", met(t, start[t])}});
  }
  for (std::size_t c = 0; c < problem.constraints.size(); ++c) {
    const Constraint& k = problem.constraints[c];
    constraints.push_back({{"label", k.label()},
                           {"unit", k.isAngle() ? std::string("deg") : std::string(name(u))},
                           {"start_margin", io::jsonNumber(start_margins[c])},
                           {"start_met", std::isfinite(start_margins[c]) && constraintMet(k, start_margins[c])}});
  }
  ojson& points = j["pareto"]["points"];
  for (std::size_t k = 0; k < front.points.size(); ++k) {
    const std::vector<double> s = reanalyseTargets(problem, front.points[k].x);
    const std::vector<double> m = constraintMargins(problem, front.points[k].x);
    ojson ts = ojson::array(), cs = ojson::array();
    for (std::size_t t = 0; t < s.size(); ++t) ts.push_back({{"result", io::jsonNumber(s[t])}, {"met", met(t, s[t])}});
    for (std::size_t c = 0; c < m.size(); ++c)
      cs.push_back({{"margin", io::jsonNumber(m[c])}, {"met", std::isfinite(m[c]) && constraintMet(problem.constraints[c], m[c])}});
    points[k]["targets"] = ts;
    points[k]["constraints"] = cs;
  }
  j["targets"] = targets;
  j["constraints"] = constraints;
  return io::jsonText(j);
}

}  // namespace

struct OptimizeJobs::Job {
  long id = 0;
  std::atomic<bool> stop{false};
  mutable std::mutex mutex;
  std::condition_variable ended;
  std::string state = "running";  // running | done | failed | cancelled
  std::string stage = "starting";
  int evaluations = 0;
  double best_merit = std::nan("");  // null until the search has evaluated its start point
  double seconds = 0.0;
  std::string result;  // the result as JSON text, once done or cancelled
  std::string error;   // why it failed
};

OptimizeJobs::~OptimizeJobs() {
  std::shared_ptr<Job> job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job = running_;
  }
  if (job) job->stop = true;
  if (worker_.joinable()) worker_.join();
}

std::optional<std::string> OptimizeJobs::start(Problem problem, OptimizeOptions options, const std::string& mode_name,
                                               std::optional<ParetoRequest> pareto) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_) {
    std::lock_guard<std::mutex> job_lock(running_->mutex);
    if (running_->state == "running") return std::nullopt;
  }
  if (worker_.joinable()) worker_.join();  // the last job has ended: its thread is finishing

  auto job = std::make_shared<Job>();
  job->id = next_id_++;
  jobs_[job->id] = job;
  while (jobs_.size() > kJobsKept) jobs_.erase(jobs_.begin());
  running_ = job;

  options.progress = [job](const OptimizeProgress& p) {
    std::lock_guard<std::mutex> job_lock(job->mutex);
    job->stage = p.stage;
    job->evaluations = p.evaluations;
    job->best_merit = p.best_merit;
    job->seconds = p.seconds;
  };
  options.should_stop = [job] { return job->stop.load(std::memory_order_relaxed); };
  worker_ = std::thread([job, problem = std::move(problem), options = std::move(options), mode_name, pareto] {
    Outcome o;
    std::string error;
    try {
      if (pareto) {
        const ParetoFront front = paretoFront(problem, pareto->a, pareto->b, pareto->points, options);
        o.cancelled = front.cancelled;
        o.result = frontJson(problem, front);  // a cancelled front: the points reached
        for (const StageSummary& s : front.stages) o.evaluations += s.evaluations;
        o.seconds = front.seconds;
        if (!front.stages.empty()) o.merit = front.stages.back().merit_end;
      } else {
        o = runOptimize(problem, options, mode_name);
      }
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {  // nothing may escape a thread: it would end the process
      error = "unknown error";
    }
    std::lock_guard<std::mutex> job_lock(job->mutex);
    job->result = std::move(o.result);
    job->error = std::move(error);
    job->state = !job->error.empty() ? "failed" : o.cancelled ? "cancelled" : "done";
    if (job->error.empty()) {
      job->stage = job->state;
      job->evaluations = o.evaluations;
      job->seconds = o.seconds;
      if (std::isfinite(o.merit)) job->best_merit = o.merit;
    }
    job->ended.notify_all();
  });
  return std::to_string(job->id);
}

namespace {

long idOf(const std::string& id) {
  if (id.empty() || id.size() > 12 || id.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(id);
}

}  // namespace

std::optional<std::string> OptimizeJobs::status(const std::string& id) const {
  std::shared_ptr<Job> job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = jobs_.find(idOf(id));
    if (it == jobs_.end()) return std::nullopt;
    job = it->second;
  }
  std::lock_guard<std::mutex> job_lock(job->mutex);
  ojson j = {{"job", std::to_string(job->id)},
             {"state", job->state},
             {"progress", {{"stage", job->stage}, {"evaluations", job->evaluations}, {"best_merit", io::jsonNumber(job->best_merit)},
                           {"seconds", io::jsonNumber(job->seconds)}}}};
  j["result"] = job->result.empty() ? ojson(nullptr) : ojson::parse(job->result);
  if (!job->error.empty()) j["error"] = job->error;
  return io::jsonText(j);
}

bool OptimizeJobs::cancel(const std::string& id, std::chrono::milliseconds wait) {
  std::shared_ptr<Job> job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = jobs_.find(idOf(id));
    if (it == jobs_.end()) return false;
    job = it->second;
  }
  job->stop = true;
  std::unique_lock<std::mutex> job_lock(job->mutex);
  job->ended.wait_for(job_lock, wait, [&] { return job->state != "running"; });
  return true;
}

}  // namespace slasim::serve
