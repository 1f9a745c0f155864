#include "summary_printer.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "slasim/io/motion_limits.hpp"
#include "slasim/io/number_text.hpp"

namespace slasim::cli {

namespace {

int decimalsFor(Quantity q) { return q == Quantity::Percent ? 2 : 3; }

std::optional<double> valueOf(const Metrics<double>& m, Metric k) {
  return m.has(k) ? std::optional<double>(m[k]) : std::nullopt;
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

  const Metrics<double>& ride = a.ride();
  fmt::print(out, "Static values at ride height\n");
  auto row = [&](const std::string& label, const std::optional<double>& v, Quantity q) {
    fmt::print(out, "  {:<32}{:>10} {}\n", label, formatNumber(v, decimalsFor(q)), unitName(q, d.units));
  };
  auto metricRow = [&](const std::string& label, Metric m) { row(label, valueOf(ride, m), info(m).quantity); };
  metricRow("caster angle", Metric::Caster);
  metricRow("mechanical trail", Metric::MechanicalTrail);
  metricRow("kingpin inclination", Metric::KingpinInclination);
  metricRow("scrub radius", Metric::ScrubRadius);
  metricRow("spindle length", Metric::SpindleLength);
  metricRow("camber", Metric::Camber);
  metricRow("toe", Metric::Toe);
  metricRow("roll centre height (geometric)", Metric::RollCenterHeight);
  metricRow("roll centre height (kinematic)", Metric::KinematicRollCenterHeight);
  if (ride.has(Metric::FvsaLength)) metricRow("FVSA length", Metric::FvsaLength);
  else fmt::print(out, "  {:<32}{:>10}\n", "FVSA length", "infinite (FVIC at infinity)");
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d)) metricRow(std::string(info(m).label), m);
  if (isFarOrInfinite(ride.svic, kFarAway)) fmt::print(out, "  {:<32}{:>10}\n", "side-view IC", "at infinity");
  for (Metric m : {Metric::SpringLength, Metric::RockerAngle, Metric::MotionRatio, Metric::WheelRate})
    if (applies(m, d)) metricRow(std::string(info(m).label), m);

  fmt::print(out, "\nGains at ride height (exact derivatives, per {} of jounce)\n", len);
  auto gain = [&](const std::string& label, Metric m) {
    const std::optional<double> g = a.statistic(m, Statistic::Gain);
    // Per millimetre, angles and percentages are small numbers: show more decimals.
    const bool small = d.units == Units::Millimetre && info(m).quantity != Quantity::Length;
    fmt::print(out, "  {:<32}{:>10} {}\n", label, formatNumber(g, small ? 5 : 3), statisticUnit(m, Statistic::Gain, Motion::Heave, d.units));
  };
  gain("camber gain", Metric::Camber);
  gain("bump steer (toe gain)", Metric::Toe);
  gain("roll centre height gain", Metric::RollCenterHeight);
  gain("kinematic roll centre gain", Metric::KinematicRollCenterHeight);
  gain("caster gain", Metric::Caster);
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d)) gain(std::string(info(m).label) + " gain", m);
  if (applies(Metric::MotionRatio, d)) gain("motion ratio gain (progression)", Metric::MotionRatio);
  if (applies(Metric::WheelRate, d)) gain("wheel rate gain", Metric::WheelRate);

  fmt::print(out, "\nOver the sweep\n");
  fmt::print(out, "  {:<32}{:>10} deg\n", "largest toe change", formatNumber(a.statistic(Metric::Toe, Statistic::MaxAbsChange), 3));
  fmt::print(out, "  {:<32}{:>10} deg\n", "largest camber change", formatNumber(a.statistic(Metric::Camber, Statistic::MaxAbsChange), 3));
  fmt::print(out, "  {:<32}{:>10} {} to {} {}\n", "roll centre height", formatNumber(a.statistic(Metric::RollCenterHeight, Statistic::Min), 3),
             len, formatNumber(a.statistic(Metric::RollCenterHeight, Statistic::Max), 3), len);
  if (applies(Metric::SpringTravel, d))
    fmt::print(out, "  {:<32}{:>10} {} to {} {}\n", "spring travel", formatNumber(a.statistic(Metric::SpringTravel, Statistic::Min), 3), len,
               formatNumber(a.statistic(Metric::SpringTravel, Statistic::Max), 3), len);
  if (applies(Metric::MotionRatio, d))
    fmt::print(out, "  {:<32}{:>10} to {}\n", "motion ratio", formatNumber(a.statistic(Metric::MotionRatio, Statistic::Min), 3),
               formatNumber(a.statistic(Metric::MotionRatio, Statistic::Max), 3));
  // The rate at ride height can meet its target while the rate at full jounce is a fraction of it.
  if (applies(Metric::WheelRate, d))
    fmt::print(out, "  {:<32}{:>10} to {} {}\n", "wheel rate", formatNumber(a.statistic(Metric::WheelRate, Statistic::Min), 3),
               formatNumber(a.statistic(Metric::WheelRate, Statistic::Max), 3), unit(Metric::WheelRate));
  if (!a.cornering.empty() && a.cornering.back().defined) {
    const CorneringRollCenter& rc = a.cornering.back();
    fmt::print(out, "  {:<32}({:.3f}, {:.3f}) {} (lateral, height) at {:.3f} deg (seed's construction)\n", "cornering roll centre",
               rc.lateral, rc.height, len, rc.roll_angle);
  }

  const std::vector<SummaryItem> items = summaryItems(d, a);
  auto item = [&](const std::string& key) -> const SummaryItem* {
    for (const SummaryItem& i : items)
      if (i.name == key) return &i;
    return nullptr;
  };
  auto summaryRow = [&](const std::string& key, const std::string& label, int decimals = 3) {
    const SummaryItem* i = item(key);
    if (!i) return;
    std::string also;
    if (const auto c = i->quantity ? customaryUnit(*i->quantity, d.units) : std::nullopt; c && i->value)
      also = fmt::format(" ({} {})", formatNumber(*i->value * c->factor, decimals), c->name);
    fmt::print(out, "  {:<32}{:>10} {}{}\n", label, formatNumber(i->value, decimals), i->unit, also);
  };
  if (a.result(Motion::Roll) && a.result(Motion::Roll)->complete()) {
    const Sweep& roll = a.result(Motion::Roll)->sweep;
    fmt::print(out, "\nRoll of the axle (±{:g} deg in {} positions; both wheels on the ground, equal and opposite travel)\n",
               d.analysis.roll, roll.positions.size());
    summaryRow("roll_camber", "roll camber (to the ground)");
    summaryRow("roll_steer", "roll steer (left toe)");
    summaryRow("roll_center_migration", "roll centre lateral migration");
    summaryRow("roll_stiffness_springs", "roll stiffness, springs", 1);
    summaryRow("roll_stiffness_bar", "roll stiffness, anti-roll bar", 1);
    const Metrics<double>& end = roll.positions.back().metrics;
    fmt::print(out, "  at {:+g} deg: camber to the ground {} (left) {} (right) deg, toe {} / {} deg, roll centre ({}, {}) {}\n",
               roll.positions.back().at, formatNumber(valueOf(end, Metric::CamberGroundLeft), 3),
               formatNumber(valueOf(end, Metric::CamberGroundRight), 3), formatNumber(valueOf(end, Metric::ToeLeft), 3),
               formatNumber(valueOf(end, Metric::ToeRight), 3), formatNumber(valueOf(end, Metric::RollCenterLateral), 3),
               formatNumber(valueOf(end, Metric::RollCenterHeight), 3), len);
  }
  if (a.result(Motion::Steer) && a.result(Motion::Steer)->complete()) {
    const Sweep& steer = a.result(Motion::Steer)->sweep;
    fmt::print(out, "\nSteering (rack ±{:g} {} in {} positions, each wheel on the ride-height ground)\n", 0.5 * d.steering->rack_travel,
               len, steer.positions.size());
    summaryRow("ackermann_full_lock", "Ackermann at full lock", 1);
    summaryRow("steering_ratio", "steering ratio at the centre", 2);
    const Metrics<double>& end = steer.positions.back().metrics;
    fmt::print(out, "  at rack {:+g} {}: steer {} (left) {} (right) deg, camber {} deg, caster {} deg\n", steer.positions.back().at, len,
               formatNumber(valueOf(end, Metric::SteerLeft), 2), formatNumber(valueOf(end, Metric::SteerRight), 2),
               formatNumber(valueOf(end, Metric::Camber), 3), formatNumber(valueOf(end, Metric::Caster), 3));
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
  auto shortName = [](Metric m) -> std::string {
    switch (m) {
      case Metric::KingpinInclination: return "KPI";
      case Metric::RollCenterHeight: return "RCH";
      case Metric::KinematicRollCenterHeight: return "kin. RCH";
      case Metric::MechanicalTrail: return "trail";
      case Metric::ScrubRadius: return "scrub";
      case Metric::MotionRatio: return "MR";
      default: return std::string(info(m).name);
    }
  };
  std::string header = fmt::format("  {:>12}", fmt::format("travel [{}]", len));
  for (Metric m : columns) header += fmt::format(" {:>13}", fmt::format("{} [{}]", shortName(m), unit(m)));
  fmt::print(out, "{}\n", header);
  for (std::size_t i : unique) {
    const SweepPosition& p = sweep.positions[i];
    std::string line = fmt::format("  {:>12}", formatNumber(p.at, 3));
    for (Metric m : columns) line += fmt::format(" {:>13}", formatNumber(valueOf(p.metrics, m), decimalsFor(info(m).quantity)));
    fmt::print(out, "{}\n", line);
  }
}

}  // namespace slasim::cli
