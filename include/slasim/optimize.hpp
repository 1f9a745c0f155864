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
//
// Packaging constraints (targets.hpp) are constraints of stages 2 and hinges of stage 3, with
// exact gradients. A robust target is met at a quantile of the manufacturing spread: during the
// search its bound is tightened by z_q sigma, sigma the linear estimate from the exact Jacobian
// with respect to every hard-point coordinate (updated between local solves); the result is
// checked by Monte Carlo, and tightened further while the Monte Carlo quantile misses.
#pragma once

#include <functional>
#include <optional>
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

// A robust target's check on the result: the quantile of its statistic over the manufacturing
// spread by the linear estimate and by Monte Carlo.
struct RobustCheck {
  double linear = 0.0;          // statistic +- z_q sigma (the side the target bounds)
  double monte_carlo = 0.0;     // the Monte Carlo quantile
  double standard_error = 0.0;  // of the Monte Carlo quantile
  int samples = 0;
  int failed = 0;               // samples that could not be evaluated
  bool met = false;             // the Monte Carlo quantile (both sides for a value target) meets the target
  double low = 0.0, high = 0.0; // the Monte Carlo (1-q) and q quantiles
};

// How far a robust target's Monte Carlo quantile(s) lie outside its band (0 when met).
double robustShortfall(const Target& t, const RobustCheck& c);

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
  // Per constraint: its margin (positive = inside; length unit, or deg for joint_angle) at the
  // start and the result, and whether the result meets it.
  std::vector<double> start_margins, result_margins;
  std::vector<bool> constraint_met;
  // Per target: the Monte Carlo check of a robust target (empty optional otherwise).
  std::vector<std::optional<RobustCheck>> robust;
};

OptimizeResult optimize(const Problem& problem, const OptimizeOptions& options);

// The statistics of the problem's targets for the design at x, by a full re-analysis in
// double (NaN where undefined or where the design does not assemble).
std::vector<double> reanalyseTargets(const Problem& problem, const std::vector<double>& x, bool* assembles = nullptr);

// The margins of the problem's constraints for the design at x (NaN where it cannot be analysed).
std::vector<double> constraintMargins(const Problem& problem, const std::vector<double>& x);
bool constraintMet(const Constraint& c, double margin);

// A trade-off between two targets A and B (epsilon-constraint): A held at `points` values
// across its reachable range (its min and max over the designs that meet every other target
// and constraint within the bounds), B optimised at each (a max target's statistic minimised,
// a min target's maximised, a value target's distance from its value minimised).
struct ParetoPoint {
  double a = 0.0, b = 0.0;  // the two statistics, by re-analysis
  bool met = false;         // every other target and constraint met
  std::vector<double> x;    // the design's variables
};

struct ParetoFront {
  int a = 0, b = 0;         // target indices
  double a_min = 0.0, a_max = 0.0;
  std::vector<ParetoPoint> points;  // sorted by A
  std::vector<StageSummary> stages;
  double seconds = 0.0;
  bool cancelled = false;  // options.should_stop ended it: `points` are the points reached
};

// options.progress hears the whole front as one run: the stage named by its search ("feasible: ",
// "range of A: ", "point 3 of 10: " before the search's own stage), the evaluations summed over
// the searches, the seconds since the front began.
ParetoFront paretoFront(const Problem& problem, int a, int b, int points, const OptimizeOptions& options);

}  // namespace slasim
