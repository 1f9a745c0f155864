#include "slasim/analysis.hpp"

#include "slasim/gains.hpp"

namespace slasim {

Analysis analyze(const HardPoints<double>& hardpoints, const Vehicle& vehicle, const AnalysisSettings& settings) {
  Analysis a;
  a.corner = makeCorner(hardpoints);
  a.sweep = runSweep(a.corner, vehicle, settings.travel, settings.steps);
  a.gains = rideHeightGains(hardpoints, vehicle);
  a.cornering = corneringRollCenters(a.corner, a.sweep);
  return a;
}

}  // namespace slasim
