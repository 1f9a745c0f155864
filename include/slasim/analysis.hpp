// One call that analyses a design: the sweep, the ride-height gains, the cornering roll centre.
#pragma once

#include <vector>

#include "slasim/corner.hpp"
#include "slasim/design.hpp"
#include "slasim/statistics.hpp"
#include "slasim/sweep.hpp"

namespace slasim {

struct Analysis {
  Corner<double> corner;
  Sweep sweep;
  Metrics<double> gains;  // d metric / d travel at ride height (exact)
  std::vector<CorneringRollCenter> cornering;

  const Metrics<double>& ride() const { return sweep.positions[sweep.ride_index].metrics; }
  std::optional<double> statistic(Metric m, Statistic s,
                                  const std::optional<TravelWindow>& window = std::nullopt) const {
    return slasim::statistic(sweep, gains, m, s, window);
  }
};

// The hard points must have passed checkGeometry().
Analysis analyze(const HardPoints<double>& hardpoints, const Vehicle& vehicle, const AnalysisSettings& settings);

}  // namespace slasim
