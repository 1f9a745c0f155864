#include "summary_printer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "slasim/io/motion_limits.hpp"
#include "slasim/io/number_text.hpp"

namespace slasim::cli {

namespace {

std::optional<double> valueOf(const Metrics<double>& m, Metric k) {
  return m.has(k) ? std::optional<double>(m[k]) : std::nullopt;
}

// A motion's console line (its registry row's console_title or console_end) with its fields
// filled in: {half}, {unit}, {positions}, {at}, {length}, and a metric at the sweep's last
// position by name, {camber} or {steer_left:2} (to 2 decimals; 3 without).
std::string consoleLine(std::string_view text, const Design& d, const MotionResult& r) {
  const MotionInfo& mi = info(r.motion());
  const Sweep& sweep = r.sweep;
  const SweepPosition& end = sweep.positions.back();
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find('{', i), close = open == std::string_view::npos ? open : text.find('}', open);
    if (close == std::string_view::npos) {
      out += text.substr(i);
      break;
    }
    out += text.substr(i, open - i);
    std::string_view field = text.substr(open + 1, close - open - 1);
    int decimals = 3;
    if (const std::size_t colon = field.find(':'); colon != std::string_view::npos) {
      decimals = std::stoi(std::string(field.substr(colon + 1)));
      field = field.substr(0, colon);
    }
    if (field == "half") out += fmt::format("{:g}", mi.range(d)->half);
    else if (field == "unit") out += unitName(mi.quantity, d.units);
    else if (field == "positions") out += std::to_string(sweep.positions.size());
    else if (field == "at") out += fmt::format("{:+g}", end.at);
    else if (field == "length") out += std::string(name(d.units));
    else if (const std::optional<Metric> m = metricFromName(field)) out += formatNumber(valueOf(end.metrics, *m), decimals);
    else out += text.substr(open, close - open + 1);
    i = close + 1;
  }
  return out;
}

// The motions with a console section, in the order of their summary values (kSummaryInfo),
// then any other in the registry's order.
std::vector<Motion> sectionOrder() {
  std::vector<Motion> order;
  auto add = [&](Motion m) {
    if (!info(m).console_title.empty() && std::find(order.begin(), order.end(), m) == order.end()) order.push_back(m);
  };
  for (const SummaryInfo& s : kSummaryInfo) add(s.motion);
  for (const MotionInfo& m : kMotionInfo) add(m.motion);
  return order;
}

}  // namespace

std::string formatNumber(const std::optional<double>& v, int decimals) { return v ? io::fixedText(*v, decimals) : "n/a"; }

void printWritten(std::FILE* out, const std::vector<std::pair<std::string, std::string>>& outputs) {
  if (outputs.empty()) return;
  fmt::print(out, "\n");
  for (const auto& [path, content] : outputs) fmt::print(out, "wrote {}\n", path == "-" ? "standard output" : path);
}

void printAnalysisSummary(std::FILE* out, const Design& d, const Analysis& a, double rack) {
  const std::string len = std::string(name(d.units));
  const auto unit = [&](Metric m) { return unitName(info(m).quantity, d.units); };
  const Sweep& sweep = a.heave().sweep;
  const double from = sweep.positions.front().at, to = sweep.positions.back().at;

  fmt::print(out, "{}\n", d.name);
  fmt::print(out, "{} axle, brakes {}, drive {}; frame {}, {} corner, lengths in {}, angles in deg (ISO 8855 signs)\n",
             name(d.vehicle.axle), name(d.vehicle.brakes), name(d.vehicle.drive), name(d.frame), name(d.side), len);
  fmt::print(out, "sweep: {} positions from {:+g} {} (rebound) to {:+g} {} (jounce){}\n\n", sweep.positions.size(), from, len, to,
             len, rack != 0.0 ? fmt::format(", rack held at {:+g} {}", rack, len) : "");

  // The static values: the metrics a designer reads first, in the registry's words.
  const Metrics<double>& ride = a.ride();
  fmt::print(out, "Static values at ride height\n");
  auto staticLabel = [](Metric m) {
    const MetricInfo& mi = info(m);
    return std::string(mi.wording.static_label.empty() ? mi.label : mi.wording.static_label);
  };
  auto metricRow = [&](Metric m) {
    fmt::print(out, "  {:<32}{:>10} {}\n", staticLabel(m), formatNumber(valueOf(ride, m), tableDecimals(info(m).quantity)), unit(m));
  };
  for (Metric m : {Metric::Caster, Metric::MechanicalTrail, Metric::KingpinInclination, Metric::ScrubRadius, Metric::SpindleLength,
                   Metric::Camber, Metric::Toe, Metric::RollCenterHeight, Metric::KinematicRollCenterHeight})
    metricRow(m);
  if (ride.has(Metric::FvsaLength)) metricRow(Metric::FvsaLength);
  else fmt::print(out, "  {:<32}{:>10}\n", staticLabel(Metric::FvsaLength), "infinite (FVIC at infinity)");
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d)) metricRow(m);
  if (isFarOrInfinite(ride.svic, kFarAway)) fmt::print(out, "  {:<32}{:>10}\n", "side-view IC", "at infinity");
  for (Metric m : {Metric::StrutLength, Metric::SpringLength, Metric::RockerAngle, Metric::MotionRatio, Metric::WheelRate})
    if (applies(m, d)) metricRow(m);

  // The summary values, each in the console's words (short_label) from the registry.
  const std::vector<SummaryItem> items = summaryItems(d, a);
  auto item = [&](Summary s, Metric m) -> const SummaryItem* {
    for (const SummaryItem& i : items)
      if (i.summary == s && i.metric == m) return &i;
    return nullptr;
  };
  auto summaryRow = [&](const SummaryItem& i, int decimals) {
    std::string also;
    if (const auto c = i.quantity ? customaryUnit(*i.quantity, d.units) : std::nullopt; c && i.value)
      also = fmt::format(" ({} {})", formatNumber(*i.value * c->factor, decimals), c->name);
    fmt::print(out, "  {:<32}{:>10} {}{}\n", i.short_label, formatNumber(i.value, decimals), i.unit, also);
  };

  fmt::print(out, "\nGains at ride height (exact derivatives, per {} of jounce)\n", len);
  for (Metric m : {Metric::Camber, Metric::Toe, Metric::RollCenterHeight, Metric::KinematicRollCenterHeight, Metric::Caster,
                   Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat, Metric::MotionRatio, Metric::WheelRate}) {
    // Per millimetre, angles and percentages are small numbers: show more decimals.
    const bool small = d.units == Units::Millimetre && info(m).quantity != Quantity::Length;
    if (const SummaryItem* i = item(Summary::Gain, m)) summaryRow(*i, small ? 5 : info(Summary::Gain).decimals);
  }

  fmt::print(out, "\nOver the sweep\n");
  for (Summary s : {Summary::ToeMaxAbsChange, Summary::CamberMaxAbsChange})
    if (const SummaryItem* i = item(s, info(s).metric)) summaryRow(*i, info(s).decimals);
  auto range = [&](Metric m, const std::string& format) {
    if (applies(m, d))
      fmt::print(out, fmt::runtime(format), std::string(info(m).label), formatNumber(a.statistic(m, Statistic::Min), 3),
                 formatNumber(a.statistic(m, Statistic::Max), 3), unit(m));
  };
  range(Metric::RollCenterHeight, "  {0:<32}{1:>10} {3} to {2} {3}\n");
  range(Metric::StrutTravel, "  {0:<32}{1:>10} {3} to {2} {3}\n");
  range(Metric::SpringTravel, "  {0:<32}{1:>10} {3} to {2} {3}\n");
  range(Metric::MotionRatio, "  {0:<32}{1:>10} to {2}\n");
  // The rate at ride height can meet its target while the rate at full jounce is a fraction of it.
  range(Metric::WheelRate, "  {0:<32}{1:>10} to {2} {3}\n");
  if (!a.cornering.empty() && a.cornering.back().defined) {
    const CorneringRollCenter& rc = a.cornering.back();
    fmt::print(out, "  {:<32}({:.3f}, {:.3f}) {} (lateral, height) at {:.3f} deg (seed's construction)\n", "cornering roll centre",
               rc.lateral, rc.height, len, rc.roll_angle);
  }

  // A section per motion with one (its registry row's title and last-position line): its
  // summary values between.
  for (Motion m : sectionOrder()) {
    const MotionResult* r = a.result(m);
    if (!r || !r->complete()) continue;
    fmt::print(out, "\n{}\n", consoleLine(info(m).console_title, d, *r));
    for (const SummaryItem& i : items)
      if (i.info().motion == m) summaryRow(i, i.info().decimals);
    fmt::print(out, "  {}\n", consoleLine(info(m).console_end, d, *r));
  }

  // A short table: full and half rebound, ride height, half and full jounce.
  std::vector<Metric> columns = {Metric::Camber, Metric::Toe, Metric::Caster, Metric::KingpinInclination,
                                 Metric::MechanicalTrail, Metric::ScrubRadius, Metric::RollCenterHeight,
                                 Metric::KinematicRollCenterHeight};
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat, Metric::MotionRatio})
    if (applies(m, d)) columns.push_back(m);
  const std::size_t last = sweep.positions.size() - 1, ride_index = sweep.ride_index;
  std::vector<std::size_t> rows = {0, ride_index / 2, ride_index, ride_index + (last - ride_index + 1) / 2, last};
  std::vector<std::size_t> unique;
  for (std::size_t i : rows)
    if (unique.empty() || unique.back() != i) unique.push_back(i);
  fmt::print(out, "\nSweep ({} of {} positions; the full sweep with --json or --csv)\n", unique.size(), sweep.positions.size());
  const MotionInfo& heave = info(Motion::Heave);
  std::string header = fmt::format("  {:>12}", fmt::format("{} [{}]", heave.variable, unitName(heave.quantity, d.units)));
  for (Metric m : columns) header += fmt::format(" {:>13}", fmt::format("{} [{}]", shortLabel(m), unit(m)));
  fmt::print(out, "{}\n", header);
  for (std::size_t i : unique) {
    const SweepPosition& p = sweep.positions[i];
    std::string line = fmt::format("  {:>12}", formatNumber(p.at, 3));
    for (Metric m : columns) line += fmt::format(" {:>13}", formatNumber(valueOf(p.metrics, m), tableDecimals(info(m).quantity)));
    fmt::print(out, "{}\n", line);
  }
}

}  // namespace slasim::cli
