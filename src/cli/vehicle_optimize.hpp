// `slasim optimize CAR.json TARGETS.json --out NEW_CAR.json`: targets on the car's values, met by
// moving hard points of either axle.
#pragma once

#include <string>

namespace slasim::cli {

struct VehicleOptimizeArgs {
  std::string vehicle, targets, out, json;
  int max_evals = 2000;
  bool strict = false;
};

int optimizeVehicleFile(const VehicleOptimizeArgs& args);

}  // namespace slasim::cli
