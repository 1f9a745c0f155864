// Targets on the whole car ("motion": "vehicle" in a targets file read against a vehicle file):
// any vehicle value at ride height, met by moving hard-point coordinates of either axle.
#pragma once

#include <array>
#include <vector>

#include "slasim/vehicle_objective.hpp"

namespace slasim {

// A target on one vehicle value: `goal` holds its band (value ± tolerance, or min and/or max)
// and weight, as a corner's target does; its motion and metric are unused.
struct VehicleTarget {
  VehicleValue value = VehicleValue::RollStiffnessDistribution;
  Target goal;

  std::string label() const { return std::string(info(value).key); }
};

struct VehicleProblem {
  VehicleDesign vehicle;
  std::array<std::vector<Variable>, 2> variables;  // front, rear: each axle's coordinates that may move
  std::vector<VehicleTarget> targets;

  std::size_t size() const { return variables[0].size() + variables[1].size(); }
  // The design's values of the variables: the front axle's, then the rear's.
  std::vector<double> start() const;
  // The car moved to x.
  VehicleDesign vehicleAt(const std::vector<double>& x) const;
  // Each axle's problem (its variables and its ride targets) for axleRideAt.
  Problem axleProblem(int axle) const;
};

// The vehicle values at x (front variables first), for any scalar.
template <typename T>
Feasibility evaluateVehicle(const VehicleProblem& p, const std::array<Problem, 2>& axles, const T* x, VehicleValues<T>& out) {
  AxleRide<T> front, rear;
  Feasibility f = axleRideAt(axles[0], x, front);
  if (f != Feasibility::Ok) return f;
  f = axleRideAt(axles[1], x + p.variables[0].size(), rear);
  if (f != Feasibility::Ok) return f;
  out = vehicleValues(contribution(front, p.vehicle.front), contribution(rear, p.vehicle.rear), p.vehicle.vehicle, p.vehicle.units);
  for (const VehicleTarget& t : p.targets)
    if (!out.has(t.value)) return Feasibility::MetricUndefined;
  return Feasibility::Ok;
}

}  // namespace slasim
