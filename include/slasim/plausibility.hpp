// What the geometry says, beyond what it must be to assemble: impossible layouts (upper and
// lower joints swapped, a tie rod the wrong way round) are errors; values that are possible but
// look like a mistake (a 260 in wheel, a brake bias of 0.65 %) are warnings. Warnings never
// change a number.
#pragma once

#include <string>
#include <vector>

#include "slasim/design.hpp"

namespace slasim {

struct Finding {
  bool error = false;   // impossible geometry; otherwise suspicious
  std::string field;    // where in the design file: "hardpoints.upper_outer", "vehicle.brake_bias_front"
  std::string message;  // what is wrong and why it looks so, with the value
};

// Every check, in a fixed order (docs/design-file.md lists them). The design's points are in the
// slasim frame of the left corner, as the reader leaves them; messages give values in the
// design's unit.
std::vector<Finding> checkPlausibility(const Design& design);

// A finding of a whole car, in whichever file holds the field (an axle's own, or the vehicle file).
struct VehicleFinding {
  std::string file;
  std::string field;
  std::string message;
};

struct VehicleDesign;
template <typename T>
struct VehicleValues;

// The car's values that look like a unit mistake: a ride frequency outside 0.5-6 Hz (naming that
// axle's spring rate and the weight), a roll gradient outside 0.1-5 deg/g (naming the weight
// and the rates). Warnings: they never change a number.
std::vector<VehicleFinding> checkVehiclePlausibility(const VehicleDesign& v, const VehicleValues<double>& values);

}  // namespace slasim
