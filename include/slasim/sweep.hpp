// Sweeps: a motion's positions solved in double, each exactly at its value of the motion
// variable (heave: wheel travel; steer: rack; roll: roll angle), with every metric the motion
// reports. Also the seed's cornering roll centre, built from the heave sweep.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "slasim/motions.hpp"
#include "slasim/travel_solver.hpp"

namespace slasim {

struct SweepPosition {
  // The poses are left uninitialised until a solve writes them (a sweep allocates its positions
  // up front, and zeroing some 2 kB each costs more than the rest of the bookkeeping).
  SweepPosition() {}

  double at = 0.0;                   // the motion variable: travel, rack, or roll angle (deg)
  std::array<double, 2> x{};         // the lower-arm angles: the corner's (heave); left, right (steer, roll)
  std::array<double, 4> jacobian{};  // dF/dx there (row-major), for the exact lifts to Jets
  AxleState<double> state;
  Metrics<double> metrics;

  const Pose<double>& pose() const { return state.left; }
};

// Where a sweep stopped short in one direction.
struct SweepLimit {
  double requested = 0.0;  // the end asked for
  double reached = 0.0;    // the motion variable at which the linkage binds
  Reach reach = Reach::Ok;
  bool right = false;      // the right wheel binds (steer, roll)
};

struct Sweep {
  Motion motion = Motion::Heave;
  MotionParams params;
  std::vector<SweepPosition> positions;  // sorted by the motion variable
  std::size_t ride_index = 0;            // the position at 0 (ride height, rack centred, no roll)
  std::optional<SweepLimit> low_limit;   // rebound / rack right / roll right side up
  std::optional<SweepLimit> high_limit;  // jounce / rack left / roll left side up

  bool complete() const { return !low_limit && !high_limit; }
  const SweepPosition& ride() const { return positions[ride_index]; }
};

// The values of a symmetric sweep variable: half_range in `steps` equal steps each way.
std::vector<double> sweepValues(double half_range, int steps);

// Heave: the corner from -total_travel/2 to +total_travel/2 at the rack params.rack. A
// direction that binds ends at the last position that assembles, with the limit recorded.
// When the rack position itself cannot be assembled at ride height, the sweep is empty and
// high_limit says why.
Sweep runHeaveSweep(const Corner<double>& corner, const MotionParams& params, double total_travel, int steps);

// Steer: the rack from -rack_travel/2 to +rack_travel/2, each wheel at zero travel. `params`
// gives the vehicle; its steer geometry is filled in here (track, wheel_sign).
Sweep runSteerSweep(const Corner<double>& corner, MotionParams params, double rack_travel, int steps,
                    std::optional<double> c_factor, bool report_right);

// Roll: from -roll to +roll degrees, both wheels on one ground, equal and opposite travel.
Sweep runRollSweep(const Corner<double>& corner, const MotionParams& params, double roll, int steps);

struct CorneringRollCenter {
  double travel = 0.0;      // h: left corner in jounce h, right corner in rebound h
  double roll_angle = 0.0;  // deg, atan(2h / track)
  bool defined = false;     // false when the two lines are parallel
  double lateral = 0.0;     // from the centreline, positive toward the left corner
  double height = 0.0;      // above the ride-height ground plane
};

// The seed's construction, for each h = 0 .. travel/2 at the heave sweep's steps that the sweep
// reached in both directions.
std::vector<CorneringRollCenter> corneringRollCenters(const Corner<double>& corner, const Sweep& heave);

}  // namespace slasim
