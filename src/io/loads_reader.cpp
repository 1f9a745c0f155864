#include "slasim/io/loads_reader.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slasim/geometry.hpp"
#include "slasim/io/json_reader.hpp"
#include "slasim/io/loads_writer.hpp"
#include "slasim/io/motion_limits.hpp"
#include "slasim/loads_analysis.hpp"

namespace slasim::io {

namespace {

using ojson = nlohmann::ordered_json;

// A force turns like a point (mirrored in x for a right corner); a moment is a pseudo-vector:
// mirrored in the x = 0 plane it becomes (Mx, -My, -Mz) in the slasim frame.
Vec3<double> mirroredMoment(const Vec3<double>& m) { return {m.x, -m.y, -m.z}; }

// Far beyond any car, yet far from where the equilibrium's products would overflow: forces to
// 10^6 lbf (4.4 MN), moments to 10^8 lbf·in; tubes to 100 in across, moduli and strengths to
// 10^9 psi. Converted to the design's units.
constexpr double kMostForce = 1e6, kMostMoment = 1e8, kMostSize = 100.0, kMostStress = 1e9;  // lbf, lbf·in, in, psi
constexpr double kNewtonsPerPound = 4.4482216152605;

double forceScale(Units u) { return u == Units::Inch ? 1.0 : kNewtonsPerPound; }
double lengthScale(Units u) { return u == Units::Inch ? 1.0 : 25.4; }

Vec3<double> readVector(const Field& f, double most, const std::string& unit) {
  const std::size_t n = f.arraySize();
  if (n != 3) f.fail(fmt::format("must have 3 components [x, y, z], not {}", n));
  Vec3<double> v;
  for (int i = 0; i < 3; ++i) {
    const Field c = f.at(i);
    v[i] = c.number();
    if (!(std::abs(v[i]) <= most)) c.fail(fmt::format("{:g} lies outside the plausible ±{:g} {}", v[i], most, unit));
  }
  return v;
}

double readSize(const Field& f, double most, const std::string& unit) {
  const double v = f.positiveNumber();
  if (!(v <= most)) f.fail(fmt::format("{:g} lies outside the plausible 0 to {:g} {}", v, most, unit));
  return v;
}

Vec3<double> forceIn(const Design& d, const Vec3<double>& v) {
  const Vec3<double> s = toSlasim(d.frame, v);
  return d.side == Side::Right ? mirrored(s) : s;
}

Vec3<double> momentIn(const Design& d, const Vec3<double>& v) {
  const Vec3<double> s = toSlasim(d.frame, v);
  return d.side == Side::Right ? mirroredMoment(s) : s;
}

ojson vectorJson(const Vec3<double>& v) {
  const auto n = [](double x) { return x == 0.0 ? 0.0 : x; };
  return ojson::array({n(v.x), n(v.y), n(v.z)});
}

// Which members a design has as two-force members, by the reason one is not.
std::string notATube(const Design& d, Member m) {
  const ActuationLayout& al = d.layout.actuation;
  if (m == Member::Spring) return "the spring is not a tube (its force is the spring's; give the rod's or the links' tubes)";
  if (m == Member::Rod && al.kind != ActuationKind::Rocker) return "the design has no rod (actuation.rod)";
  if (m == Member::DropLink && !al.bar) return "the design has no anti-roll bar (actuation.anti_roll_bar)";
  const bool upper = m == Member::UpperFront || m == Member::UpperRear, lower = m == Member::LowerFront || m == Member::LowerRear;
  if ((upper && al.body == Body::UpperArm) || (lower && al.body == Body::LowerArm))
    return fmt::format("the {} arm carries the {}: it is one rigid body, and its legs carry no single axial force",
                       upper ? "upper" : "lower", al.kind == ActuationKind::Rocker ? "rod" : "spring");
  return "";
}

Tube readTube(const Field& f, Units u) {
  f.allowOnly({"od", "wall", "modulus", "yield"});
  const std::string length(name(u)), stress = stressUnit(u);
  const double most_size = kMostSize * lengthScale(u), most_stress = kMostStress * forceScale(u) / (lengthScale(u) * lengthScale(u));
  Tube t;
  t.od = readSize(f["od"], most_size, length);
  const Field wall = f["wall"];
  t.wall = readSize(wall, most_size, length);
  if (!(t.wall < 0.5 * t.od)) wall.fail(fmt::format("must be less than half the outside diameter ({:g}), not {:g}", 0.5 * t.od, t.wall));
  t.modulus = readSize(f["modulus"], most_stress, stress);
  if (auto y = f.optional("yield")) t.yield = readSize(*y, most_stress, stress);
  return t;
}

ojson tubeJson(const Tube& t) {
  ojson j = {{"od", t.od}, {"wall", t.wall}, {"modulus", t.modulus}};
  if (t.yield) j["yield"] = *t.yield;
  return j;
}

void requireSpring(const Field& f, const Design& d) {
  if (!d.layout.actuation.has()) f.fail(std::string(describe(Equilibrium::NoSpring)));
}

}  // namespace

bool carriesAxialForce(const Design& d, Member m) {
  const ActuationLayout& al = d.layout.actuation;
  const bool upper = m == Member::UpperFront || m == Member::UpperRear, lower = m == Member::LowerFront || m == Member::LowerRear;
  if ((upper && al.body == Body::UpperArm) || (lower && al.body == Body::LowerArm)) return false;
  if (m == Member::Rod) return al.kind == ActuationKind::Rocker;
  if (m == Member::DropLink) return al.bar;
  return true;
}

std::optional<LoadTarget> loadTargetOf(const Design& d, const std::string& case_name, const std::string& metric,
                                       const std::string& statistic, Statistic& statistic_out, LoadTargetProblem& why) {
  LoadTarget lt;
  lt.case_name = case_name;
  std::string cases;
  bool found = false;
  for (std::size_t i = 0; i < d.loads.size(); ++i) {
    cases += (i ? ", \"" : "\"") + d.loads[i].name + "\"";
    if (d.loads[i].name == case_name) lt.load_case = i, lt.motion = d.loads[i].motion, found = true;
  }
  if (!found) {
    why = {"case", fmt::format("\"{}\" is not a load case of the design (its cases: {})", case_name, cases)};
    return std::nullopt;
  }
  std::string members;
  for (int i = 0; i < kMemberCount; ++i)
    if (carriesAxialForce(d, static_cast<Member>(i))) members += std::string(members.empty() ? "" : ", ") + std::string(kMemberNames[i]) + "_force";
  const std::string buckling_suffix = "_buckling_safety_factor", force_suffix = "_force";
  const auto ends = [&](const std::string& suffix) {
    return metric.size() > suffix.size() && metric.compare(metric.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  std::optional<Member> member;
  if (ends(buckling_suffix)) {
    lt.quantity = LoadQuantity::BucklingSafetyFactor;
    member = memberFromName(metric.substr(0, metric.size() - buckling_suffix.size()));
  } else if (ends(force_suffix)) {
    member = memberFromName(metric.substr(0, metric.size() - force_suffix.size()));
  }
  if (!member || !carriesAxialForce(d, *member)) {
    why = {"metric", fmt::format("unknown loads metric \"{}\" for this design (expected a member's force: {}; or "
                                 "NAME_buckling_safety_factor of a member with a tube)", metric, members)};
    return std::nullopt;
  }
  lt.member = *member;
  if (lt.quantity == LoadQuantity::BucklingSafetyFactor && (lt.member == Member::Spring || !d.tubes.of(lt.member))) {
    why = {"metric", fmt::format("{} needs a tube for {} (the design's tubes block; the spring has none)", metric, name(lt.member))};
    return std::nullopt;
  }
  const bool factor = lt.quantity == LoadQuantity::BucklingSafetyFactor;
  const std::vector<std::string> allowed = factor ? std::vector<std::string>{"static", "min", "max"}
                                                  : std::vector<std::string>{"static", "slope", "max_abs_change", "min", "max", "max_abs"};
  if (std::find(allowed.begin(), allowed.end(), statistic) == allowed.end()) {
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    why = {"statistic", fmt::format("\"{}\" is not a statistic of {} (expected one of: {})", statistic, metric, list)};
    return std::nullopt;
  }
  lt.magnitude = statistic == "max_abs";
  statistic_out = lt.magnitude ? Statistic::Max : *statisticFromName(statistic);
  return lt;
}

std::string foreAftAxis(const Design& d) { return d.frame == Frame::Slasim ? "z" : "x"; }

void readLoads(const Field& loads, Design& d) {
  requireSpring(loads, d);
  const std::size_t n = loads.arraySize();
  if (n == 0) loads.fail("must list at least one load case ({\"name\": ..., \"force\": [x, y, z]})");
  std::vector<LoadCase> cases;
  for (std::size_t i = 0; i < n; ++i) {
    const Field c = loads.at(i);
    c.requireObject();
    c.allowOnly({"name", "force", "moment", "motion"});
    LoadCase lc;
    const Field name = c["name"];
    lc.name = name.string();
    if (lc.name.empty()) name.fail("must not be empty");
    for (std::size_t j = 0; j < cases.size(); ++j)
      if (cases[j].name == lc.name) name.fail(fmt::format("\"{}\" is the name of loads[{}] too: each case needs its own", lc.name, j));
    const Field force = c["force"];
    lc.force = forceIn(d, readVector(force, kMostForce * forceScale(d.units), forceUnit(d.units)));
    if (auto m = c.optional("moment"))
      lc.moment = momentIn(d, readVector(*m, kMostMoment * forceScale(d.units) * lengthScale(d.units), momentUnit(d.units)));
    if (auto m = c.optional("motion")) {
      lc.motion = *motionFromName(m->word({"heave", "steer", "roll"}));
      if (lc.motion == Motion::Steer && !d.steering)
        m->fail("a steer case needs a design that steers (its steering block: rack_travel, steps)");
      const ActuationLayout& al = d.layout.actuation;
      if (lc.motion != Motion::Heave && al.bar && !al.bar_rate)
        m->fail(fmt::format("a {} case twists the anti-roll bar: give its rate (actuation.anti_roll_bar.rate), which sets the drop "
                            "link's force", info(lc.motion).name));
    }
    if (!foreAftAtCentre(d.vehicle, lc)) {
      const bool braking = lc.force.z < 0.0;
      force.fail(fmt::format("has a {} part ({} {:g} {}) but vehicle.{} is \"none\": the axle cannot react it", braking ? "braking" : "traction",
                             foreAftAxis(d), lc.force.z, forceUnit(d.units),
                             braking ? "brakes" : "drive"));
    }
    cases.push_back(std::move(lc));
  }
  d.loads = std::move(cases);
}

void readTubes(const Field& tubes, Design& d) {
  requireSpring(tubes, d);
  tubes.requireObject();
  Tubes t;
  for (const auto& [key, value] : tubes.raw().items()) {
    (void)value;
    if (key == "default") continue;
    const std::optional<Member> m = memberFromName(key);
    if (!m) {
      std::string names;
      for (std::string_view s : kMemberNames)
        if (s != "spring") names += ", " + std::string(s);
      tubes[key].fail("unknown member (expected: default" + names + ")");
    }
    const std::string why = notATube(d, *m);
    if (!why.empty()) tubes[key].fail(why);
    t.own[static_cast<int>(*m)] = readTube(tubes[key], d.units);
  }
  if (auto f = tubes.optional("default")) t.fallback = readTube(*f, d.units);
  if (t.empty()) tubes.fail("must give a default tube or a member's ({\"default\": {\"od\": ..., \"wall\": ..., \"modulus\": ...}})");
  d.tubes = t;
}

namespace {

void loadsFileFromJson(const json& j, const std::string& path, Design& d) {
  const Field root(path, j);
  root.requireObject();
  root.allowOnly({"loads", "tubes"});
  if (auto t = root.optional("tubes")) readTubes(*t, d);
  readLoads(root["loads"], d);
}

}  // namespace

void readLoadsFile(const std::string& path, Design& d) { loadsFileFromJson(parseJsonFile(path), path, d); }

void parseLoadsFile(const std::string& text, const std::string& label, Design& d) { loadsFileFromJson(parseJsonText(text, label), label, d); }

LoadsAnalysis loadsOf(const std::string& file, const Design& d, const Analysis& a) {
  if (d.loads.empty()) throw InputError(file, "loads", "the design has no load cases: give a loads block (docs/loads.md) or --loads FILE");
  LoadSweeps sweeps{};
  for (const MotionResult& m : a.motions) sweeps[static_cast<int>(m.motion())] = &m.sweep;
  LoadsResult r = analyzeLoads(d, a.corner, sweeps, d.loads, d.tubes);
  if (r.problem) {
    const LoadsProblem& p = *r.problem;
    const LoadCase& c = d.loads[p.load_case];
    if (p.why == Equilibrium::NoMotion)
      throw InputError(file, fmt::format("loads[{}].motion", p.load_case), fmt::format("\"{}\": {}", c.name, describe(p.why)));
    throw InputError(file, fmt::format("loads[{}]", p.load_case),
                     fmt::format("\"{}\" at {}: {}", c.name, describePosition(c.motion, p.at, d.units), describe(p.why)));
  }
  return std::move(r.analysis);
}

ojson loadsToJson(const Design& d) {
  if (d.loads.empty()) return nullptr;
  ojson out = ojson::array();
  for (const LoadCase& c : d.loads) {
    const Vec3<double> f = fromSlasim(d.frame, d.side == Side::Right ? mirrored(c.force) : c.force);
    ojson j = {{"name", c.name}, {"force", vectorJson(f)}};
    if (c.moment.x != 0.0 || c.moment.y != 0.0 || c.moment.z != 0.0)
      j["moment"] = vectorJson(fromSlasim(d.frame, d.side == Side::Right ? mirroredMoment(c.moment) : c.moment));
    if (c.motion != Motion::Heave) j["motion"] = std::string(info(c.motion).name);
    out.push_back(j);
  }
  return out;
}

ojson tubesToJson(const Design& d) {
  if (d.tubes.empty()) return nullptr;
  ojson out = ojson::object();
  if (d.tubes.fallback) out["default"] = tubeJson(*d.tubes.fallback);
  for (int i = 0; i < kMemberCount; ++i)
    if (const auto& t = d.tubes.own[i]) out[std::string(kMemberNames[i])] = tubeJson(*t);
  return out;
}

}  // namespace slasim::io
