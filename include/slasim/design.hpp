// Design: everything a design file holds, as plain values (parsing lives in src/io).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slasim/corner.hpp"
#include "slasim/frame.hpp"
#include "slasim/hardpoints.hpp"
#include "slasim/load_case.hpp"
#include "slasim/metric_info.hpp"
#include "slasim/vehicle.hpp"

namespace slasim {

// The most steps a sweep takes each way (heave, roll, rack): 2001 positions plot as smoothly as
// anyone can see and write a few MB of JSON; more only cost time and memory (a design file, or a
// request to `slasim serve`, asking for 100000 took 8 s and 1.5 GB).
inline constexpr int kMaxSweepSteps = 1000;

struct AnalysisSettings {
  double travel = 4.0;  // total, symmetric: the heave sweep runs from -travel/2 to +travel/2
  int steps = 25;       // equal steps in each direction
  double roll = 3.0;    // deg: the roll sweep runs from -roll to +roll
  int roll_steps = 10;  // equal steps in each direction
};

// The rack of a steered axle.
struct SteeringSettings {
  double rack_travel = 0.0;       // total, symmetric: -rack_travel/2 .. +rack_travel/2, length unit
  int steps = 20;                 // equal steps in each direction
  std::optional<double> c_factor; // rack travel per pinion revolution, length unit
};

// Which corner of the axle the file describes. The core always works on the left corner; a
// right corner is mirrored in on reading and its results are reported for the right.
enum class Side { Left, Right };
std::string_view name(Side s);

struct Design {
  std::string name;
  std::string description;
  Units units = Units::Inch;
  Frame frame = Frame::Slasim;  // the frame of the file; hardpoints below are always slasim
  Side side = Side::Left;
  HardPoints<double> hardpoints;  // slasim frame, the left corner
  PointSet points = PointSet::corner();  // the points the design gives (and the optimizer may move)
  CornerLayout layout;
  Vehicle vehicle;
  AnalysisSettings analysis;
  std::optional<SteeringSettings> steering;
  std::vector<LoadCase> loads;  // the `loads` block: forces on the tyre (slasim frame, left corner)
  Tubes tubes;                  // the `tubes` block: the members' tubes, for stress and buckling
};

// Whether a metric applies to a design: its vehicle (anti-dive only on a braked front axle),
// its spring linkage, its steering.
bool applies(Metric m, const Design& d);
// Whether the design has what its spring linkage and steering must give (a summary value's
// needs); a metric's needs of the vehicle are decided by applies(Metric, Design).
bool applies(Needs needs, const Design& d);
// ... and is reported by `motion` for it (steer only with a steering block).
bool applies(Metric m, Motion motion, const Design& d);
// Whether the design has the motion: its registry row gives it a range (steer: a steering block).
bool hasMotion(Motion motion, const Design& d);

// A geometric reason why hard points cannot form a corner, naming the point at fault.
struct GeometryProblem {
  HardPoint point;
  std::string message;
};

// Checks that the hard points (slasim frame) describe an assemblable, non-degenerate corner:
// distinct pivots, arms and links of non-zero length, a contact patch on the ground directly
// below the wheel centre, a design position away from the linkage's singular (locked) poses,
// and (with one) a spring linkage that assembles.
std::optional<GeometryProblem> checkGeometry(const HardPoints<double>& hardpoints, const CornerLayout& layout = {});

// The linkage part of checkGeometry() alone, for designs moved by a study or a search: the
// contact patch may then sit a little off the ground or off the wheel centre's line (a tyre
// radius tolerance, say); travel is measured from the computed ride-height contact point.
std::optional<GeometryProblem> checkLinkage(const HardPoints<double>& hardpoints, const CornerLayout& layout = {});

}  // namespace slasim
