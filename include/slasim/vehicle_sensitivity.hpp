// Exact derivatives of the car's values (vehicle_values.hpp) with respect to every hard-point
// coordinate of both axles, by automatic differentiation through each axle's objective.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "slasim/studies.hpp"
#include "slasim/vehicle_objective.hpp"

namespace slasim {

struct VehicleSensitivity {
  std::array<std::vector<Variable>, 2> coordinates;  // front, rear: allCoordinates of each axle
  std::vector<VehicleValue> rows;                    // the values defined for the car
  std::vector<double> values;                        // each at the design
  std::array<std::vector<std::vector<double>>, 2> jacobian;  // [axle][row][coordinate], file frame
};

// Empty when an axle cannot be evaluated (`why` says how).
std::optional<VehicleSensitivity> vehicleSensitivity(const VehicleDesign& vehicle, Feasibility* why = nullptr);

}  // namespace slasim
