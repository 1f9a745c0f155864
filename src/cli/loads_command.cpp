// slasim loads DESIGN.json [--loads FILE] [--json OUT] [--csv OUT] [--report OUT]
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "summary_printer.hpp"
#include "slasim/api.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/loads_reader.hpp"
#include "slasim/io/loads_writer.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/report/html_report.hpp"

namespace slasim::cli {

namespace {

struct LoadsArgs {
  std::string design, loads, json, csv, report;
  bool strict = false;
};

// A force for the table: one decimal, "-" when there is none.
std::string forceCell(const std::optional<Extreme>& e) { return e ? formatNumber(e->value, 1) : std::string("-"); }
std::string travelCell(const std::optional<Extreme>& e) { return e ? fmt::format("{:+.3f}", e->at + 0.0) : std::string(""); }
std::string factorCell(const std::optional<Extreme>& e) { return e ? formatNumber(e->value, 2) : std::string("-"); }

std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string vectorText(const Design& d, const Vec3<double>& slasim_force) {
  const Vec3<double> v = fromSlasim(d.frame, d.side == Side::Right ? mirrored(slasim_force) : slasim_force);
  return fmt::format("[{:g}, {:g}, {:g}]", v.x + 0.0, v.y + 0.0, v.z + 0.0);
}

// A case's name in the tables: with its motion when that is not heave.
std::string caseLabel(const CaseLoads& c) {
  return c.motion() == Motion::Heave ? c.load_case.name : fmt::format("{} ({})", c.load_case.name, info(c.motion()).name);
}

void printLoadsTables(std::FILE* out, const Design& d, const LoadsAnalysis& a, const Analysis& analysis) {
  const std::string len(name(d.units)), force = io::forceUnit(d.units);
  const Sweep& heave = analysis.heave().sweep;
  std::array<bool, kMotionCount> used{};
  for (const CaseLoads& c : a.cases) used[static_cast<int>(c.motion())] = true;
  fmt::print(out, "{}\n", d.name);
  fmt::print(out, "{} axle, brakes {}, drive {}; frame {}, {} corner; forces in {}, lengths in {}\n", name(d.vehicle.axle),
             name(d.vehicle.brakes), name(d.vehicle.drive), name(d.frame), name(d.side), force, len);
  if (used[static_cast<int>(Motion::Steer)] || used[static_cast<int>(Motion::Roll)]) {
    fmt::print(out, "each heave case at {} positions of the heave sweep, {:+g} {} (rebound) to {:+g} {} (jounce)\n", heave.positions.size(),
               heave.positions.front().at + 0.0, len, heave.positions.back().at + 0.0, len);
    for (Motion m : {Motion::Steer, Motion::Roll}) {
      if (!used[static_cast<int>(m)]) continue;
      const Sweep& sw = analysis.result(m)->sweep;
      const std::string unit = unitName(info(m).quantity, d.units);
      fmt::print(out, "each {} case at {} positions of the {} sweep, {} {:+g} {} to {:+g} {}, on the {} wheel (the design's corner)\n",
                 info(m).name, sw.positions.size(), info(m).name, info(m).label, sw.positions.front().at + 0.0, unit,
                 sw.positions.back().at + 0.0, unit, loadsOnRightWheel(d, m) ? "right" : "left");
    }
    fmt::print(out, "(the 'at' columns give each case's own variable: wheel travel, rack or roll angle)\n\n");
  } else {
    fmt::print(out, "each case at {} positions of the heave sweep, {:+g} {} (rebound) to {:+g} {} (jounce)\n\n", heave.positions.size(),
               heave.positions.front().at + 0.0, len, heave.positions.back().at + 0.0, len);
  }

  fmt::print(out, "Load cases (the ground's force on the tyre at the contact point, chassis axes)\n");
  for (const CaseLoads& c : a.cases) {
    const bool moment = c.load_case.moment.x != 0.0 || c.load_case.moment.y != 0.0 || c.load_case.moment.z != 0.0;
    std::string where;
    if (c.load_case.force.z != 0.0)
      where = c.fore_aft_at_centre ? "; fore-aft part at the wheel centre (reacted inboard)" : "; fore-aft part at the contact point";
    const Vec3<double> m = c.load_case.moment;
    const Vec3<double> m_out = fromSlasim(d.frame, d.side == Side::Right ? Vec3<double>{m.x, -m.y, -m.z} : m);
    fmt::print(out, "  {:<28} force {} {}{}{}\n", caseLabel(c), vectorText(d, c.load_case.force), force,
               moment ? fmt::format(", moment [{:g}, {:g}, {:g}] {}", m_out.x + 0.0, m_out.y + 0.0, m_out.z + 0.0, io::momentUnit(d.units)) : "",
               where);
  }

  bool tubes = false;
  for (int i = 0; i < kMemberCount; ++i) tubes = tubes || a.summary[i].buckling || a.summary[i].yield;
  fmt::print(out, "\nAxial force in each member ({}, tension +), its peak in each case and the travel ({}) where it occurs\n", force, len);
  std::string header = fmt::format("{:<12} {:<28} {:>10} {:>8} {:>12} {:>8}", "member", "case", "tension", "at", "compression", "at");
  if (tubes) header += fmt::format(" {:>11} {:>8} {:>9}", "buckling SF", "at", "yield SF");
  fmt::print(out, "{}\n", header);
  for (int i = 0; i < kMemberCount; ++i) {
    const Member m = static_cast<Member>(i);
    if (!a.has(m)) continue;
    for (std::size_t k = 0; k < a.cases.size(); ++k) {
      const MemberSummary s = a.caseSummary(k, m);
      std::string row = fmt::format("{:<12} {:<28} {:>10} {:>8} {:>12} {:>8}", k == 0 ? std::string(name(m)) : "", caseLabel(a.cases[k]),
                                    forceCell(s.tension), travelCell(s.tension), forceCell(s.compression), travelCell(s.compression));
      if (tubes) row += fmt::format(" {:>11} {:>8} {:>9}", factorCell(s.buckling), travelCell(s.buckling), factorCell(s.yield));
      fmt::print(out, "{}\n", trimmed(row));
    }
  }

  fmt::print(out, "\nWorst of all cases\n");
  fmt::print(out, "{:<12} {:>10}  {:<36} {:>12}  {}\n", "member", "tension", "case, travel", "compression", "case, travel");
  const auto where = [&](const std::optional<Extreme>& e) {
    if (!e) return std::string();
    const CaseLoads& c = a.cases[e->load_case];
    if (c.motion() == Motion::Heave) return fmt::format("{}, {:+.3f} {}", c.load_case.name, e->at + 0.0, len);
    return fmt::format("{}, {}", c.load_case.name, describePosition(c.motion(), e->at, d.units));
  };
  for (int i = 0; i < kMemberCount; ++i) {
    const Member m = static_cast<Member>(i);
    if (!a.has(m)) continue;
    const MemberSummary& s = a.summary[i];
    fmt::print(out, "{}\n", trimmed(fmt::format("{:<12} {:>10}  {:<36} {:>12}  {}", name(m), forceCell(s.tension), where(s.tension),
                                                 forceCell(s.compression), where(s.compression))));
  }
  if (tubes) {
    fmt::print(out, "\nLeast safety factors ({} tubes; Euler buckling with pinned ends, in compression)\n",
               d.tubes.fallback ? "default and own" : "the members'");
    for (int i = 0; i < kMemberCount; ++i) {
      const MemberSummary& s = a.summary[i];
      if (!a.has(static_cast<Member>(i)) || (!s.buckling && !s.yield)) continue;
      fmt::print(out, "{:<12} buckling {:>8}  {:<36} yield {:>8}  {}\n", kMemberNames[i], factorCell(s.buckling), where(s.buckling),
                 factorCell(s.yield), where(s.yield));
    }
  }

  fmt::print(out, "\nSpring force ({}, compression +) over the sweep\n", force);
  for (const CaseLoads& c : a.cases) {
    if (c.positions.empty()) continue;
    const auto [lo, hi] = std::minmax_element(c.positions.begin(), c.positions.end(), [](const LoadPosition& x, const LoadPosition& y) {
      return x.loads.spring_force < y.loads.spring_force;
    });
    const std::size_t ride_index = analysis.result(c.motion())->sweep.ride_index;
    const LoadPosition& ride = c.positions[ride_index < c.positions.size() ? ride_index : 0];
    fmt::print(out, "  {:<28} {:>9} at {}, {} to {}\n", caseLabel(c), formatNumber(ride.loads.spring_force, 1),
               info(c.motion()).zero, formatNumber(lo->loads.spring_force, 1), formatNumber(hi->loads.spring_force, 1));
  }
}

int runLoads(const LoadsArgs& o) {
  Design design = loadDesign(o.design, o.strict);
  const std::string cases_file = o.loads.empty() ? o.design : o.loads;
  if (!o.loads.empty()) api::readLoadsFile(o.loads, design);
  if (design.loads.empty())  // before the outputs are checked, as before
    throw io::InputError(o.design, "loads", "the design has no load cases: give a loads block (docs/loads.md) or --loads FILE");
  std::vector<std::string> inputs = {o.design};
  if (!o.loads.empty()) inputs.push_back(o.loads);
  io::checkOutputs(givenOutputs({&o.json, &o.csv, &o.report}), inputs);

  const api::MemberLoadsResult result = api::loads(design, o.design, cases_file);
  const Analysis& analysis = result.analysis;
  const LoadsAnalysis& loads = result.loads;

  io::Outputs outputs;
  if (!o.json.empty()) outputs.emplace_back(o.json, io::loadsJson(design, loads));
  if (!o.csv.empty()) outputs.emplace_back(o.csv, io::loadsCsv(design, loads));
  if (!o.report.empty()) outputs.emplace_back(o.report, report::loadsReport(design, analysis, loads));
  io::writeOutputs(outputs, inputs);
  std::FILE* console = io::writesToStdout(outputs) ? stderr : stdout;
  printLoadsTables(console, design, loads, analysis);
  printWritten(console, outputs);
  return kExitOk;
}

}  // namespace

Command addLoadsCommand(CLI::App& app) {
  auto o = std::make_shared<LoadsArgs>();
  CLI::App* sub = app.add_subcommand(
      "loads",
      "Forces in the members under the design's load cases (its loads block, or --loads FILE): the static\n"
      "equilibrium at every position of the heave sweep (or the steer or roll sweep a case names), each\n"
      "member's axial force (tension +), the ball joints' forces on the knuckle, the pivot reactions of the\n"
      "arm that carries the rod, the spring force, and with a tubes block each member's stress and Euler\n"
      "buckling safety factor (docs/loads.md).");
  sub->add_option("DESIGN", o->design, "design file (docs/design-file.md) with a spring linkage (actuation)")->required();
  sub->add_option("--loads", o->loads,
                  "load cases from this file instead of the design's: {\"loads\": [{\"name\": ..., \"force\": [x, y, z]}], \"tubes\": {...}}");
  addOutputOption(*sub, "--json", o->json, "write every case at every position, and each member's worst (docs/loads.md); - for standard output");
  addOutputOption(*sub, "--csv", o->csv, "write one row per case and position: every member's force, joint and reaction (units in the header)");
  addOutputOption(*sub, "--report", o->report, "write an HTML report: each member's force against travel per case, the corner at its worst");
  addStrictFlag(*sub, o->strict);
  return {sub, [o] { return runLoads(*o); }};
}

}  // namespace slasim::cli
