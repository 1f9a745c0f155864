// Curve statistics (SPEC §5): one number from a metric's curve over the sweep.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "slasim/metrics.hpp"
#include "slasim/sweep.hpp"

namespace slasim {

enum class Statistic { Static, Gain, Slope, MaxAbsChange, Min, Max };
inline constexpr int kStatisticCount = 6;
inline constexpr std::array<std::string_view, kStatisticCount> kStatisticNames = {
    "static", "gain", "slope", "max_abs_change", "min", "max"};

constexpr std::string_view name(Statistic s) { return kStatisticNames[static_cast<int>(s)]; }
std::optional<Statistic> statisticFromName(std::string_view name);

// Whether the statistic has the metric's unit (static, min, max, max_abs_change) or its unit
// per length of travel (gain, slope).
constexpr bool isPerTravel(Statistic s) { return s == Statistic::Gain || s == Statistic::Slope; }

// Travel window [from, to], inclusive; the whole sweep when absent.
struct TravelWindow {
  double from = 0.0;
  double to = 0.0;
  bool contains(double travel) const { return travel >= from - 1e-9 && travel <= to + 1e-9; }
};

template <typename T>
struct CurveSample {
  double travel;
  T value;
  bool defined;
};

// The statistic of a sampled curve. `ride` is the value at ride height, `gain` its exact
// derivative there. Empty when a sample in the window is undefined, or the window holds too
// few samples (two for a slope, one otherwise).
template <typename T>
std::optional<T> curveStatistic(Statistic statistic, const std::vector<CurveSample<T>>& samples,
                                const T& ride, const T& gain, const std::optional<TravelWindow>& window) {
  if (statistic == Statistic::Static) return ride;
  if (statistic == Statistic::Gain) return gain;
  std::vector<const CurveSample<T>*> in;
  for (const CurveSample<T>& s : samples) {
    if (window && !window->contains(s.travel)) continue;
    if (!s.defined) return std::nullopt;
    in.push_back(&s);
  }
  if (in.empty()) return std::nullopt;
  if (statistic == Statistic::Slope) {
    if (in.size() < 2) return std::nullopt;
    double mean_travel = 0.0;
    for (const auto* s : in) mean_travel += s->travel;
    mean_travel /= in.size();
    double sxx = 0.0;
    T sxy = constant<T>(0);
    for (const auto* s : in) {
      const double dx = s->travel - mean_travel;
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

// A statistic of a solved double sweep; `gains` from rideHeightGains().
std::optional<double> statistic(const Sweep& sweep, const Metrics<double>& gains, Metric metric,
                                Statistic statistic, const std::optional<TravelWindow>& window = std::nullopt);

}  // namespace slasim
