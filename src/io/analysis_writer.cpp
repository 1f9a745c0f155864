#include "io/analysis_writer.hpp"

#include <fmt/format.h>

namespace slasim::io {

using json = nlohmann::ordered_json;

namespace {

// Keeps -0 out of the files.
double clean(double x) { return x == 0.0 ? 0.0 : x; }

json point(Frame frame, const Vec3<double>& slasim_point) {
  const Vec3<double> p = fromSlasim(frame, slasim_point);
  return json::array({clean(p.x), clean(p.y), clean(p.z)});
}

// Front-view instant centre as a 3D point (in the plane z = C.z), null at infinity.
json fvicPoint(Frame frame, const Metrics<double>& m, const Pose<double>& pose) {
  if (isFarOrInfinite(m.fvic, kFarAway)) return nullptr;
  return point(frame, {m.fvic.x / m.fvic.w, m.fvic.y / m.fvic.w, pose.contact.z});
}

// Side-view instant centre (coordinates z, y in the plane x = C.x), null at infinity.
json svicPoint(Frame frame, const Metrics<double>& m, const Pose<double>& pose) {
  if (isFarOrInfinite(m.svic, kFarAway)) return nullptr;
  return point(frame, {pose.contact.x, m.svic.y / m.svic.w, m.svic.x / m.svic.w});
}

json metricValues(const Metrics<double>& m) {
  json out = json::object();
  for (int i = 0; i < kMetricCount; ++i)
    out[std::string(kMetricInfo[i].name)] = m.defined[i] ? json(clean(m.values[i])) : json(nullptr);
  return out;
}

json optionalNumber(const std::optional<double>& v) { return v ? json(clean(*v)) : json(nullptr); }

}  // namespace

std::string unitOf(Quantity q, Units units) {
  switch (q) {
    case Quantity::Angle: return "deg";
    case Quantity::Percent: return "%";
    case Quantity::Length: break;
  }
  return std::string(name(units));
}

std::string unitOf(Quantity q, Statistic s, Units units) {
  const std::string base = unitOf(q, units);
  return isPerTravel(s) ? base + "/" + std::string(name(units)) : base;
}

json analysisToJson(const Design& design, const Analysis& a) {
  const Frame frame = design.frame;
  json out;
  out["name"] = design.name;
  out["units"] = std::string(name(design.units));
  out["frame"] = std::string(name(frame));

  const SweepPosition& ride = a.sweep.positions[a.sweep.ride_index];
  json statics = metricValues(ride.metrics);
  statics["fvic"] = fvicPoint(frame, ride.metrics, ride.pose);
  statics["svic"] = svicPoint(frame, ride.metrics, ride.pose);
  out["static"] = statics;

  json summary = json::object();
  for (int i = 0; i < kMetricCount; ++i) {
    if (!applies(static_cast<Metric>(i), design.vehicle)) continue;
    summary[std::string(kMetricInfo[i].name) + "_gain"] = a.gains.defined[i] ? json(clean(a.gains.values[i])) : json(nullptr);
  }
  summary["toe_max_abs_change"] = optionalNumber(a.statistic(Metric::Toe, Statistic::MaxAbsChange));
  summary["camber_max_abs_change"] = optionalNumber(a.statistic(Metric::Camber, Statistic::MaxAbsChange));
  out["summary"] = summary;

  json sweep = json::array();
  for (const SweepPosition& p : a.sweep.positions) {
    json entry = {{"travel", clean(p.travel)}};
    entry.update(metricValues(p.metrics));
    entry["fvic"] = fvicPoint(frame, p.metrics, p.pose);
    entry["svic"] = svicPoint(frame, p.metrics, p.pose);
    entry["points"] = {{"upper_outer", point(frame, p.pose.upper_outer)},
                       {"lower_outer", point(frame, p.pose.lower_outer)},
                       {"tie_rod_outer", point(frame, p.pose.tie_rod_outer)},
                       {"wheel_center", point(frame, p.pose.wheel_center)},
                       {"contact_patch", point(frame, p.pose.contact)}};
    sweep.push_back(entry);
  }
  out["sweep"] = sweep;

  json cornering = json::array();
  for (const CorneringRollCenter& rc : a.cornering) {
    cornering.push_back({{"travel", clean(rc.travel)},
                         {"roll_angle", clean(rc.roll_angle)},
                         {"lateral", rc.defined ? json(clean(rc.lateral)) : json(nullptr)},
                         {"height", rc.defined ? json(clean(rc.height)) : json(nullptr)}});
  }
  out["cornering_roll_center"] = cornering;
  return out;
}

std::string analysisJson(const Design& design, const Analysis& analysis) {
  return analysisToJson(design, analysis).dump(2) + "\n";
}

std::string analysisCsv(const Design& design, const Analysis& a) {
  const std::string length = std::string(name(design.units));
  std::string out = fmt::format("travel [{}]", length);
  for (const MetricInfo& m : kMetricInfo) out += fmt::format(",{} [{}]", m.name, unitOf(m.quantity, design.units));
  out += "\n";
  for (const SweepPosition& p : a.sweep.positions) {
    out += fmt::format("{}", clean(p.travel));
    for (int i = 0; i < kMetricCount; ++i)
      out += p.metrics.defined[i] ? fmt::format(",{}", clean(p.metrics.values[i])) : std::string(",");
    out += "\n";
  }
  return out;
}

json designToJson(const Design& d) {
  json points = json::object();
  for (int i = 0; i < kHardPointCount; ++i) points[std::string(kHardPointNames[i])] = point(d.frame, d.hardpoints.points[i]);
  json vehicle = {{"axle", std::string(name(d.vehicle.axle))},
                  {"wheelbase", d.vehicle.wheelbase},
                  {"cg_height", d.vehicle.cg_height},
                  {"brake_bias_front", d.vehicle.brake_bias_front},
                  {"brakes", std::string(name(d.vehicle.brakes))},
                  {"drive", std::string(name(d.vehicle.drive))}};
  return {{"name", d.name},
          {"units", std::string(name(d.units))},
          {"frame", std::string(name(d.frame))},
          {"hardpoints", points},
          {"vehicle", vehicle},
          {"analysis", {{"travel", d.analysis.travel}, {"steps", d.analysis.steps}}}};
}

std::string designFileText(const Design& d) {
  const json j = designToJson(d);
  std::string out = "{\n";
  out += fmt::format("  \"name\": {},\n  \"units\": {},\n  \"frame\": {},\n  \"hardpoints\": {{\n", j["name"].dump(),
                     j["units"].dump(), j["frame"].dump());
  for (int i = 0; i < kHardPointCount; ++i) {
    const json& p = j["hardpoints"][std::string(kHardPointNames[i])];
    out += fmt::format("    {:<20} [{}, {}, {}]{}\n", "\"" + std::string(kHardPointNames[i]) + "\":", p[0].dump(), p[1].dump(),
                       p[2].dump(), i + 1 < kHardPointCount ? "," : "");
  }
  out += "  },\n  \"vehicle\": " + j["vehicle"].dump() + ",\n  \"analysis\": " + j["analysis"].dump() + "\n}\n";
  return out;
}

}  // namespace slasim::io
