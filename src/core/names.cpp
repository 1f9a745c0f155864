// Name tables of the core's enums: the only place strings turn into enums and back, and the
// rules of which metric a design has.
#include <algorithm>

#include <fmt/format.h>

#include "slasim/design.hpp"
#include "slasim/frame.hpp"
#include "slasim/hardpoints.hpp"
#include "slasim/metric_info.hpp"
#include "slasim/metrics.hpp"
#include "slasim/statistics.hpp"
#include "slasim/vehicle.hpp"
#include "slasim/vehicle_values.hpp"

namespace slasim {

namespace {

template <typename Enum, typename Names>
std::optional<Enum> lookup(const Names& names, std::string_view s) {
  const auto it = std::find(names.begin(), names.end(), s);
  if (it == names.end()) return std::nullopt;
  return static_cast<Enum>(it - names.begin());
}

constexpr std::array<std::string_view, 2> kFrameNames = {"slasim", "iso8855"};
constexpr std::array<std::string_view, 2> kUnitNames = {"in", "mm"};
constexpr std::array<std::string_view, 2> kAxleNames = {"front", "rear"};
constexpr std::array<std::string_view, 3> kReactionNames = {"none", "inboard", "outboard"};
constexpr std::array<std::string_view, 2> kSideNames = {"left", "right"};

}  // namespace

std::optional<HardPoint> hardPointFromName(std::string_view s) { return lookup<HardPoint>(kHardPointNames, s); }
std::optional<Statistic> statisticFromName(std::string_view s) { return lookup<Statistic>(kStatisticNames, s); }

std::string hardPointList(HardPoint first, HardPoint last) {
  std::string s;
  for (int i = static_cast<int>(first); i <= static_cast<int>(last); ++i) s += (s.empty() ? "" : ", ") + std::string(kHardPointNames[i]);
  return s;
}

std::optional<Metric> metricFromName(std::string_view s) {
  for (int i = 0; i < kMetricCount; ++i)
    if (kMetricInfo[i].name == s) return static_cast<Metric>(i);
  return std::nullopt;
}

std::optional<Motion> motionFromName(std::string_view s) {
  for (int i = 0; i < kMotionCount; ++i)
    if (kMotionInfo[i].name == s) return static_cast<Motion>(i);
  return std::nullopt;
}

std::string motionList() {
  std::string list;
  for (const MotionInfo& row : kMotionInfo) list += (list.empty() ? "" : ", ") + std::string(row.name);
  return list;
}

std::vector<std::string_view> motionNames() {
  std::vector<std::string_view> names;
  for (const MotionInfo& row : kMotionInfo) names.push_back(row.name);
  return names;
}

std::string describePosition(Motion motion, double at, Units units) {
  const MotionInfo& row = info(motion);
  std::string s(row.position);
  auto fill = [&s](std::string_view key, const std::string& text) {
    const std::size_t k = s.find(key);
    if (k != std::string::npos) s.replace(k, key.size(), text);
  };
  fill("{at}", fmt::format("{:+.3f}", at));
  fill("{unit}", unitName(row.quantity, units));
  fill("{direction}", std::string(at >= 0.0 ? row.directions[0] : row.directions[1]));
  return s;
}

std::string metricList(Motion motion) {
  std::string list;
  for (int i = 0; i < kMetricCount; ++i)
    if (belongsTo(static_cast<Metric>(i), motion)) list += (list.empty() ? "" : ", ") + std::string(kMetricInfo[i].name);
  return list;
}

std::string unitName(Quantity q, Units units) {
  const bool inch = units == Units::Inch;
  switch (q) {
    case Quantity::Angle: return "deg";
    case Quantity::Length: return inch ? "in" : "mm";
    case Quantity::Percent: return "%";
    case Quantity::Ratio: return inch ? "in/in" : "mm/mm";
    case Quantity::AngleRatio: return "deg/deg";
    case Quantity::Stiffness: return inch ? "lbf/in" : "N/mm";
    case Quantity::RollStiffness: return inch ? "lbf·in/deg" : "N·mm/deg";
  }
  return "";
}

std::optional<CustomaryUnit> customaryUnit(Quantity q, Units units) {
  if (q != Quantity::RollStiffness) return std::nullopt;
  return units == Units::Inch ? CustomaryUnit{1.0 / 12.0, "lbf·ft/deg"} : CustomaryUnit{1e-3, "N·m/deg"};
}

double unitScale(Quantity q, Units from, Units to) {
  if (from == to) return 1.0;
  const double length = millimetresPer(from) / millimetresPer(to);
  constexpr double kNewtonsPerPound = 4.4482216152605;  // lbf
  const double force = from == Units::Inch ? kNewtonsPerPound : 1.0 / kNewtonsPerPound;
  switch (q) {
    case Quantity::Length: return length;
    case Quantity::Stiffness: return force / length;
    case Quantity::RollStiffness: return force * length;
    default: return 1.0;
  }
}

std::string_view name(Frame f) { return kFrameNames[static_cast<int>(f)]; }
std::string_view name(Units u) { return kUnitNames[static_cast<int>(u)]; }
std::string_view name(Axle a) { return kAxleNames[static_cast<int>(a)]; }
std::string_view name(Reaction r) { return kReactionNames[static_cast<int>(r)]; }
std::string_view name(Side s) { return kSideNames[static_cast<int>(s)]; }
std::optional<Frame> frameFromName(std::string_view s) { return lookup<Frame>(kFrameNames, s); }
std::optional<Units> unitsFromName(std::string_view s) { return lookup<Units>(kUnitNames, s); }
std::optional<Axle> axleFromName(std::string_view s) { return lookup<Axle>(kAxleNames, s); }
std::optional<Reaction> reactionFromName(std::string_view s) { return lookup<Reaction>(kReactionNames, s); }

bool applies(Needs needs, const Design& d) {
  const ActuationLayout& a = d.layout.actuation;
  switch (needs) {
    case Needs::Actuation: return a.has();
    case Needs::Rocker: return a.kind == ActuationKind::Rocker;
    case Needs::SpringRate: return a.has() && a.rate.has_value();
    case Needs::Bar: return a.bar;
    case Needs::BarRate: return a.bar && a.bar_rate.has_value();
    case Needs::CFactor: return d.steering && d.steering->c_factor.has_value();
    case Needs::Strut: return d.layout.suspension == Suspension::MacPherson;
    default: return true;  // nothing, or the vehicle's (appliesToVehicle)
  }
}

bool applies(Metric m, const Design& d) { return applies(info(m).needs, d) && appliesToVehicle(m, d.vehicle); }

bool hasMotion(Motion motion, const Design& d) { return info(motion).range(d).has_value(); }

bool applies(Metric m, Motion motion, const Design& d) { return belongsTo(m, motion) && hasMotion(motion, d) && applies(m, d); }

std::optional<VehicleValue> vehicleValueFromName(std::string_view key) {
  for (const VehicleValueInfo& v : kVehicleValueInfo)
    if (v.key == key) return v.value;
  return std::nullopt;
}

std::string unitName(VehicleValue v, Units units) {
  const VehicleValueInfo& i = info(v);
  switch (i.unit) {
    case VehicleUnit::Quantity: return unitName(i.quantity, units);
    case VehicleUnit::Hertz: return "Hz";
    case VehicleUnit::DegreesPerG: return "deg/g";
    case VehicleUnit::MomentPerRadian: return units == Units::Inch ? "lbf·in/rad" : "N·mm/rad";
  }
  return "";
}

}  // namespace slasim
