#include "slasim/io/analysis_writer.hpp"

#include <cmath>
#include <functional>
#include <utility>

#include <fmt/format.h>

#include "slasim/io/loads_reader.hpp"

namespace slasim::io {

using json = nlohmann::ordered_json;

namespace {

// Keeps -0 out of the files; a non-finite number (which the core never lets through) is null.
json number(double x) { return jsonNumber(x); }

// The metrics a motion's entries list for a design: those of the motion that apply, and as null
// where they do not: (in heave and steer) the anti-features, as the seed's output has them, and
// a direct-acting spring's rocker angle, so that every design with an actuation block has the
// same spring keys.
std::vector<Metric> columns(Motion motion, const Design& d) {
  std::vector<Metric> out;
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric m = static_cast<Metric>(i);
    if (!belongsTo(m, motion)) continue;
    const Needs needs = info(m).needs;
    const bool anti = needs == Needs::AntiDive || needs == Needs::AntiLift || needs == Needs::AntiSquat;
    const bool spring_key = needs == Needs::Rocker && d.layout.actuation.has();
    if (anti || spring_key || applies(m, d)) out.push_back(m);
  }
  return out;
}

void addMetricValues(json& out, const Metrics<double>& m, const std::vector<Metric>& which) {
  for (Metric k : which) out[std::string(info(k).name)] = m.has(k) ? number(m[k]) : json(nullptr);
}

json metricValues(const Metrics<double>& m, const std::vector<Metric>& which) {
  json out = json::object();
  addMetricValues(out, m, which);
  return out;
}

// Front-view instant centre as a 3D point (in the plane z = C.z), null at infinity.
json fvicPoint(const PointWriter& point, const Metrics<double>& m, const Pose<double>& pose) {
  if (isFarOrInfinite(m.fvic, kFarAway)) return nullptr;
  return point({m.fvic.x / m.fvic.w, m.fvic.y / m.fvic.w, pose.contact.z});
}

// Side-view instant centre (coordinates z, y in the plane x = C.x), null at infinity.
json svicPoint(const PointWriter& point, const Metrics<double>& m, const Pose<double>& pose) {
  if (isFarOrInfinite(m.svic, kFarAway)) return nullptr;
  return point({pose.contact.x, m.svic.y / m.svic.w, m.svic.x / m.svic.w});
}

json posePoints(const PointWriter& point, const Pose<double>& p, const Corner<double>& c) {
  json out = json::object();
  withLinkage(c, p, [&](const auto&, const auto& s) {
    for (const auto& [hp, x] : movingPoints(s)) out[std::string(name(hp))] = point(x);
  });
  out["wheel_center"] = point(p.wheel_center);
  out["contact_patch"] = point(p.contact);
  if (c.actuation && c.actuation->layout.kind != ActuationKind::Strut) {
    const ActuationPose<double>& a = p.actuation;
    const bool rocker = c.actuation->layout.kind == ActuationKind::Rocker;
    out[rocker ? "rod.outer" : "spring.outer"] = point(a.outer);
    if (rocker) {
      out["rod.inner"] = point(a.rod_inner);
      out["spring.rocker"] = point(a.spring_end);
      if (c.actuation->layout.bar) {
        out["anti_roll_bar.rocker"] = point(a.bar_rocker);
        out["anti_roll_bar.arm_end"] = point(a.bar_arm_end);
      }
    }
  }
  return out;
}

}  // namespace

json PointWriter::operator()(const Vec3<double>& slasim_point) const {
  const Vec3<double> p = fromSlasim(frame_, side_ == Side::Right ? mirrored(slasim_point) : slasim_point);
  return json::array({number(p.x), number(p.y), number(p.z)});
}

json analysisToJson(const Design& design, const Analysis& a) {
  const PointWriter point(design);
  json out;
  out["name"] = design.name;
  out["units"] = std::string(name(design.units));
  out["frame"] = std::string(name(design.frame));
  out["side"] = std::string(name(design.side));

  const SweepPosition& ride = a.heave().sweep.ride();
  json statics = metricValues(ride.metrics, columns(Motion::Heave, design));
  statics["fvic"] = fvicPoint(point, ride.metrics, ride.pose());
  statics["svic"] = svicPoint(point, ride.metrics, ride.pose());
  out["static"] = std::move(statics);

  json summary = json::object();
  for (const SummaryItem& item : summaryItems(design, a)) summary[item.name] = jsonNumber(item.value);
  out["summary"] = std::move(summary);

  // Each motion's sweep under its registry key: its variable, its metrics, and what its row
  // says each position writes besides.
  for (const MotionResult& r : a.motions) {
    const MotionInfo& mi = info(r.motion());
    const std::vector<Metric> which = columns(r.motion(), design);
    json list = json::array();
    for (const SweepPosition& p : r.sweep.positions) {
      json entry = {{std::string(mi.variable), number(p.at)}};
      addMetricValues(entry, p.metrics, which);
      if (mi.writes & kWritesInstantCentres) {
        entry["fvic"] = fvicPoint(point, p.metrics, p.pose());
        entry["svic"] = svicPoint(point, p.metrics, p.pose());
      }
      if (mi.writes & kWritesPoints)
        entry["points"] = posePoints(point, mi.both_wheels && design.side == Side::Right ? p.state.right : p.state.left, a.corner);
      list.push_back(std::move(entry));
    }
    out[std::string(mi.json_key)] = std::move(list);
  }

  json cornering = json::array();
  for (const CorneringRollCenter& rc : a.cornering) {
    cornering.push_back({{"travel", number(rc.travel)},
                         {"roll_angle", number(rc.roll_angle)},
                         {"lateral", rc.defined ? number(rc.lateral) : json(nullptr)},
                         {"height", rc.defined ? number(rc.height) : json(nullptr)}});
  }
  out["cornering_roll_center"] = std::move(cornering);
  return out;
}

json jsonNumber(double x) { return std::isfinite(x) ? json(x == 0.0 ? 0.0 : x) : json(nullptr); }
json jsonNumber(const std::optional<double>& x) { return x ? jsonNumber(*x) : json(nullptr); }

std::string jsonText(const json& j) { return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n"; }

std::string analysisJson(const Design& design, const Analysis& analysis) { return jsonText(analysisToJson(design, analysis)); }

std::string motionCsv(const Design& design, const MotionResult& r) {
  const Motion motion = r.sweep.motion;
  const std::vector<Metric> which = columns(motion, design);
  std::string out = fmt::format("{} [{}]", info(motion).variable, unitName(info(motion).quantity, design.units));
  for (Metric m : which) out += fmt::format(",{} [{}]", info(m).name, unitName(info(m).quantity, design.units));
  out += "\n";
  for (const SweepPosition& p : r.sweep.positions) {
    out += fmt::format("{}", p.at == 0.0 ? 0.0 : p.at);
    for (Metric m : which) out += p.metrics.has(m) ? fmt::format(",{}", p.metrics[m] == 0.0 ? 0.0 : p.metrics[m]) : std::string(",");
    out += "\n";
  }
  return out;
}

std::string analysisCsv(const Design& design, const Analysis& a) { return motionCsv(design, a.heave()); }

std::vector<Metric> motionColumns(Motion motion, const Design& design) { return columns(motion, design); }

namespace {

json unitsOf(const std::function<std::string(Units)>& unit) {
  json out = json::object();
  for (Units u : {Units::Inch, Units::Millimetre}) out[std::string(name(u))] = unit(u);
  return out;
}

json quantityName(const std::optional<Quantity>& q) { return q ? json(std::string(name(*q))) : json(nullptr); }

}  // namespace

json metadataToJson() {
  json quantities = json::array();
  for (int i = 0; i < kQuantityCount; ++i) {
    const Quantity q = static_cast<Quantity>(i);
    quantities.push_back({{"name", std::string(name(q))}, {"unit", unitsOf([q](Units u) { return unitName(q, u); })},
                          {"decimals", tableDecimals(q)}});
  }
  json motions = json::array();
  for (const MotionInfo& m : kMotionInfo)
    motions.push_back({{"name", std::string(m.name)},
                       {"variable", std::string(m.variable)},
                       {"label", std::string(m.label)},
                       {"quantity", std::string(name(m.quantity))},
                       {"unit", unitsOf([&m](Units u) { return unitName(m.quantity, u); })},
                       {"axis", std::string(m.axis)},
                       {"zero", std::string(m.zero)}});
  json metrics = json::array();
  for (const MetricInfo& m : kMetricInfo) {
    json of = json::array();
    for (const MotionInfo& motion : kMotionInfo)
      if (belongsTo(m.metric, motion.motion)) of.push_back(std::string(motion.name));
    metrics.push_back({{"name", std::string(m.name)},
                       {"label", std::string(m.label)},
                       {"short_label", std::string(shortLabel(m.metric))},
                       {"quantity", std::string(name(m.quantity))},
                       {"unit", unitsOf([&m](Units u) { return unitName(m.quantity, u); })},
                       {"decimals", tableDecimals(m.quantity)},
                       {"motions", of},
                       {"description", std::string(m.description)}});
  }
  json summary = json::array();
  for (const SummaryInfo& row : kSummaryInfo) {
    auto add = [&](Metric m) {
      const std::optional<Quantity> q = summaryQuantity(row.summary, m);
      summary.push_back({{"key", summaryKey(row.summary, m)},
                         {"label", summaryLabel(row.summary, m)},
                         {"short_label", summaryShortLabel(row.summary, m)},
                         {"motion", std::string(info(row.motion).name)},
                         {"metric", std::string(info(m).name)},
                         {"statistic", std::string(name(row.statistic))},
                         {"quantity", quantityName(q)},
                         {"unit", unitsOf([&](Units u) { return summaryUnit(row.summary, m, u); })},
                         {"decimals", tableDecimals(q)},
                         {"description", std::string(row.description)}});
    };
    if (row.summary != Summary::Gain) {
      add(row.metric);
      continue;
    }
    for (const MetricInfo& m : kMetricInfo)
      if (belongsTo(m.metric, row.motion)) add(m.metric);
  }
  json statistics = json::array();
  for (std::string_view s : kStatisticNames) statistics.push_back(std::string(s));
  return {{"quantities", quantities}, {"motions", motions}, {"metrics", metrics}, {"statistics", statistics}, {"summary", summary}};
}

json designToJson(const Design& d) {
  const PointWriter point(d);
  json points = json::object();
  for (int i = 0; i < kHardPointCount; ++i) {
    const HardPoint p = static_cast<HardPoint>(i);
    if (inHardpointsBlock(p) && d.points.has(p)) points[std::string(kHardPointNames[i])] = point(d.hardpoints[p]);
  }
  json vehicle = {{"axle", std::string(name(d.vehicle.axle))},
                  {"wheelbase", d.vehicle.wheelbase},
                  {"cg_height", d.vehicle.cg_height},
                  {"brake_bias_front", d.vehicle.brake_bias_front},
                  {"brakes", std::string(name(d.vehicle.brakes))},
                  {"drive", std::string(name(d.vehicle.drive))}};
  if (d.vehicle.rim_radius) vehicle["rim_radius"] = *d.vehicle.rim_radius;
  json out = {{"name", d.name}};
  if (!d.description.empty()) out["description"] = d.description;
  out["units"] = std::string(name(d.units));
  out["frame"] = std::string(name(d.frame));
  if (d.side == Side::Right) out["side"] = "right";
  if (d.layout.suspension != Suspension::DoubleWishbone) out["suspension"] = std::string(name(d.layout.suspension));
  out["hardpoints"] = points;
  if (d.layout.wheel.form == WheelForm::Angles)
    out["wheel"] = {{"static_camber", d.layout.wheel.static_camber}, {"static_toe", d.layout.wheel.static_toe}};
  out["vehicle"] = vehicle;
  out["analysis"] = {{"travel", d.analysis.travel}, {"steps", d.analysis.steps}, {"roll", d.analysis.roll},
                     {"roll_steps", d.analysis.roll_steps}};
  if (d.steering) {
    json s = {{"rack_travel", d.steering->rack_travel}, {"steps", d.steering->steps}};
    if (d.steering->c_factor) s["c_factor"] = *d.steering->c_factor;
    out["steering"] = s;
  }
  const ActuationLayout& al = d.layout.actuation;
  if (al.has()) {
    using P = HardPoint;
    const auto& h = d.hardpoints;
    const char* body = al.body == Body::LowerArm ? "lower_arm" : al.body == Body::UpperArm ? "upper_arm" : "upright";
    json a;
    json spring;
    if (al.kind == ActuationKind::Strut) {
      spring = {{"on", "strut"}};
    } else if (al.kind == ActuationKind::Rocker) {
      a["rod"] = {{"on", body}, {"outer", point(h[P::RodOuter])}, {"inner", point(h[P::RodInner])}};
      a["rocker"] = {{"axis", {point(h[P::RockerAxisA]), point(h[P::RockerAxisB])}}};
      spring = {{"rocker", point(h[P::SpringRocker])}, {"chassis", point(h[P::SpringChassis])}};
    } else {
      spring = {{"on", body}, {"outer", point(h[P::SpringOuter])}, {"chassis", point(h[P::SpringChassis])}};
    }
    if (al.rate) spring["rate"] = *al.rate;
    if (al.rate) spring["preload"] = al.preload;
    a["spring"] = spring;
    if (al.bar) {
      json bar = {{"rocker", point(h[P::BarRocker])}, {"arm_end", point(h[P::BarArmEnd])},
                  {"axis", {point(h[P::BarAxisA]), point(h[P::BarAxisB])}}};
      if (al.bar_rate) bar["rate"] = *al.bar_rate;
      a["anti_roll_bar"] = bar;
    }
    out["actuation"] = a;
  }
  if (!d.tubes.empty()) out["tubes"] = tubesToJson(d);
  if (!d.loads.empty()) out["loads"] = loadsToJson(d);
  return out;
}

std::string designFileText(const Design& d) {
  // Laid out like the shipped examples: one line per hard point, other blocks on one line each.
  const json j = designToJson(d);
  std::string out = "{\n";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    out += first ? "" : ",\n";
    first = false;
    if (key == "hardpoints") {
      out += "  \"hardpoints\": {\n";
      std::size_t i = 0;
      for (const auto& [point, xyz] : value.items()) {
        out += fmt::format("    {:<20} [{}, {}, {}]{}\n", "\"" + point + "\":", xyz[0].dump(), xyz[1].dump(), xyz[2].dump(),
                           ++i < value.size() ? "," : "");
      }
      out += "  }";
    } else if (key == "loads") {
      out += "  \"loads\": [\n";  // one case per line
      std::size_t i = 0;
      for (const auto& c : value) out += "    " + c.dump(-1, ' ', false, json::error_handler_t::replace) + (++i < value.size() ? ",\n" : "\n");
      out += "  ]";
    } else {
      out += fmt::format("  \"{}\": {}", key, value.dump(-1, ' ', false, json::error_handler_t::replace));
    }
  }
  return out + "\n}\n";
}

}  // namespace slasim::io
