#include <fmt/format.h>

#include "slasim/studies.hpp"

namespace slasim {

std::vector<StatisticRef> defaultStatistics(const Vehicle& vehicle) {
  std::vector<StatisticRef> s = {{Motion::Heave, Metric::Camber, Statistic::Static},
                                 {Motion::Heave, Metric::Camber, Statistic::Gain},
                                 {Motion::Heave, Metric::Toe, Statistic::Gain},
                                 {Motion::Heave, Metric::RollCenterHeight, Statistic::Static},
                                 {Motion::Heave, Metric::RollCenterHeight, Statistic::Gain}};
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (appliesToVehicle(m, vehicle)) s.push_back({Motion::Heave, m, Statistic::Static});
  for (Metric m : {Metric::Caster, Metric::KingpinInclination, Metric::ScrubRadius, Metric::MechanicalTrail})
    s.push_back({Motion::Heave, m, Statistic::Static});
  return s;
}

std::vector<Variable> allCoordinates(const Design& design) {
  static constexpr const char* kAxes[3] = {"x", "y", "z"};
  std::vector<Variable> v;
  for (int i = 0; i < kHardPointCount; ++i) {
    const HardPoint p = static_cast<HardPoint>(i);
    if (!design.points.has(p)) continue;
    for (int axis = 0; axis < 3; ++axis) {
      Variable c;
      c.point = p;
      c.axis = slasimAxis(design.frame, axis);
      const double x = design.hardpoints[c.point][c.axis];
      c.lower = x - 1.0;  // bounds do not matter to a study
      c.upper = x + 1.0;
      c.label = fmt::format("{}.{}", kHardPointNames[i], kAxes[axis]);
      v.push_back(c);
    }
  }
  return v;
}

int coordinateOf(const Variable& v, Frame frame) {
  for (int axis = 0; axis < 3; ++axis)
    if (slasimAxis(frame, axis) == v.axis) return coordinateIndex(v.point, axis);
  return coordinateIndex(v.point, v.axis);
}

double fileSign(const Design& design, const Variable& v) { return design.side == Side::Right && v.axis == 0 ? -1.0 : 1.0; }

Problem studyProblem(const Design& design, const std::vector<Variable>& variables, const std::vector<StatisticRef>& statistics) {
  Problem p;
  p.design = design;
  p.variables = variables;
  for (const StatisticRef& s : statistics) {
    Target t;
    t.motion = s.motion;
    t.metric = s.metric;
    t.statistic = s.statistic;
    t.loads = s.loads;
    t.value = 0.0;
    t.tolerance = 1.0;
    p.targets.push_back(t);
  }
  return p;
}

std::string_view describe(Feasibility f) {
  switch (f) {
    case Feasibility::Ok: return "ok";
    case Feasibility::Degenerate: return "degenerate geometry";
    case Feasibility::CannotAssemble: return "the linkage cannot assemble over the travel";
    case Feasibility::MetricUndefined: return "a statistic has no finite value";
  }
  return "";
}

}  // namespace slasim
