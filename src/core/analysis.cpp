#include "slasim/analysis.hpp"

#include <array>

#include "slasim/gains.hpp"

namespace slasim {

const MotionResult* Analysis::result(Motion m) const {
  for (const MotionResult& r : motions)
    if (r.motion() == m) return &r;
  return nullptr;
}

std::optional<double> Analysis::statistic(Motion motion_kind, Metric m, Statistic s, const std::optional<Window>& window) const {
  const MotionResult* r = result(motion_kind);
  if (!r) return std::nullopt;
  return r->statistic(m, s, window);
}

MotionParams motionParams(const Design& design, double rack) {
  MotionParams p;
  p.vehicle = design.vehicle;
  p.rack = modelRack(design, rack);
  return p;
}

double modelRack(const Design& design, double rack) { return design.side == Side::Right ? -rack : rack; }

namespace {

Metrics<double> gainsOf(const Corner<double>& corner, const Sweep& sweep) {
  if (sweep.positions.empty()) return {};
  const SweepPosition& ride = sweep.ride();
  return rideGains(sweep.motion, corner, sweep.params, ride.x.data());
}

std::string withMetric(std::string_view pattern, std::string_view metric) {
  std::string s(pattern);
  const std::size_t at = s.find("{metric}");
  if (at != std::string::npos) s.replace(at, 8, metric);
  return s;
}

// A summary row's value for the design, from the analysis of its motion `r`.
std::optional<double> summaryValue(const SummaryInfo& row, Metric m, const Design& d, const Analysis& a, const MotionResult& r) {
  switch (row.computed) {
    case Computed::Statistic: return r.statistic(m, row.statistic);
    case Computed::AtLastPosition: {
      const Metrics<double>& end = r.sweep.positions.back().metrics;
      return end.has(m) ? std::optional<double>(end[m]) : std::nullopt;
    }
    case Computed::SpringRollStiffness: {
      const std::optional<double> rate = a.statistic(Metric::WheelRate, Statistic::Static);
      const std::optional<double> travel = r.statistic(m, row.statistic);
      // Both wheels' springs: moment = 2 wheel_rate (dtravel/dphi)^2 phi, phi in radians per degree.
      if (!rate || !travel) return std::nullopt;
      return 2.0 * *rate * *travel * *travel * kDegreesPerRadian;
    }
    case Computed::BarRollStiffness: {
      const std::optional<double> twist = r.statistic(m, row.statistic);
      if (!twist) return std::nullopt;
      return *d.layout.actuation.bar_rate * *twist * *twist;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<double> motionValues(Motion motion, const Design& d) {
  const std::optional<MotionRange> range = info(motion).range(d);
  if (!range) return {};
  return sweepValues(range->half, range->steps);
}

Sweep sweepOf(Motion motion, const Corner<double>& corner, const Design& d, double rack) {
  if (hasMotion(motion, d)) return info(motion).sweep(corner, d, rack);
  Sweep none;  // the design does not have this motion
  none.motion = motion;
  return none;
}

const std::string& summaryKey(Summary s, Metric m) {
  // Made once: every analysis' summary names some forty of them.
  static const std::array<std::array<std::string, kMetricCount>, kSummaryCount> keys = [] {
    std::array<std::array<std::string, kMetricCount>, kSummaryCount> k;
    for (int i = 0; i < kSummaryCount; ++i)
      for (int j = 0; j < kMetricCount; ++j) k[i][j] = withMetric(kSummaryInfo[i].key, kMetricInfo[j].name);
    return k;
  }();
  return keys[static_cast<int>(s)][static_cast<int>(m)];
}
std::string summaryLabel(Summary s, Metric m) { return withMetric(info(s).label, info(m).label); }
std::string summaryShortLabel(Summary s, Metric m) {
  if (s == Summary::Gain && !info(m).wording.gain_label.empty()) return std::string(info(m).wording.gain_label);
  return info(s).short_label.empty() ? summaryLabel(s, m) : std::string(info(s).short_label);
}

std::optional<Quantity> summaryQuantity(Summary s, Metric m) {
  if (info(s).quantity) return info(s).quantity;
  if (isPerMotion(info(s).statistic)) return std::nullopt;
  return info(m).quantity;
}

std::string summaryUnit(Summary s, Metric m, Units units) {
  const SummaryInfo& row = info(s);
  return row.quantity ? unitName(*row.quantity, units) : statisticUnit(m, row.statistic, row.motion, units);
}

namespace {

// Calls f(row, metric, its motion's result) for every summary item, in summaryItems' order.
template <typename F>
void eachSummaryItem(const Design& d, const Analysis& a, F&& f) {
  for (const SummaryInfo& row : kSummaryInfo) {
    const MotionResult* r = a.result(row.motion);
    if (!r || r->sweep.positions.empty() || !applies(row.needs, d)) continue;
    if (row.summary != Summary::Gain) {
      f(row, row.metric, *r);
      continue;
    }
    for (const MetricInfo& m : kMetricInfo)
      if (applies(m.metric, row.motion, d)) f(row, m.metric, *r);
  }
}

}  // namespace

std::vector<SummaryItem> summaryItems(const Design& d, const Analysis& a) {
  std::vector<SummaryItem> items;
  eachSummaryItem(d, a, [&](const SummaryInfo& row, Metric m, const MotionResult& r) {
    const std::string unit = summaryUnit(row.summary, m, d.units);
    const std::optional<Quantity> customary = row.quantity && customaryUnit(*row.quantity, d.units) ? row.quantity : std::nullopt;
    items.push_back({summaryKey(row.summary, m), summaryLabel(row.summary, m), unit, summaryValue(row, m, d, a, r), customary,
                     row.summary, m, summaryShortLabel(row.summary, m)});
  });
  return items;
}

std::vector<std::pair<std::string_view, std::optional<double>>> summaryValues(const Design& d, const Analysis& a) {
  std::vector<std::pair<std::string_view, std::optional<double>>> out;
  out.reserve(kSummaryCount + kMetricCount);  // at most each row once and a gain per metric: no reallocation
  eachSummaryItem(d, a, [&](const SummaryInfo& row, Metric m, const MotionResult& r) {
    out.emplace_back(summaryKey(row.summary, m), summaryValue(row, m, d, a, r));
  });
  return out;
}

Analysis analyze(const Design& design, const AnalyzeOptions& options) {
  Analysis a;
  a.corner = makeCorner(design.hardpoints, design.layout);
  a.motions.reserve(kMotionCount);
  for (const MotionInfo& mi : kMotionInfo) {
    const Motion m = mi.motion;
    if (m != Motion::Heave && (!(options.motions & bitOf(m)) || !hasMotion(m, design))) continue;
    MotionResult r;
    r.sweep = sweepOf(m, a.corner, design, m == Motion::Heave ? options.rack : 0.0);
    r.gains = gainsOf(a.corner, r.sweep);
    a.motions.push_back(std::move(r));
  }
  a.cornering = corneringRollCenters(a.corner, a.heave().sweep);
  return a;
}

// The double gains' one instantiation (declared extern in gains.hpp).
template Metrics<double> rideGains(Motion, const Corner<double>&, const MotionParams&, const double*, const MetricSet&);

}  // namespace slasim
