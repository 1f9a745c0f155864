// Whether every motion of an analysis reaches its whole range, and if not, the field to blame
// and one line saying why: shared by the command line (an error on stderr) and `serve` (an error
// in the API's JSON).
#pragma once

#include <optional>
#include <string>

#include "slasim/analysis.hpp"
#include "slasim/vehicle_analysis.hpp"

namespace slasim::io {

// A motion that binds: the design-file field (or option) to blame and one line saying why.
struct MotionLimit {
  std::string field;
  std::string problem;
};

// The first motion of `analysis` (heave, roll, steer) that does not reach its whole range, or
// nothing when all do. `heave_range` is the field named when the heave sweep binds on its travel
// ("analysis.travel", or the option that set it); a binding spring linkage names its part instead.
std::optional<MotionLimit> firstMotionLimit(const Design& design, const Analysis& analysis, const std::string& heave_range);

// The same as an InputError of `file` (the command line's bad input), when a motion binds.
void requireWholeMotions(const std::string& file, const Design& design, const Analysis& analysis, const std::string& heave_range);

// One line explaining why a sweep stopped short (naming the value at which it binds and, for
// the axle, which side), or empty when it is complete.
std::string describeSweepLimits(const Sweep& sweep, Units units);

// Why a linkage cannot reach a position, in a few words.
std::string describeReach(Reach r);

// Every motion of a car (each axle's own, then the body's) must reach its whole range, and the
// vehicle values must be defined: else an InputError naming the file and field to blame.
void requireWholeBodyMotions(const VehicleDesign& v, const VehicleAnalysis& a);

// "+2.000 in of jounce" / "-1.500 in of rebound".
std::string describeTravel(double travel, Units units);

}  // namespace slasim::io
