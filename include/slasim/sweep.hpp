// The sweep through travel (SPEC §3) and the cornering roll centre (SPEC §4).
#pragma once

#include <optional>
#include <vector>

#include "slasim/metrics.hpp"
#include "slasim/travel_solver.hpp"

namespace slasim {

struct SweepPosition {
  double travel = 0.0;
  TravelSolution solution;  // lower-arm angle and d travel / d angle
  Pose<double> pose;
  Metrics<double> metrics;
};

// Where the sweep stopped short in one direction: the travel asked for, and what happened.
struct SweepLimit {
  double requested = 0.0;
  TravelSolution solution;  // solution.travel: the travel at which the linkage binds
};

struct Sweep {
  std::vector<SweepPosition> positions;  // sorted by travel, rebound first
  std::size_t ride_index = 0;            // the ride-height position
  std::optional<SweepLimit> rebound_limit;
  std::optional<SweepLimit> jounce_limit;

  bool complete() const { return !rebound_limit && !jounce_limit; }
};

// The travels of a sweep: total_travel/2 in `steps` equal steps each way (2 * steps + 1 values).
std::vector<double> sweepTravels(double total_travel, int steps);

// Solves every position of the sweep, from ride height outward in each direction. A direction
// that binds ends at the last position that assembles, with the limit recorded.
Sweep runSweep(const Corner<double>& corner, const Vehicle& vehicle, double total_travel, int steps);

struct CorneringRollCenter {
  double travel = 0.0;      // h: left corner in jounce h, right corner in rebound h
  double roll_angle = 0.0;  // deg, atan(2h / track)
  bool defined = false;     // false when the two lines are parallel
  double lateral = 0.0;     // from the centreline, positive toward the left corner
  double height = 0.0;      // above the ride-height ground plane
};

// For each h = 0 .. travel/2 at the sweep's steps that the sweep reached in both directions.
std::vector<CorneringRollCenter> corneringRollCenters(const Corner<double>& corner, const Sweep& sweep);

}  // namespace slasim
