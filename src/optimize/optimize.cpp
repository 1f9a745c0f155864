#include "slasim/optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include <ceres/ceres.h>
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

  void report(const char* stage) {
    if (stage[0] != '\0') stage_ = stage;
    if (!options_.progress || evaluations_ % 250 != 0) return;
    options_.progress({stage_, evaluations_, best_merit_, seconds()});
  }

  // Stage 1: derivative-free global search within the bounds.
  std::vector<double> global() {
    report("global (NLopt GN_CRS2_LM)");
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
    double f = merit(x.data());
    std::vector<double> best = x;
    double best_f = f;
    try {
      opt.optimize(x, f);
      if (f < best_f) best = x;
    } catch (const std::exception&) {
      // NLopt gives up (roundoff or a forced stop): keep the best point it reported, if any.
      if (opt.last_optimum_value() < best_f) best = x;
    }
    return best;
  }

  // Stage 2 (SmallestChange): least movement subject to the targets, with exact gradients.
  std::vector<double> smallestChange(const std::vector<double>& from) {
    report("local (NLopt LD_SLSQP)");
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
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // SLSQP stopped early (roundoff, or a step into an unassemblable region): x holds its last point.
    }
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
    report("refine (Ceres)");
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
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem, &summary);
    evaluations_ += summary.num_residual_evaluations;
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

  const std::vector<double> global = search.global();
  consider(global);
  if (options.mode == OptimizeMode::SmallestChange) {
    consider(search.smallestChange(x0));
    if (global != x0) consider(search.smallestChange(global));
    consider(search.refine(best, 1e-3));
  } else {
    consider(search.refine(global, 1e-3));
    if (global != x0) consider(search.refine(x0, 1e-3));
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
  return r;
}

}  // namespace slasim
