#include "slasim/optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <nlopt.hpp>

#include "optimize/constraint_plan.hpp"
#include "slasim/analysis.hpp"

namespace slasim {

namespace {

using optimizer::ConstraintPlan;
using optimizer::makePlan;
constexpr int kStride = 8;  // Jet width: derivatives in chunks of 8 variables

// The plan's constraint values [equalities..., inequalities...] as a Ceres-style functor, so
// one DynamicAutoDiffCostFunction gives both values and exact Jacobians.
struct ConstraintFunctor {
  const Problem* problem;
  const ConstraintPlan* plan;
  template <typename T>
  bool operator()(T const* const* parameters, T* out) const {
    TargetValues<T> v;
    if (evaluateTargets(*problem, parameters[0], v) != Feasibility::Ok) return false;
    optimizer::constraintValues(*plan, v, out, out + plan->equalities);
    return true;
  }
};

// Least-squares residuals of the plan plus a pull of strength `pull` toward `anchor`.
struct ResidualFunctor {
  const Problem* problem;
  const ConstraintPlan* plan;
  std::vector<double> anchor;
  double pull;
  template <typename T>
  bool operator()(T const* const* parameters, T* out) const {
    TargetValues<T> v;
    if (evaluateTargets(*problem, parameters[0], v) != Feasibility::Ok) return false;
    optimizer::residualValues(*plan, v, out);
    const std::size_t m = plan->entries.size();
    for (std::size_t i = 0; i < anchor.size(); ++i) {
      const double half = problem->variables[i].halfRange();
      out[m + i] = (parameters[0][i] - constant<T>(anchor[i])) * constant<T>(pull / half);
    }
    return true;
  }
};

std::string nloptName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "NLOPT_SUCCESS";
    case nlopt::STOPVAL_REACHED: return "NLOPT_STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "NLOPT_FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "NLOPT_XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "NLOPT_MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "NLOPT_MAXTIME_REACHED";
    case nlopt::FAILURE: return "NLOPT_FAILURE";
    case nlopt::INVALID_ARGS: return "NLOPT_INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY: return "NLOPT_OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED: return "NLOPT_ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP: return "NLOPT_FORCED_STOP";
    default: break;
  }
  return "NLOPT_UNKNOWN";
}

std::string nloptMessage(nlopt::result r, const nlopt::opt& opt) {
  switch (r) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "reached the stopping value";
    case nlopt::FTOL_REACHED: return fmt::format("converged: the objective changed by less than {:g}", opt.get_ftol_abs());
    case nlopt::XTOL_REACHED: return fmt::format("converged: the variables changed by less than {:g} relative", opt.get_xtol_rel());
    case nlopt::MAXEVAL_REACHED: return fmt::format("used its budget of {} evaluations", opt.get_maxeval());
    case nlopt::MAXTIME_REACHED: return "used its time budget";
    case nlopt::ROUNDOFF_LIMITED: return "stopped: roundoff errors limit further progress";
    case nlopt::FORCED_STOP: return "stopped on request";
    case nlopt::INVALID_ARGS: return "stopped: invalid arguments (a step left the region where the design can be evaluated)";
    default: break;
  }
  return "stopped: the algorithm failed";
}

// Runs NLopt, mapping its exceptions back to result codes (its C++ API throws for the negative
// ones) so that every stage ends with a code and a message.
nlopt::result runNlopt(nlopt::opt& opt, std::vector<double>& x, double& f) {
  try {
    return opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    return nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;
  } catch (const std::invalid_argument&) {
    return nlopt::INVALID_ARGS;
  } catch (const std::bad_alloc&) {
    return nlopt::OUT_OF_MEMORY;
  } catch (const std::exception&) {
    return nlopt::FAILURE;
  }
}

// Ends a Ceres solve when the caller asks to stop.
class StopCallback : public ceres::IterationCallback {
 public:
  explicit StopCallback(const std::function<bool()>& stop) : stop_(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return stop_ && stop_() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<bool()>& stop_;
};

class Search {
 public:
  Search(const Problem& problem, const OptimizeOptions& options)
      : problem_(problem), options_(options), plan_(makePlan(problem)), x0_(problem.start()),
        started_(std::chrono::steady_clock::now()) {
    constraints_ = std::make_unique<ceres::DynamicAutoDiffCostFunction<ConstraintFunctor, kStride>>(
        new ConstraintFunctor{&problem_, &plan_});
    constraints_->AddParameterBlock(static_cast<int>(x0_.size()));
    constraints_->SetNumResiduals(plan_.equalities + plan_.inequalities);
    for (const Variable& v : problem.variables) {
      lower_.push_back(v.lower);
      upper_.push_back(v.upper);
    }
  }

  int evaluations() const { return evaluations_; }
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count(); }

  double movement(const double* x) const {
    double s = 0.0;
    for (std::size_t i = 0; i < x0_.size(); ++i) {
      const double d = (x[i] - x0_[i]) / problem_.variables[i].halfRange();
      s += d * d;
    }
    return s;
  }

  // Squared violation of the plan at x (equalities squared, inequalities as hinges squared);
  // infinity where the design cannot be evaluated. Optionally with Jacobian (row-major).
  bool constraintsAt(const double* x, std::vector<double>& c, std::vector<double>* jacobian) {
    if (stopRequested()) throw nlopt::forced_stop();  // NLopt's callbacks end the stage with FORCED_STOP
    ++evaluations_;
    report("");
    c.assign(plan_.equalities + plan_.inequalities, 0.0);
    const double* parameters[] = {x};
    double* jacobians[] = {nullptr};
    if (jacobian) {
      jacobian->assign(c.size() * x0_.size(), 0.0);
      jacobians[0] = jacobian->data();
    }
    return constraints_->Evaluate(parameters, c.data(), jacobian ? jacobians : nullptr);
  }

  double violation(const std::vector<double>& c) const {
    double v = 0.0;
    for (int i = 0; i < plan_.equalities; ++i) v += c[i] * c[i];
    for (std::size_t i = plan_.equalities; i < c.size(); ++i) v += c[i] > 0.0 ? c[i] * c[i] : 0.0;
    return v;
  }

  // Merit of the global stage: violation, plus a small movement term that steers the search
  // toward small redesigns (and, in least-squares mode, the tie-break toward the start).
  double merit(const double* x) {
    std::vector<double> c;
    if (!constraintsAt(x, c, nullptr)) return 1e6;
    const double m = violation(c) + 1e-2 * movement(x);
    if (m < best_merit_) best_merit_ = m;
    return m;
  }

  bool stopRequested() {
    if (!stopped_ && options_.should_stop && options_.should_stop()) stopped_ = true;
    return stopped_;
  }
  bool stopped() const { return stopped_; }
  const std::vector<StageSummary>& stages() const { return stages_; }

  // The merit of the global stage at x, without counting it as a search evaluation.
  double meritAt(const std::vector<double>& x) {
    const int e = evaluations_;
    double m = NAN;
    try {
      if (!stopped_) m = merit(x.data());
    } catch (const nlopt::forced_stop&) {
      // a stop was asked for: no merit
    }
    evaluations_ = e;
    return m;
  }

  // Records one stage: call begin() before and end() after it.
  void begin(const char* name, const std::vector<double>& from) {
    report(name);
    StageSummary s;
    s.stage = name;
    s.merit_start = meritAt(from);
    s.evaluations = evaluations_;
    s.seconds = seconds();
    stages_.push_back(s);
  }
  void end(const std::vector<double>& to, const std::string& termination, const std::string& message) {
    StageSummary& s = stages_.back();
    s.evaluations = evaluations_ - s.evaluations;
    s.seconds = seconds() - s.seconds;
    s.merit_end = meritAt(to);
    s.termination = termination;
    s.message = message;
  }

  void report(const char* stage) {
    if (stage[0] != '\0') stage_ = stage;
    if (!options_.progress || evaluations_ % 250 != 0) return;
    options_.progress({stage_, evaluations_, best_merit_, seconds()});
  }

  // Stage 1: derivative-free global search within the bounds.
  std::vector<double> global() {
    begin("global (NLopt GN_CRS2_LM)", x0_);
    nlopt::srand(options_.seed);
    nlopt::opt opt(nlopt::GN_CRS2_LM, static_cast<unsigned>(x0_.size()));
    opt.set_lower_bounds(lower_);
    opt.set_upper_bounds(upper_);
    opt.set_maxeval(options_.max_evaluations);
    opt.set_min_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* self) {
          return static_cast<Search*>(self)->merit(x.data());
        },
        this);
    std::vector<double> x = x0_;
    double f = meritAt(x);
    std::vector<double> best = x;
    const double best_f = f;
    const nlopt::result r = runNlopt(opt, x, f);
    // NLopt leaves its best point in x, also when it gives up early.
    if (opt.last_optimum_value() < best_f) best = x;
    end(best, nloptName(r), nloptMessage(r, opt));
    return best;
  }

  // Stage 2 (SmallestChange): least movement subject to the targets, with exact gradients.
  std::vector<double> smallestChange(const std::vector<double>& from) {
    begin("local (NLopt LD_SLSQP)", from);
    const unsigned n = static_cast<unsigned>(x0_.size());
    nlopt::opt opt(nlopt::LD_SLSQP, n);
    opt.set_lower_bounds(lower_);
    opt.set_upper_bounds(upper_);
    opt.set_maxeval(400);
    opt.set_xtol_rel(1e-12);
    opt.set_ftol_abs(1e-14);
    opt.set_min_objective(
        [](const std::vector<double>& x, std::vector<double>& grad, void* data) {
          const Search& s = *static_cast<Search*>(data);
          for (std::size_t i = 0; i < x.size() && !grad.empty(); ++i) {
            const double half = s.problem_.variables[i].halfRange();
            grad[i] = 2.0 * (x[i] - s.x0_[i]) / (half * half);
          }
          return s.movement(x.data());
        },
        this);
    // SLSQP needs no more equalities than variables: with more, the targets conflict anyway,
    // and each equality becomes the band |c| <= 1/2 (half its tolerance) instead.
    const int e = plan_.equalities, i = plan_.inequalities;
    Block equalities{this, 0, e > static_cast<int>(n)}, inequalities{this, e, false};
    if (e > 0 && !equalities.band) opt.add_equality_mconstraint(blockValues, &equalities, std::vector<double>(e, 1e-9));
    if (e > 0 && equalities.band) opt.add_inequality_mconstraint(blockValues, &equalities, std::vector<double>(2 * e, 1e-9));
    if (i > 0) opt.add_inequality_mconstraint(blockValues, &inequalities, std::vector<double>(i, 1e-9));
    std::vector<double> x = from;
    double f = 0.0;
    // SLSQP may stop early (roundoff, or a step into an unassemblable region): x holds its last point.
    const nlopt::result r = runNlopt(opt, x, f);
    end(x, nloptName(r), nloptMessage(r, opt));
    return x;
  }

  // Rows [offset, offset + m) of the plan's constraints for NLopt, or as a band: each row c as
  // the pair c - 1/2 <= 0 and -c - 1/2 <= 0. All blocks share one evaluation per point.
  struct Block {
    Search* search;
    int offset;
    bool band;
  };

  static void blockValues(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
    const Block& b = *static_cast<Block*>(data);
    Search& s = *b.search;
    s.cachedConstraints(x, n);
    const unsigned sides = b.band ? 2 : 1;
    for (unsigned r = 0; r < m / sides; ++r) {
      const std::size_t row = b.offset + r;
      for (unsigned side = 0; side < sides; ++side) {
        const unsigned out = r * sides + side;
        const double sign = side == 0 ? 1.0 : -1.0;
        result[out] = s.cache_ok_ ? sign * s.cache_c_[row] - (b.band ? 0.5 : 0.0) : 1e3;
        if (grad)
          for (unsigned j = 0; j < n; ++j) grad[out * n + j] = s.cache_ok_ ? sign * s.cache_j_[row * n + j] : 0.0;
      }
    }
  }

  void cachedConstraints(const double* x, unsigned n) {
    if (cache_valid_ && std::equal(x, x + n, cache_x_.begin())) return;
    cache_x_.assign(x, x + n);
    cache_ok_ = constraintsAt(x, cache_c_, &cache_j_);
    cache_valid_ = true;
    if (cache_ok_) {
      const double m = violation(cache_c_) + 1e-2 * movement(x);
      best_merit_ = std::min(best_merit_, m);
    }
  }

  // Stage 3: Ceres least squares from `from`, within the bounds.
  std::vector<double> refine(const std::vector<double>& from, double pull) {
    begin("refine (Ceres Levenberg-Marquardt)", from);
    auto* cost = new ceres::DynamicAutoDiffCostFunction<ResidualFunctor, kStride>(
        new ResidualFunctor{&problem_, &plan_, from, pull});
    cost->AddParameterBlock(static_cast<int>(from.size()));
    cost->SetNumResiduals(static_cast<int>(plan_.entries.size() + from.size()));
    std::vector<double> x = from;
    ceres::Problem problem;
    problem.AddResidualBlock(cost, nullptr, x.data());
    for (std::size_t i = 0; i < x.size(); ++i) {
      problem.SetParameterLowerBound(x.data(), static_cast<int>(i), lower_[i]);
      problem.SetParameterUpperBound(x.data(), static_cast<int>(i), upper_[i]);
    }
    ceres::Solver::Options o;
    o.linear_solver_type = ceres::DENSE_QR;
    o.max_num_iterations = 60;
    o.function_tolerance = 1e-14;
    o.gradient_tolerance = 1e-14;
    o.parameter_tolerance = 1e-14;
    o.num_threads = 1;
    o.logging_type = ceres::SILENT;
    StopCallback stop(options_.should_stop);
    o.callbacks.push_back(&stop);
    std::string invalid;
    if (!o.IsValid(&invalid)) {
      end(from, "INVALID_OPTIONS", invalid);
      return from;
    }
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem, &summary);
    evaluations_ += summary.num_residual_evaluations;
    if (summary.termination_type == ceres::USER_FAILURE) stopped_ = true;
    end(x, ceres::TerminationTypeToString(summary.termination_type), summary.message);
    return x;
  }

  const Problem& problem_;
  const OptimizeOptions& options_;
  ConstraintPlan plan_;
  std::vector<double> x0_, lower_, upper_;
  std::unique_ptr<ceres::DynamicAutoDiffCostFunction<ConstraintFunctor, kStride>> constraints_;
  std::chrono::steady_clock::time_point started_;
  int evaluations_ = 0;
  double best_merit_ = std::numeric_limits<double>::infinity();
  const char* stage_ = "";
  bool stopped_ = false;
  std::vector<StageSummary> stages_;
  bool cache_valid_ = false, cache_ok_ = false;
  std::vector<double> cache_x_, cache_c_, cache_j_;
};

// How good a candidate is, judged by re-analysis: more targets met, then smaller total
// shortfall, then (all met) smaller movement.
struct Verdict {
  int met = 0;
  double shortfall = INFINITY;
  double movement = INFINITY;
  bool betterThan(const Verdict& o) const {
    if (met != o.met) return met > o.met;
    if (std::abs(shortfall - o.shortfall) > 1e-12) return shortfall < o.shortfall;
    return movement < o.movement;
  }
};

}  // namespace

std::vector<double> reanalyseTargets(const Problem& problem, const std::vector<double>& x, bool* assembles) {
  std::vector<double> out(problem.targets.size(), std::numeric_limits<double>::quiet_NaN());
  const Design d = problem.designAt(x);
  if (assembles) *assembles = false;
  if (checkLinkage(d.hardpoints, d.layout)) return out;
  unsigned motions = 0;
  for (const Target& t : problem.targets) motions |= bitOf(t.motion);
  const Analysis a = analyze(d, AnalyzeOptions{0.0, motions});
  for (int m = 0; m < kMotionCount; ++m) {
    const MotionResult* r = a.motion(static_cast<Motion>(m));
    if ((motions & (1u << m)) && (!r || !r->complete())) return out;
  }
  if (!a.heave.complete()) return out;
  if (assembles) *assembles = true;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const Target& t = problem.targets[j];
    if (const std::optional<double> s = a.statistic(t.motion, t.metric, t.statistic, t.window)) out[j] = *s;
  }
  return out;
}

OptimizeResult optimize(const Problem& problem, const OptimizeOptions& options) {
  Search search(problem, options);
  const std::vector<double> x0 = problem.start();

  auto verdictOf = [&](const std::vector<double>& x) {
    const std::vector<double> s = reanalyseTargets(problem, x);
    Verdict v;
    v.shortfall = 0.0;
    for (std::size_t j = 0; j < s.size(); ++j) {
      const Target& t = problem.targets[j];
      if (t.met(s[j])) ++v.met;
      v.shortfall += std::isfinite(s[j]) ? t.shortfall(s[j]) / optimizer::shortfallScale(t) : 1e6;
    }
    v.movement = search.movement(x.data());
    return v;
  };

  std::vector<double> best = x0;
  Verdict best_verdict = verdictOf(x0);
  auto consider = [&](const std::vector<double>& x) {
    const Verdict v = verdictOf(x);
    if (v.betterThan(best_verdict)) {
      best = x;
      best_verdict = v;
    }
  };

  // Each stage runs unless a stop was asked for; the best candidate so far is kept either way.
  const std::vector<double> global = search.global();
  consider(global);
  if (options.mode == OptimizeMode::SmallestChange) {
    if (!search.stopped()) consider(search.smallestChange(x0));
    if (!search.stopped() && global != x0) consider(search.smallestChange(global));
    if (!search.stopped()) consider(search.refine(best, 1e-3));
  } else {
    if (!search.stopped()) consider(search.refine(global, 1e-3));
    if (!search.stopped() && global != x0) consider(search.refine(x0, 1e-3));
  }

  OptimizeResult r;
  r.x = best;
  r.start_statistics = reanalyseTargets(problem, x0);
  r.result_statistics = reanalyseTargets(problem, best, &r.result_assembles);
  r.all_met = true;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    r.start_met.push_back(problem.targets[j].met(r.start_statistics[j]));
    r.met.push_back(problem.targets[j].met(r.result_statistics[j]));
    r.all_met = r.all_met && r.met.back();
  }
  r.movement = std::sqrt(search.movement(best.data()));
  double length = 0.0;
  // Every moved point counts: a linked variable moves each of its points by the same amount.
  for (std::size_t i = 0; i < best.size(); ++i)
    length += (1.0 + problem.variables[i].followers.size()) * (best[i] - x0[i]) * (best[i] - x0[i]);
  r.movement_length = std::sqrt(length);
  r.evaluations = search.evaluations();
  r.seconds = search.seconds();
  r.stages = search.stages();
  r.cancelled = search.stopped();
  return r;
}

bool OptimizeOptions::isValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (max_evaluations < 1) return fail(fmt::format("the evaluation budget must be at least 1, not {}", max_evaluations));
  return true;
}

}  // namespace slasim
