#include "slasim/io/analysis_writer.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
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
  out.reserve(kMetricCount);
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

// The JSON's number: -0 as 0, NaN (null) where it is not finite.
// Adding +0 turns -0 into 0 and leaves every other number as it is, without a branch on the value.
double tableNumber(double x) { return std::isfinite(x) ? x + 0.0 : std::nan(""); }

// A point in the design's frame and side, as PointWriter writes it.
Vec3<double> filePoint(const Design& d, const Vec3<double>& slasim_point) {
  return fromSlasim(d.frame, d.side == Side::Right ? mirrored(slasim_point) : slasim_point);
}

void push(PointColumn& c, const Design& d, const std::optional<Vec3<double>>& slasim_point) {
  c.defined.push_back(slasim_point ? 1 : 0);
  const Vec3<double> p = slasim_point ? filePoint(d, *slasim_point) : Vec3<double>{std::nan(""), std::nan(""), std::nan("")};
  for (double x : {p.x, p.y, p.z}) c.xyz.push_back(tableNumber(x));
}

// Front-view instant centre as a 3D point (in the plane z = C.z), none at infinity.
std::optional<Vec3<double>> fvicPoint(const Metrics<double>& m, const Pose<double>& pose) {
  if (isFarOrInfinite(m.fvic, kFarAway)) return std::nullopt;
  return Vec3<double>{m.fvic.x / m.fvic.w, m.fvic.y / m.fvic.w, pose.contact.z};
}

// Side-view instant centre (coordinates z, y in the plane x = C.x), none at infinity.
std::optional<Vec3<double>> svicPoint(const Metrics<double>& m, const Pose<double>& pose) {
  if (isFarOrInfinite(m.svic, kFarAway)) return std::nullopt;
  return Vec3<double>{pose.contact.x, m.svic.y / m.svic.w, m.svic.x / m.svic.w};
}

// Calls f(name, slasim point) for each point a position writes under "points".
template <typename F>
void eachPosePoint(const Pose<double>& p, const Corner<double>& c, F&& f) {
  withLinkage(c, p, [&](const auto&, const auto& s) {
    for (const auto& [hp, x] : movingPoints(s)) f(name(hp), x);
  });
  f("wheel_center", p.wheel_center);
  f("contact_patch", p.contact);
  if (c.actuation && c.actuation->layout.kind != ActuationKind::Strut) {
    const ActuationPose<double>& a = p.actuation;
    const bool rocker = c.actuation->layout.kind == ActuationKind::Rocker;
    f(rocker ? "rod.outer" : "spring.outer", a.outer);
    if (rocker) {
      f("rod.inner", a.rod_inner);
      f("spring.rocker", a.spring_end);
      if (c.actuation->layout.bar) {
        f("anti_roll_bar.rocker", a.bar_rocker);
        f("anti_roll_bar.arm_end", a.bar_arm_end);
      }
    }
  }
}

json pointJson(const PointColumn& c, std::size_t i) {
  if (!c.defined[i]) return nullptr;
  return json::array({jsonNumber(c.xyz[3 * i]), jsonNumber(c.xyz[3 * i + 1]), jsonNumber(c.xyz[3 * i + 2])});
}

}  // namespace

json PointWriter::operator()(const Vec3<double>& slasim_point) const {
  const Vec3<double> p = fromSlasim(frame_, side_ == Side::Right ? mirrored(slasim_point) : slasim_point);
  return json::array({number(p.x), number(p.y), number(p.z)});
}

AnalysisColumns analysisColumns(const Design& design, const Analysis& a, bool points) {
  AnalysisColumns out;
  out.name = design.name;
  out.units = name(design.units);
  out.frame = name(design.frame);
  out.side = name(design.side);

  // Each vector reserved at its size: grown one element at a time, a result's twenty-odd vectors
  // took about 1 us of these columns' 9 us in reallocations (perf, the baseline).
  const SweepPosition& ride = a.heave().sweep.ride();
  const std::vector<Metric> heave = columns(Motion::Heave, design);
  out.statics.reserve(heave.size());
  for (Metric k : heave)
    out.statics.push_back({info(k).name, ride.metrics.has(k) ? tableNumber(ride.metrics[k]) : std::nan("")});
  push(out.static_fvic, design, fvicPoint(ride.metrics, ride.pose()));
  push(out.static_svic, design, svicPoint(ride.metrics, ride.pose()));

  const auto summary = summaryValues(design, a);
  out.summary.reserve(summary.size());
  for (const auto& [key, value] : summary) out.summary.push_back({key, value ? tableNumber(*value) : std::nan("")});

  // Each motion's sweep under its registry key: its variable, its metrics, and what its row
  // says each position writes besides.
  out.motions.reserve(a.motions.size());
  for (const MotionResult& r : a.motions) {
    const MotionInfo& mi = info(r.motion());
    const std::vector<Metric> which = columns(r.motion(), design);
    MotionColumns m;
    m.key = mi.json_key;
    m.size = r.sweep.positions.size();
    m.names.reserve(which.size() + 1);
    m.names.push_back(mi.variable);
    for (Metric k : which) m.names.push_back(info(k).name);
    m.values.resize(m.names.size() * m.size);
    m.instant_centres = (mi.writes & kWritesInstantCentres) != 0;
    m.points = points && (mi.writes & kWritesPoints) != 0;
    if (m.instant_centres)
      for (PointColumn* c : {&m.fvic, &m.svic}) {
        c->xyz.reserve(3 * m.size);
        c->defined.reserve(m.size);
      }
    double* const values = m.values.data();
    for (std::size_t i = 0; i < m.size; ++i) {
      const SweepPosition& p = r.sweep.positions[i];
      values[i] = tableNumber(p.at);
      const double* metric = p.metrics.values.data();
      const bool* defined = p.metrics.defined.data();
      for (std::size_t j = 0; j < which.size(); ++j) {
        const int k = static_cast<int>(which[j]);
        values[(j + 1) * m.size + i] = defined[k] ? tableNumber(metric[k]) : std::nan("");
      }
      if (m.instant_centres) {
        push(m.fvic, design, fvicPoint(p.metrics, p.pose()));
        push(m.svic, design, svicPoint(p.metrics, p.pose()));
      }
      if (m.points) {
        const Pose<double>& pose = mi.both_wheels && design.side == Side::Right ? p.state.right : p.state.left;
        if (i == 0) {  // every position's points at once, and no more (the Python module's arrays keep this memory)
          std::size_t count = 0;
          eachPosePoint(pose, a.corner, [&](std::string_view, const Vec3<double>&) { ++count; });
          m.point_names.reserve(count);
          m.point_xyz.reserve(m.size * 3 * count);
        }
        std::size_t k = 0;
        eachPosePoint(pose, a.corner,
                      [&](std::string_view n, const Vec3<double>& x) {
                        if (i == 0) m.point_names.push_back(n);
                        // The same name is the same registry string at every position: its pointer
                        // answers without comparing the text (a memcmp per point per position).
                        else if (k >= m.point_names.size() || (m.point_names[k].data() != n.data() && m.point_names[k] != n))
                          throw std::logic_error("analysisColumns: a position's moving points differ from the first's");
                        ++k;
                        const Vec3<double> q = filePoint(design, x);
                        for (double c : {q.x, q.y, q.z}) m.point_xyz.push_back(tableNumber(c));
                      });
        if (k != m.point_names.size()) throw std::logic_error("analysisColumns: a position's moving points differ from the first's");
      }
    }
    out.motions.push_back(std::move(m));
  }

  out.cornering_roll_center.reserve(a.cornering.size());
  for (const CorneringRollCenter& rc : a.cornering)
    out.cornering_roll_center.push_back({tableNumber(rc.travel), tableNumber(rc.roll_angle), rc.defined ? tableNumber(rc.lateral) : std::nan(""),
                                         rc.defined ? tableNumber(rc.height) : std::nan("")});
  return out;
}

json analysisToJson(const AnalysisColumns& t) {
  json out;
  out["name"] = t.name;
  out["units"] = std::string(t.units);
  out["frame"] = std::string(t.frame);
  out["side"] = std::string(t.side);

  json statics = json::object();
  for (const NamedValue& v : t.statics) statics[std::string(v.name)] = jsonNumber(v.value);
  statics["fvic"] = pointJson(t.static_fvic, 0);
  statics["svic"] = pointJson(t.static_svic, 0);
  out["static"] = std::move(statics);

  json summary = json::object();
  for (const NamedValue& v : t.summary) summary[std::string(v.name)] = jsonNumber(v.value);
  out["summary"] = std::move(summary);

  for (const MotionColumns& m : t.motions) {
    json list = json::array();
    const std::size_t n_points = m.point_names.size();
    for (std::size_t i = 0; i < m.size; ++i) {
      json entry = json::object();
      for (std::size_t j = 0; j < m.names.size(); ++j) entry[std::string(m.names[j])] = jsonNumber(m.values[j * m.size + i]);
      if (m.instant_centres) {
        entry["fvic"] = pointJson(m.fvic, i);
        entry["svic"] = pointJson(m.svic, i);
      }
      if (m.points) {
        json pts = json::object();
        for (std::size_t k = 0; k < n_points; ++k) {
          const double* x = &m.point_xyz[3 * (i * n_points + k)];
          pts[std::string(m.point_names[k])] = json::array({jsonNumber(x[0]), jsonNumber(x[1]), jsonNumber(x[2])});
        }
        entry["points"] = std::move(pts);
      }
      list.push_back(std::move(entry));
    }
    out[std::string(m.key)] = std::move(list);
  }

  json cornering = json::array();
  for (const CorneringColumns& rc : t.cornering_roll_center)
    cornering.push_back({{"travel", jsonNumber(rc.travel)},
                         {"roll_angle", jsonNumber(rc.roll_angle)},
                         {"lateral", jsonNumber(rc.lateral)},
                         {"height", jsonNumber(rc.height)}});
  out["cornering_roll_center"] = std::move(cornering);
  return out;
}

json analysisToJson(const Design& design, const Analysis& a) { return analysisToJson(analysisColumns(design, a)); }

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
