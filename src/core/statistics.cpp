#include "slasim/statistics.hpp"

namespace slasim {

std::vector<CurveSample<double>> curveOf(const Sweep& sweep, Metric metric) {
  std::vector<CurveSample<double>> samples;
  samples.reserve(sweep.positions.size());
  for (const SweepPosition& p : sweep.positions) samples.push_back({p.travel, p.metrics[metric], p.metrics.has(metric)});
  return samples;
}

std::optional<double> statistic(const Sweep& sweep, const Metrics<double>& gains, Metric metric,
                                Statistic statistic, const std::optional<TravelWindow>& window) {
  const Metrics<double>& ride = sweep.positions[sweep.ride_index].metrics;
  if (!ride.has(metric)) return std::nullopt;
  if (statistic == Statistic::Gain && !gains.has(metric)) return std::nullopt;
  return curveStatistic(statistic, curveOf(sweep, metric), ride[metric], gains[metric], window);
}

}  // namespace slasim
