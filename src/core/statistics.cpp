#include "slasim/statistics.hpp"

namespace slasim {

std::string statisticUnit(Metric m, Statistic s, Motion motion, Units units) {
  const Quantity q = info(m).quantity;
  if (!isPerMotion(s)) return unitName(q, units);
  const std::string per = unitName(info(motion).quantity, units);
  if (isDimensionless(q)) return "1/" + per;
  return unitName(q, units) + "/" + per;
}

double statisticScale(Metric m, Statistic s, Motion motion, Units from, Units to) {
  const double scale = unitScale(info(m).quantity, from, to);
  return isPerMotion(s) ? scale / unitScale(info(motion).quantity, from, to) : scale;
}

std::vector<CurveSample<double>> curveOf(const Sweep& sweep, Metric metric) {
  std::vector<CurveSample<double>> samples;
  samples.reserve(sweep.positions.size());
  for (const SweepPosition& p : sweep.positions) samples.push_back({p.at, p.metrics[metric], p.metrics.has(metric)});
  return samples;
}

std::optional<double> statistic(const Sweep& sweep, const Metrics<double>& gains, Metric metric, Statistic statistic,
                                const std::optional<Window>& window) {
  if (sweep.positions.empty()) return std::nullopt;
  const Metrics<double>& ride = sweep.ride().metrics;
  if ((statistic == Statistic::Static || statistic == Statistic::MaxAbsChange) && !ride.has(metric)) return std::nullopt;
  if (statistic == Statistic::Gain && !gains.has(metric)) return std::nullopt;
  // The ride value and the gain need no curve: gathering one reads the metric from every position,
  // each in a cache line of its own, which was most of the cost of an analysis' summary values.
  if (statistic == Statistic::Static) return ride[metric];
  if (statistic == Statistic::Gain) return gains[metric];
  return curveStatistic(statistic, curveOf(sweep, metric), ride[metric], gains[metric], window);
}

}  // namespace slasim
