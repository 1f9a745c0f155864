// Curve statistics: one number from a metric's curve over a motion's sweep.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "slasim/metrics.hpp"
#include "slasim/sweep.hpp"

namespace slasim {

// Statistic and its names are in the registry (metric_info.hpp).
std::optional<Statistic> statisticFromName(std::string_view name);

// Whether the statistic has the metric's unit (static, min, max, max_abs_change) or its unit
// per unit of the motion variable (gain, slope).
constexpr bool isPerMotion(Statistic s) { return s == Statistic::Gain || s == Statistic::Slope; }

// Whether a statistic is a maximum (or minimum) over sweep positions.
constexpr bool isExtreme(Statistic s) {
  return s == Statistic::MaxAbsChange || s == Statistic::Min || s == Statistic::Max;
}

// The unit of a statistic of a metric over a motion: "deg", or per unit of the motion's
// variable, "deg/in", "deg/deg", "1/in" for a ratio.
std::string statisticUnit(Metric m, Statistic s, Motion motion, Units units);

// The factor that takes a statistic's value from one design unit to another.
double statisticScale(Metric m, Statistic s, Motion motion, Units from, Units to);

// Window [from, to] of the motion variable, inclusive; the whole sweep when absent.
struct Window {
  double from = 0.0;
  double to = 0.0;
  bool contains(double at) const { return at >= from - 1e-9 && at <= to + 1e-9; }
};

template <typename T>
struct CurveSample {
  double at;
  T value;
  bool defined;
};

// The statistic of a sampled curve. `ride` is the value at the ride position, `gain` its exact
// derivative there. Empty when a sample in the window is undefined, or the window holds too
// few samples (two for a slope, one otherwise).
template <typename T>
std::optional<T> curveStatistic(Statistic statistic, const std::vector<CurveSample<T>>& samples,
                                const T& ride, const T& gain, const std::optional<Window>& window) {
  if (statistic == Statistic::Static) return ride;
  if (statistic == Statistic::Gain) return gain;
  std::vector<const CurveSample<T>*> in;
  in.reserve(samples.size());  // one allocation, not one per doubling (7 for a sweep of 51)
  for (const CurveSample<T>& s : samples) {
    if (window && !window->contains(s.at)) continue;
    if (!s.defined) return std::nullopt;
    in.push_back(&s);
  }
  if (in.empty()) return std::nullopt;
  if (statistic == Statistic::Slope) {
    if (in.size() < 2) return std::nullopt;
    double mean_at = 0.0;
    for (const auto* s : in) mean_at += s->at;
    mean_at /= in.size();
    double sxx = 0.0;
    T sxy = constant<T>(0);
    for (const auto* s : in) {
      const double dx = s->at - mean_at;
      sxx += dx * dx;
      sxy += s->value * constant<T>(dx);  // sum dx = 0, so the mean of the values drops out
    }
    return sxy / constant<T>(sxx);
  }
  // Non-smooth statistics: the value at the extreme sample (its derivative is a subgradient).
  const CurveSample<T>* best = in.front();
  auto key = [&](const CurveSample<T>* s) {
    switch (statistic) {
      case Statistic::MaxAbsChange: return std::abs(value(s->value) - value(ride));
      case Statistic::Min: return -value(s->value);
      default: return value(s->value);
    }
  };
  for (const auto* s : in)
    if (key(s) > key(best)) best = s;
  if (statistic == Statistic::MaxAbsChange) {
    const T change = best->value - ride;
    return value(change) >= 0.0 ? change : -change;
  }
  return best->value;
}

// The samples of one metric over a solved double sweep.
std::vector<CurveSample<double>> curveOf(const Sweep& sweep, Metric metric);

// A statistic of a solved double sweep; `gains` from rideGains().
std::optional<double> statistic(const Sweep& sweep, const Metrics<double>& gains, Metric metric, Statistic statistic,
                                const std::optional<Window>& window = std::nullopt);

}  // namespace slasim
