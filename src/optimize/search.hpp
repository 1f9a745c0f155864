// The search's stages over one problem: NLopt's global and local algorithms and Ceres'
// refinement, on the constraint plan, each recorded in a StageSummary.
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "constraint_plan.hpp"
#include "slasim/objective.hpp"
#include "slasim/optimize.hpp"

namespace slasim::optimizer {

inline constexpr int kStride = 8;  // Jet width: derivatives in chunks of 8 variables

// What the local stage minimises instead of the movement: target `target`'s statistic (sign +1),
// its negative (-1), or its squared distance from `value` (a front's B).
struct Objective {
  int target = -1;
  double sign = 1.0;
  std::optional<double> value;
};

// The plan's constraint values [equalities..., inequalities..., objective] as a Ceres-style
// functor (one parameter block), so that its Jet instantiation gives exact Jacobians
// (jetEvaluate in search.cpp).
struct ConstraintFunctor {
  const Problem* problem;
  const ConstraintPlan* plan;
  const Objective* objective;
  template <typename T>
  bool operator()(T const* const* parameters, T* out) const {
    TargetValues<T> v;
    if (evaluateTargets(*problem, parameters[0], v) != Feasibility::Ok) return false;
    constraintValues(*plan, v, out, out + plan->equalities);
    if (objective->target >= 0) {
      const T s = v.statistics[objective->target];
      const T d = objective->value ? s - constant<T>(*objective->value) : s;
      out[plan->equalities + plan->inequalities] = objective->value ? d * d : s * constant<T>(objective->sign);
    }
    return true;
  }
};

class Search {
 public:
  // `skip`: targets left out of the plan (a front's A and B).
  Search(const Problem& problem, const OptimizeOptions& options, const std::vector<int>& skip = {});

  // Stage 1: derivative-free global search within the bounds, from the start.
  std::vector<double> global();
  // Stage 2: least movement (or the objective) subject to the plan, with exact gradients.
  std::vector<double> smallestChange(const std::vector<double>& from);
  // Stage 3: Ceres least squares on the plan from `from`, with a pull of strength `pull` toward it.
  std::vector<double> refine(const std::vector<double>& from, double pull);

  void setObjective(const Objective& o);
  ConstraintPlan& plan() { return plan_; }
  void planChanged() { cache_valid_ = false; }  // after shifts or bounds of the plan change

  double movement(const double* x) const;  // sum(((x - x0) / half_range)^2)
  int evaluations() const { return evaluations_; }
  double seconds() const;
  bool stopped() const { return stopped_; }
  const std::vector<StageSummary>& stages() const { return stages_; }

 private:
  struct Block {
    Search* search;
    int offset;
    bool band;
  };
  static void blockValues(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data);

  bool stopRequested();
  bool constraintsAt(const double* x, std::vector<double>& c, std::vector<double>* jacobian);
  double violation(const std::vector<double>& c) const;
  double merit(const double* x);
  double meritAt(const std::vector<double>& x);
  void cachedConstraints(const double* x, unsigned n);
  void begin(const char* name, const std::vector<double>& from);
  void end(const std::vector<double>& to, const std::string& termination, const std::string& message);
  void report(const char* stage);
  int rows() const { return plan_.equalities + plan_.inequalities + (objective_.target >= 0 ? 1 : 0); }

  const Problem& problem_;
  const OptimizeOptions& options_;
  ConstraintPlan plan_;
  Objective objective_;
  std::vector<double> x0_, lower_, upper_;
  std::chrono::steady_clock::time_point started_;
  int evaluations_ = 0;
  double best_merit_ = 0.0;
  const char* stage_ = "";
  bool stopped_ = false;
  bool measuring_ = false;  // meritAt is evaluating: no stop, no progress report
  std::vector<StageSummary> stages_;
  bool cache_valid_ = false, cache_ok_ = false;
  std::vector<double> cache_x_, cache_c_, cache_j_;
};

}  // namespace slasim::optimizer
