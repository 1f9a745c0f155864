// Design: everything a design file holds, as plain values (parsing lives in src/io).
#pragma once

#include <optional>
#include <string>

#include "slasim/frame.hpp"
#include "slasim/hardpoints.hpp"
#include "slasim/vehicle.hpp"

namespace slasim {

struct AnalysisSettings {
  double travel = 4.0;  // total, symmetric: the sweep runs from -travel/2 to +travel/2
  int steps = 25;       // equal steps in each direction
};

struct Design {
  std::string name;
  Units units = Units::Inch;
  Frame frame = Frame::Slasim;  // the frame of the file; hardpoints below are always slasim
  HardPoints<double> hardpoints;
  Vehicle vehicle;
  AnalysisSettings analysis;
};

// A geometric reason why hard points cannot form a corner, naming the point at fault.
struct GeometryProblem {
  HardPoint point;
  std::string message;
};

// Checks that the hard points (slasim frame) describe an assemblable, non-degenerate corner:
// distinct pivots, arms and links of non-zero length, a contact patch on the ground directly
// below the wheel centre, a design position away from the linkage's singular (locked) poses.
std::optional<GeometryProblem> checkGeometry(const HardPoints<double>& hardpoints);

// The linkage part of checkGeometry() alone, for designs moved by a study or a search: the
// contact patch may then sit a little off the ground or off the wheel centre's line (a tyre
// radius tolerance, say); travel is measured from the computed ride-height contact point.
std::optional<GeometryProblem> checkLinkage(const HardPoints<double>& hardpoints);

}  // namespace slasim
