#include "serve/optimize_jobs.hpp"

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>

#include <nlohmann/json.hpp>

#include "io/analysis_writer.hpp"
#include "io/optimize_writer.hpp"

namespace slasim::serve {

namespace {

constexpr std::size_t kJobsKept = 8;  // finished jobs stay readable for a while, not for ever

using ojson = nlohmann::ordered_json;


}  // namespace

struct OptimizeJobs::Job {
  long id = 0;
  std::atomic<bool> stop{false};
  mutable std::mutex mutex;
  std::condition_variable ended;
  std::string state = "running";  // running | done | failed | cancelled
  std::string stage = "starting";
  int evaluations = 0;
  double best_merit = 0.0;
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

std::optional<std::string> OptimizeJobs::start(Problem problem, OptimizeOptions options, const std::string& mode_name) {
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
  worker_ = std::thread([job, problem = std::move(problem), options = std::move(options), mode_name] {
    std::string result, error;
    bool cancelled = false;
    int evaluations = 0;
    double seconds = 0.0, merit = std::nan("");
    try {
      const OptimizeResult r = optimize(problem, options);
      // As `optimize --json` writes it, plus the new design in the design-file form.
      ojson j = ojson::parse(io::optimizeResultJson(problem, r, mode_name, options.seed));
      Design out = problem.designAt(r.x);
      out.name = problem.design.name + " (optimized by slasim)";
      j["design"] = io::designToJson(out);
      result = io::jsonText(j);
      cancelled = r.cancelled;
      evaluations = r.evaluations;
      seconds = r.seconds;
      if (!r.stages.empty()) merit = r.stages.back().merit_end;  // the search's last word, not its last report
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {  // nothing may escape a thread: it would end the process
      error = "unknown error";
    }
    std::lock_guard<std::mutex> job_lock(job->mutex);
    job->result = std::move(result);
    job->error = std::move(error);
    job->state = !job->error.empty() ? "failed" : cancelled ? "cancelled" : "done";
    if (job->error.empty()) {
      job->stage = job->state;
      job->evaluations = evaluations;
      job->seconds = seconds;
      if (std::isfinite(merit)) job->best_merit = merit;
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
