// Name tables of the core's enums: the only place strings turn into enums and back.
#include <algorithm>

#include "slasim/frame.hpp"
#include "slasim/hardpoints.hpp"
#include "slasim/metrics.hpp"
#include "slasim/statistics.hpp"
#include "slasim/vehicle.hpp"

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

}  // namespace

std::optional<HardPoint> hardPointFromName(std::string_view s) { return lookup<HardPoint>(kHardPointNames, s); }
std::optional<Statistic> statisticFromName(std::string_view s) { return lookup<Statistic>(kStatisticNames, s); }

std::optional<Metric> metricFromName(std::string_view s) {
  for (int i = 0; i < kMetricCount; ++i)
    if (kMetricInfo[i].name == s) return static_cast<Metric>(i);
  return std::nullopt;
}

std::string_view name(Frame f) { return kFrameNames[static_cast<int>(f)]; }
std::string_view name(Units u) { return kUnitNames[static_cast<int>(u)]; }
std::string_view name(Axle a) { return kAxleNames[static_cast<int>(a)]; }
std::string_view name(Reaction r) { return kReactionNames[static_cast<int>(r)]; }
std::optional<Frame> frameFromName(std::string_view s) { return lookup<Frame>(kFrameNames, s); }
std::optional<Units> unitsFromName(std::string_view s) { return lookup<Units>(kUnitNames, s); }
std::optional<Axle> axleFromName(std::string_view s) { return lookup<Axle>(kAxleNames, s); }
std::optional<Reaction> reactionFromName(std::string_view s) { return lookup<Reaction>(kReactionNames, s); }

bool applies(Metric m, const Vehicle& v) {
  switch (m) {
    case Metric::AntiDive: return v.axle == Axle::Front && v.brakes != Reaction::None;
    case Metric::AntiLift: return v.axle == Axle::Rear && v.brakes != Reaction::None;
    case Metric::AntiSquat: return v.axle == Axle::Rear && v.drive != Reaction::None;
    default: return true;
  }
}

}  // namespace slasim
