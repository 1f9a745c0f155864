#include "slasim/io/loads_writer.hpp"

#include <fmt/format.h>

#include "slasim/io/analysis_writer.hpp"

namespace slasim::io {

namespace {

using json = nlohmann::ordered_json;

// A load case's vectors in the design's frame and side: a force mirrors like a point, a moment
// as a pseudo-vector.
Vec3<double> forceOut(const Design& d, const Vec3<double>& f) { return fromSlasim(d.frame, d.side == Side::Right ? mirrored(f) : f); }
Vec3<double> momentOut(const Design& d, const Vec3<double>& m) {
  return fromSlasim(d.frame, d.side == Side::Right ? Vec3<double>{m.x, -m.y, -m.z} : m);
}

json vec(const Vec3<double>& v) { return json::array({jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)}); }

std::string csvNumber(double x) { return std::isfinite(x) ? fmt::format("{}", x == 0.0 ? 0.0 : x) : std::string(); }
std::string csvNumber(const std::optional<double>& x) { return x ? csvNumber(*x) : std::string(); }

std::string csvText(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Where a member is at its worst: the value, the case and the position in that case's motion
// variable ("travel", "rack" or "roll_angle").
json extremeJson(const std::optional<Extreme>& e, const LoadsAnalysis& a, const char* key) {
  if (!e) return nullptr;
  const CaseLoads& c = a.cases[e->load_case];
  return {{key, jsonNumber(e->value)}, {"case", c.load_case.name}, {std::string(info(c.motion()).variable), jsonNumber(e->at)}};
}

// The joints of a position, by name: on the knuckle.
template <typename F>
void eachJoint(const Design& d, const MemberLoads<double>& l, F&& f) {
  if (!l.strut) f("upper_outer", l.upper_outer);
  f("lower_outer", l.lower_outer);
  f("tie_rod_outer", l.tie_rod_outer);
  if (l.upright_joint) f(uprightJointName(d), l.outer);
  if (l.strut) {
    f("strut_top", l.strut_top);
    f("strut_top_transverse", l.strut_top_transverse);
  }
}

}  // namespace

std::string forceUnit(Units u) { return u == Units::Inch ? "lbf" : "N"; }
std::string momentUnit(Units u) { return u == Units::Inch ? "lbf·in" : "N·mm"; }
std::string stressUnit(Units u) { return u == Units::Inch ? "psi" : "N/mm²"; }

std::string uprightJointName(const Design& d) {
  return d.layout.actuation.kind == ActuationKind::Rocker ? "rod_outer" : "spring_outer";
}

std::string pivotName(const LoadsAnalysis&, const MemberLoads<double>& l, bool front) {
  const bool upper = l.arm == Body::UpperArm;
  return std::string(upper ? "upper_" : "lower_") + (front ? "front_inner" : "rear_inner");
}

json loadsToJson(const Design& d, const LoadsAnalysis& a) {
  const PointWriter vector(d);  // forces turn into the design's frame and side as points do
  json out;
  out["name"] = d.name;
  out["units"] = std::string(name(d.units));
  out["force_unit"] = forceUnit(d.units);
  out["moment_unit"] = momentUnit(d.units);
  out["stress_unit"] = stressUnit(d.units);
  out["frame"] = std::string(name(d.frame));
  out["side"] = std::string(name(d.side));
  json cases = json::array();
  for (const CaseLoads& c : a.cases) {
    json positions = json::array();
    for (const LoadPosition& p : c.positions) {
      const MemberLoads<double>& l = p.loads;
      json members = json::object();
      for (int i = 0; i < kMemberCount; ++i) {
        const Member m = static_cast<Member>(i);
        if (!l.has(m)) continue;
        const auto& t = p.tube[i];
        members[std::string(name(m))] = {{"force", jsonNumber(l[m])},
                                         {"length", jsonNumber(l.length[i])},
                                         {"stress", t ? jsonNumber(t->stress) : json(nullptr)},
                                         {"buckling_safety_factor", t ? jsonNumber(t->buckling) : json(nullptr)},
                                         {"yield_safety_factor", t ? jsonNumber(t->yield_factor) : json(nullptr)}};
      }
      json joints = json::object();
      eachJoint(d, l, [&](const std::string& n, const Vec3<double>& f) { joints[n] = vector(f); });
      json pivots = json::object();
      if (l.rigid_arm) {
        pivots[pivotName(a, l, true)] = vector(l.pivot_front);
        pivots[pivotName(a, l, false)] = vector(l.pivot_rear);
      }
      json position = json::object();
      position[std::string(info(c.motion()).variable)] = jsonNumber(p.at);
      if (c.motion() != Motion::Heave) position["travel"] = jsonNumber(p.travel);  // the corner's wheel travel there
      position["members"] = std::move(members);
      position["joints"] = std::move(joints);
      position["pivot_reactions"] = std::move(pivots);
      position["spring_force"] = jsonNumber(l.spring_force);
      position["rocker_reaction"] = l.rocker ? vector(l.rocker_reaction) : json(nullptr);
      positions.push_back(std::move(position));
    }
    cases.push_back({{"name", c.load_case.name},
                     {"motion", std::string(info(c.motion()).name)},
                     {"force", vec(forceOut(d, c.load_case.force))},
                     {"moment", vec(momentOut(d, c.load_case.moment))},
                     {"fore_aft_at", c.fore_aft_at_centre ? "wheel_center" : "contact_patch"},
                     {"positions", positions}});
  }
  out["loads"] = cases;
  json summary = json::object();
  for (int i = 0; i < kMemberCount; ++i) {
    if (!a.has(static_cast<Member>(i))) continue;
    const MemberSummary& s = a.summary[i];
    summary[std::string(kMemberNames[i])] = {{"max_tension", extremeJson(s.tension, a, "force")},
                                            {"max_compression", extremeJson(s.compression, a, "force")},
                                            {"min_buckling_safety_factor", extremeJson(s.buckling, a, "value")},
                                            {"min_yield_safety_factor", extremeJson(s.yield, a, "value")}};
  }
  out["summary"] = summary;
  return out;
}

std::string loadsJson(const Design& d, const LoadsAnalysis& a) { return jsonText(loadsToJson(d, a)); }

std::string loadsCsv(const Design& d, const LoadsAnalysis& a) {
  const std::string f = forceUnit(d.units), s = stressUnit(d.units);
  const PointWriter vector(d);
  // The columns follow the first position (every position has the same members and joints).
  const LoadPosition* first = nullptr;
  for (const CaseLoads& c : a.cases)
    if (!c.positions.empty()) {
      first = &c.positions.front();
      break;
    }
  // With cases on the steer or roll sweep, each row names its motion and has the variable of its
  // motion in that motion's column (rack, roll angle), beside the corner's wheel travel.
  std::array<bool, kMotionCount> other{};
  bool mixed = false;
  for (const CaseLoads& c : a.cases)
    if (c.motion() != Motion::Heave) other[static_cast<int>(c.motion())] = mixed = true;
  std::string out = fmt::format(mixed ? "case,motion,travel [{}]" : "case,travel [{}]", name(d.units));
  for (int m = 0; m < kMotionCount; ++m)
    if (other[m]) out += fmt::format(",{} [{}]", info(static_cast<Motion>(m)).variable, unitName(info(static_cast<Motion>(m)).quantity, d.units));
  // The spring's axial force is the column spring_force (compression +), not a member column.
  const auto memberColumn = [&](int i) { return a.has(static_cast<Member>(i)) && static_cast<Member>(i) != Member::Spring; };
  for (int i = 0; i < kMemberCount && first; ++i) {
    if (!memberColumn(i)) continue;
    out += fmt::format(",{}_force [{}]", kMemberNames[i], f);
    if (first->tube[i]) {
      out += fmt::format(",{0}_stress [{1}],{0}_buckling_safety_factor,{0}_yield_safety_factor", kMemberNames[i], s);
    }
  }
  const auto vectorColumns = [&](const std::string& n) {
    for (const char* axis : {"x", "y", "z"}) out += fmt::format(",{}_{} [{}]", n, axis, f);
  };
  if (first) {
    eachJoint(d, first->loads, [&](const std::string& n, const Vec3<double>&) { vectorColumns(n); });
    if (first->loads.rigid_arm) {
      vectorColumns(pivotName(a, first->loads, true));
      vectorColumns(pivotName(a, first->loads, false));
    }
    out += fmt::format(",spring_force [{}]", f);
    if (first->loads.rocker) vectorColumns("rocker_reaction");
  }
  out += "\n";
  const auto vectorValues = [&](std::string& row, const Vec3<double>& v) {
    const json j = vector(v);
    for (const json& x : j) row += "," + (x.is_null() ? std::string() : csvNumber(x.get<double>()));
  };
  for (const CaseLoads& c : a.cases)
    for (const LoadPosition& p : c.positions) {
      std::string row = csvText(c.load_case.name);
      if (mixed) row += "," + std::string(info(c.motion()).name);
      row += "," + csvNumber(p.travel);
      for (int m = 0; m < kMotionCount; ++m)
        if (other[m]) row += "," + (static_cast<int>(c.motion()) == m ? csvNumber(p.at) : std::string());
      for (int i = 0; i < kMemberCount; ++i) {
        if (!memberColumn(i)) continue;
        row += "," + csvNumber(p.loads.force[i]);
        if (const auto& t = p.tube[i]) row += "," + csvNumber(t->stress) + "," + csvNumber(t->buckling) + "," + csvNumber(t->yield_factor);
      }
      eachJoint(d, p.loads, [&](const std::string&, const Vec3<double>& v) { vectorValues(row, v); });
      if (p.loads.rigid_arm) {
        vectorValues(row, p.loads.pivot_front);
        vectorValues(row, p.loads.pivot_rear);
      }
      row += "," + csvNumber(p.loads.spring_force);
      if (p.loads.rocker) vectorValues(row, p.loads.rocker_reaction);
      out += row + "\n";
    }
  return out;
}

}  // namespace slasim::io
