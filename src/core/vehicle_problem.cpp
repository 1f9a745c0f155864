#include "slasim/vehicle_problem.hpp"

namespace slasim {

std::vector<double> VehicleProblem::start() const {
  std::vector<double> x;
  for (int a = 0; a < 2; ++a) {
    const Design& d = a == 0 ? vehicle.front : vehicle.rear;
    for (const Variable& v : variables[a]) x.push_back(d.hardpoints[v.point][v.axis]);
  }
  return x;
}

VehicleDesign VehicleProblem::vehicleAt(const std::vector<double>& x) const {
  VehicleDesign moved = vehicle;
  moved.front.hardpoints = applyVariables(vehicle.front.hardpoints, variables[0], x.data());
  moved.rear.hardpoints = applyVariables(vehicle.rear.hardpoints, variables[1], x.data() + variables[0].size());
  return moved;
}

Problem VehicleProblem::axleProblem(int axle) const { return axleRideProblem(axle == 0 ? vehicle.front : vehicle.rear, variables[axle]); }

}  // namespace slasim
