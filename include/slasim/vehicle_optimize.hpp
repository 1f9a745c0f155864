// Meeting targets on the car's values (vehicle_problem.hpp) by moving hard points of either
// axle: NLopt's bounded derivative-free BOBYQA on the squared shortfalls, each over its target's
// tolerance (or 1 % of its bound), stopping as soon as every target is met.
#pragma once

#include <string>
#include <vector>

#include "slasim/vehicle_problem.hpp"

namespace slasim {

struct VehicleOptimizeOptions {
  int max_evaluations = 2000;
};

struct VehicleOptimizeResult {
  std::vector<double> start, x;                     // the variables (front's, then rear's)
  std::vector<double> start_values, result_values;  // per target
  std::vector<bool> met;
  bool all_met = false;
  int evaluations = 0;
  double seconds = 0.0;
  std::string termination;  // why the search stopped, in words
  Feasibility feasibility = Feasibility::Ok;  // of the start: not Ok when it cannot be evaluated
};

VehicleOptimizeResult optimizeVehicle(const VehicleProblem& problem, const VehicleOptimizeOptions& options = {});

}  // namespace slasim
