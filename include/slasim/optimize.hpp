// slasim optimize: move chosen hard-point coordinates, within their bounds, to meet targets.
//
// Stages (deterministic for a given seed):
//  1. global, derivative-free: NLopt GN_CRS2_LM (controlled random search with local mutation)
//     over the bounds, on a merit function (squared constraint violations plus a small
//     movement term), for a budget of evaluations;
//  2. local: NLopt LD_SLSQP with exact gradients (Jets through the kinematics), from the start
//     design and from the global stage's best point. In SmallestChange mode it minimises the
//     movement sum(((x - x0) / half_range)^2) subject to every target as a constraint: value
//     targets as equalities, min/max targets as inequalities tightened by a margin, and
//     max_abs_change / min / max targets as one inequality per sweep position (smooth, where
//     the extreme itself is not). In LeastSquares mode this stage is skipped;
//  3. Ceres: Levenberg-Marquardt on the same targets as least-squares residuals (value targets
//     (s - value) / tolerance, min/max targets as hinges, weights applied), with automatic
//     derivatives and the bounds, from the best point so far, plus a small pull toward it.
// The result is then re-analysed from scratch and each target is judged on that.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "slasim/targets.hpp"

namespace slasim {

enum class OptimizeMode {
  SmallestChange,  // meet every target while moving the hard points least (default)
  LeastSquares,    // minimise the weighted sum of squared, tolerance-scaled target misses
};

struct OptimizeProgress {
  const char* stage;
  int evaluations;
  double best_merit;  // squared normalised violation of the best point so far (+ movement)
  double seconds;
};

struct OptimizeOptions {
  OptimizeMode mode = OptimizeMode::SmallestChange;
  unsigned seed = 1;
  int max_evaluations = 3000;  // budget of the global stage
  std::function<void(const OptimizeProgress&)> progress;  // called every 250 evaluations or so
  std::function<bool()> should_stop;  // polled at every evaluation: true ends the search early

  // Checked before any work (as Ceres' Solver::Options::IsValid): false with the reason.
  bool isValid(std::string* why) const;
};

// What one stage of the search did and why it stopped (as Ceres' Solver::Summary).
struct StageSummary {
  std::string stage;         // "global (NLopt GN_CRS2_LM)"
  double merit_start = 0.0;  // merit (squared normalised violation + movement term) at its start point
  double merit_end = 0.0;    // ... and at the point it returned
  int evaluations = 0;
  double seconds = 0.0;
  std::string termination;   // NLopt's result code ("NLOPT_MAXEVAL_REACHED") or Ceres' termination type
  std::string message;       // why, in words
};

struct OptimizeResult {
  std::vector<double> x;                  // the variables of the result
  std::vector<double> start_statistics;   // per target, by re-analysis of the start design
  std::vector<double> result_statistics;  // per target, by re-analysis of the result (NaN: undefined)
  std::vector<bool> start_met, met;
  bool all_met = false;
  bool result_assembles = false;  // the result design assembles over the whole travel
  double movement = 0.0;          // sqrt(sum(((x - x0) / half_range)^2))
  double movement_length = 0.0;   // sqrt of the sum of every moved point's squared change, design unit
  int evaluations = 0;
  double seconds = 0.0;
  std::vector<StageSummary> stages;  // in the order run
  bool cancelled = false;            // should_stop ended the search early
};

OptimizeResult optimize(const Problem& problem, const OptimizeOptions& options);

// The statistics of the problem's targets for the design at x, by a full re-analysis in
// double (NaN where undefined or where the design does not assemble).
std::vector<double> reanalyseTargets(const Problem& problem, const std::vector<double>& x, bool* assembles = nullptr);

}  // namespace slasim
