#include "cli/summary_printer.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/analysis_writer.hpp"

namespace slasim::cli {

namespace {

std::string number(const std::optional<double>& v, int decimals) {
  if (!v) return "n/a";
  const double x = std::abs(*v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : *v;
  return fmt::format("{:.{}f}", x, decimals);
}

int decimalsFor(Quantity q) { return q == Quantity::Percent ? 2 : 3; }

std::optional<double> rideValue(const Analysis& a, Metric m) {
  const Metrics<double>& r = a.ride();
  return r.has(m) ? std::optional<double>(r[m]) : std::nullopt;
}

std::string describeReach(Reach r) {
  switch (r) {
    case Reach::UpperArmCannotReach: return "the upper arm cannot reach the knuckle";
    case Reach::TieRodCannotReach: return "the tie rod cannot reach the steering arm";
    case Reach::TravelReverses: return "the wheel moves no further that way: its travel reverses";
    case Reach::Ok: break;
  }
  return "";
}

}  // namespace

void printWritten(const std::vector<std::pair<std::string, std::string>>& outputs) {
  if (outputs.empty()) return;
  fmt::print("\n");
  for (const auto& [path, content] : outputs) fmt::print("wrote {}\n", path);
}

std::string describeTravel(double travel, Units units) {
  return fmt::format("{:+.3f} {} of {}", travel, name(units), travel >= 0.0 ? "jounce" : "rebound");
}

std::string describeSweepLimits(const Sweep& sweep, double total_travel, Units units) {
  std::string out;
  for (const auto* limit : {&sweep.rebound_limit, &sweep.jounce_limit}) {
    if (!*limit) continue;
    if (!out.empty()) out += "; ";
    const double end = (*limit)->requested > 0.0 ? 0.5 * total_travel : -0.5 * total_travel;
    out += fmt::format("cannot reach {}: the linkage binds at {} ({})", describeTravel(end, units),
                       describeTravel((*limit)->solution.travel, units), describeReach((*limit)->solution.reach));
  }
  return out;
}

void printAnalysisSummary(std::FILE* out, const Design& d, const Analysis& a) {
  const std::string len = std::string(name(d.units));
  const auto unit = [&](Metric m) { return io::unitOf(info(m).quantity, d.units); };
  const auto gainUnit = [&](Metric m) { return io::unitOf(info(m).quantity, Statistic::Gain, d.units); };
  const Sweep& sweep = a.sweep;
  const double from = sweep.positions.front().travel, to = sweep.positions.back().travel;

  fmt::print(out, "{}\n", d.name);
  fmt::print(out, "{} axle, brakes {}, drive {}; frame {}, lengths in {}, angles in deg (ISO 8855 signs)\n",
             name(d.vehicle.axle), name(d.vehicle.brakes), name(d.vehicle.drive), name(d.frame), len);
  fmt::print(out, "sweep: {} positions from {:+g} {} (rebound) to {:+g} {} (jounce)\n\n", sweep.positions.size(), from,
             len, to, len);

  fmt::print(out, "Static values at ride height\n");
  auto row = [&](const char* label, Metric m) {
    fmt::print(out, "  {:<24}{:>10} {}\n", label, number(rideValue(a, m), decimalsFor(info(m).quantity)), unit(m));
  };
  row("caster angle", Metric::Caster);
  row("mechanical trail", Metric::MechanicalTrail);
  row("kingpin inclination", Metric::KingpinInclination);
  row("scrub radius", Metric::ScrubRadius);
  row("spindle length", Metric::SpindleLength);
  row("camber", Metric::Camber);
  row("roll centre height", Metric::RollCenterHeight);
  if (a.ride().has(Metric::FvsaLength)) row("FVSA length", Metric::FvsaLength);
  else fmt::print(out, "  {:<24}{:>10}\n", "FVSA length", "infinite (FVIC at infinity)");
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d.vehicle)) row(std::string(info(m).label).c_str(), m);
  if (isFarOrInfinite(a.ride().svic, kFarAway)) fmt::print(out, "  {:<24}{:>10}\n", "side-view IC", "at infinity");

  fmt::print(out, "\nGains at ride height (exact derivatives, per {} of jounce)\n", len);
  auto gain = [&](const char* label, Metric m) {
    const std::optional<double> g = a.statistic(m, Statistic::Gain);
    // Per millimetre, angles and percentages are small numbers: show more decimals.
    const bool small = d.units == Units::Millimetre && info(m).quantity != Quantity::Length;
    fmt::print(out, "  {:<24}{:>10} {}\n", label, number(g, small ? 5 : 3), gainUnit(m));
  };
  gain("camber gain", Metric::Camber);
  gain("bump steer (toe gain)", Metric::Toe);
  gain("roll centre height gain", Metric::RollCenterHeight);
  gain("caster gain", Metric::Caster);
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d.vehicle)) gain((std::string(info(m).label) + " gain").c_str(), m);

  fmt::print(out, "\nOver the sweep\n");
  fmt::print(out, "  {:<24}{:>10} deg\n", "largest toe change", number(a.statistic(Metric::Toe, Statistic::MaxAbsChange), 3));
  fmt::print(out, "  {:<24}{:>10} deg\n", "largest camber change",
             number(a.statistic(Metric::Camber, Statistic::MaxAbsChange), 3));
  fmt::print(out, "  {:<24}{:>10} {} to {} {}\n", "roll centre height", number(a.statistic(Metric::RollCenterHeight, Statistic::Min), 3),
             len, number(a.statistic(Metric::RollCenterHeight, Statistic::Max), 3), len);
  if (!a.cornering.empty() && a.cornering.back().defined) {
    const CorneringRollCenter& rc = a.cornering.back();
    fmt::print(out, "  {:<24}({:.3f}, {:.3f}) {} (lateral, height) at {:.3f} deg of roll\n", "cornering roll centre",
               rc.lateral, rc.height, len, rc.roll_angle);
  }

  // A short table: full and half rebound, ride height, half and full jounce.
  std::vector<Metric> columns = {Metric::Camber, Metric::Toe, Metric::Caster, Metric::KingpinInclination,
                                 Metric::MechanicalTrail, Metric::ScrubRadius, Metric::RollCenterHeight};
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d.vehicle)) columns.push_back(m);
  const std::size_t last = sweep.positions.size() - 1, ride = sweep.ride_index;
  std::vector<std::size_t> rows = {0, ride / 2, ride, ride + (last - ride + 1) / 2, last};
  fmt::print(out, "\nSweep ({} of {} positions; the full sweep with --json or --csv)\n", 5, sweep.positions.size());
  std::string header = fmt::format("  {:>12}", fmt::format("travel [{}]", len));
  for (Metric m : columns) header += fmt::format(" {:>12}", fmt::format("{} [{}]", m == Metric::KingpinInclination ? "KPI" : m == Metric::RollCenterHeight ? "RCH" : m == Metric::MechanicalTrail ? "trail" : m == Metric::ScrubRadius ? "scrub" : std::string(info(m).name), unit(m)));
  fmt::print(out, "{}\n", header);
  std::size_t previous = SIZE_MAX;
  for (std::size_t i : rows) {
    if (i == previous) continue;
    previous = i;
    const SweepPosition& p = sweep.positions[i];
    std::string line = fmt::format("  {:>12}", number(p.travel, 3));
    for (Metric m : columns)
      line += fmt::format(" {:>12}", number(p.metrics.has(m) ? std::optional<double>(p.metrics[m]) : std::nullopt,
                                            decimalsFor(info(m).quantity)));
    fmt::print(out, "{}\n", line);
  }
}

}  // namespace slasim::cli
