// Sensitivity and tolerance studies: which hard-point coordinates move a design's statistics,
// and how far a built car drifts from its drawing.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "slasim/objective.hpp"

namespace slasim {

// Static camber, camber gain, toe gain, roll-centre height and its gain, the anti-features that
// apply, caster, kingpin inclination, scrub radius, mechanical trail (all in heave).
std::vector<StatisticRef> defaultStatistics(const Vehicle& vehicle);

// Every coordinate of every hard point the design gives (the ten, the spindle point, the spring
// linkage's points; not a derived contact patch) as variables, labelled and ordered in the
// design file's frame (upper_front_inner.x, .y, .z, ...).
std::vector<Variable> allCoordinates(const Design& design);

// The index of a study coordinate in a per-coordinate array (ToleranceSpec::tolerance):
// coordinateIndex(point, axis of the design file's frame).
int coordinateOf(const Variable& v, Frame frame);
// +1, or -1 where the design file's coordinate is the core's mirrored: the lateral axis of a
// right-hand corner (the core always solves the left corner).
double fileSign(const Design& design, const Variable& v);

// A problem whose "targets" are the statistics to study (no bounds: only their values matter).
Problem studyProblem(const Design& design, const std::vector<Variable>& variables, const std::vector<StatisticRef>& statistics);

struct Sensitivity {
  std::vector<Variable> variables;        // the coordinates
  std::vector<std::string> coordinates;   // column labels
  std::vector<StatisticRef> statistics;   // row labels
  std::vector<double> values;             // each statistic at the design
  std::vector<std::vector<double>> jacobian;  // [statistic][coordinate], exact (automatic differentiation)
};

// Exact derivatives of each statistic with respect to each coordinate (allCoordinates). Empty
// when the design cannot be evaluated (`why` says how).
std::optional<Sensitivity> sensitivity(const Design& design, const std::vector<StatisticRef>& statistics,
                                       Feasibility* why = nullptr);

struct ToleranceSpec {
  // Per coordinate (coordinateIndex of the point and the file frame's axis), design unit:
  // +-T (uniform) or 3 sigma (normal).
  std::array<double, kCoordinateCount> tolerance{};
  Distribution distribution = Distribution::Uniform;
  int samples = 1000;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  std::function<void(int done, int total)> progress;  // called from the calling thread
};

struct StatisticSummary {
  double mean = 0, std = 0, min = 0, max = 0, p05 = 0, p95 = 0;
  double nominal = 0;
  double linear_std = 0;  // from the Jacobian: sqrt(sum (dS/dc sigma_c)^2)
  std::vector<int> histogram;  // kHistogramBins equal bins over [min, max]; empty when constant
  // No coordinate moves the statistic (static camber of a wheel given by its angles): its exact
  // Jacobian is zero and every sample equals the nominal value to round-off. The moments and
  // percentiles are then the nominal value, the std 0, and there is no histogram: the samples'
  // spread would be round-off, and its ratio to the linear std 0/0.
  bool constant = false;
};

inline constexpr int kHistogramBins = 40;

struct ToleranceResult {
  int samples = 0;
  int failed = 0;  // samples that could not be assembled or evaluated
  std::array<int, kFeasibilityCount> failed_by = {};  // indexed by Feasibility
  std::vector<StatisticSummary> statistics;
};

// The samples of a Monte Carlo study of `study` (a problem whose variables are coordinates, as
// allCoordinates gives them; its targets the statistics): values[sample * per_sample + target],
// NaN where the sample failed, and each sample's Feasibility.
struct MonteCarloSamples {
  std::vector<double> values;
  std::vector<unsigned char> outcome;
  std::size_t per_sample = 0;
};
MonteCarloSamples sampleStudy(const Problem& study, const ToleranceSpec& spec);

// The q-quantile of the finite values (linear interpolation), and its standard error.
double quantileOf(std::vector<double> values, double q, double* standard_error = nullptr);

// Monte Carlo: every coordinate perturbed independently, the design re-analysed, per statistic
// the sample moments and percentiles beside the linear prediction. Each sample draws from its
// own counter-based stream, so results do not depend on the thread count. Keeps each sample's
// statistics, never its sweep. Throws std::runtime_error when the nominal design cannot be
// evaluated.
ToleranceResult toleranceStudy(const Design& design, const std::vector<StatisticRef>& statistics, const ToleranceSpec& spec);

struct ScanRow {
  double value = 0.0;  // the coordinate
  Feasibility feasibility = Feasibility::Ok;
  std::vector<double> statistics;
};

// One coordinate (axis in the design file's frame) moved from `from` to `to` in `steps` equal
// steps (steps + 1 rows); rows that cannot be evaluated say why.
std::vector<ScanRow> scan(const Design& design, const std::vector<StatisticRef>& statistics, HardPoint point, int file_axis,
                          double from, double to, int steps);
// The design's own value of that coordinate (where a scan's curves cross the design).
double scannedCoordinate(const Design& design, HardPoint point, int file_axis);

std::string_view describe(Feasibility f);

}  // namespace slasim
