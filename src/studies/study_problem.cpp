#include <fmt/format.h>

#include "slasim/studies.hpp"

namespace slasim {

std::string StatisticRef::label() const { return std::string(info(metric).name) + "." + std::string(name(statistic)); }

std::vector<StatisticRef> defaultStatistics(const Vehicle& vehicle) {
  std::vector<StatisticRef> s = {{Metric::Camber, Statistic::Static},
                                 {Metric::Camber, Statistic::Gain},
                                 {Metric::Toe, Statistic::Gain},
                                 {Metric::RollCenterHeight, Statistic::Static},
                                 {Metric::RollCenterHeight, Statistic::Gain}};
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, vehicle)) s.push_back({m, Statistic::Static});
  for (Metric m : {Metric::Caster, Metric::KingpinInclination, Metric::ScrubRadius, Metric::MechanicalTrail})
    s.push_back({m, Statistic::Static});
  return s;
}

std::vector<Variable> allCoordinates(const Design& design) {
  static constexpr const char* kAxes[3] = {"x", "y", "z"};
  std::vector<Variable> v;
  for (int i = 0; i < kHardPointCount; ++i)
    for (int axis = 0; axis < 3; ++axis) {
      Variable c;
      c.point = static_cast<HardPoint>(i);
      c.axis = slasimAxis(design.frame, axis);
      const double x = design.hardpoints[c.point][c.axis];
      c.lower = x - 1.0;  // bounds do not matter to a study
      c.upper = x + 1.0;
      c.label = fmt::format("{}.{}", kHardPointNames[i], kAxes[axis]);
      v.push_back(c);
    }
  return v;
}

Problem studyProblem(const Design& design, const std::vector<Variable>& variables, const std::vector<StatisticRef>& statistics) {
  Problem p;
  p.design = design;
  p.variables = variables;
  for (const StatisticRef& s : statistics) {
    Target t;
    t.metric = s.metric;
    t.statistic = s.statistic;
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
