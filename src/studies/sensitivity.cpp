#include <ceres/jet.h>

#include "slasim/jet.hpp"
#include "slasim/studies.hpp"

namespace slasim {

std::optional<Sensitivity> sensitivity(const Design& design, const std::vector<StatisticRef>& statistics, Feasibility* why) {
  const std::vector<Variable> coordinates = allCoordinates(design);
  const Problem problem = studyProblem(design, coordinates, statistics);
  // All 30 derivatives in one pass.
  using J = ceres::Jet<double, kCoordinateCount>;
  std::vector<J> x(coordinates.size());
  const std::vector<double> x0 = problem.start();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = J(x0[i], static_cast<int>(i));
  TargetValues<J> v;
  const Feasibility f = evaluateTargets(problem, x.data(), v);
  if (why) *why = f;
  if (f != Feasibility::Ok) return std::nullopt;
  Sensitivity s;
  for (const Variable& c : coordinates) s.coordinates.push_back(c.label);
  s.statistics = statistics;
  for (const J& value : v.statistics) {
    s.values.push_back(value.a);
    s.jacobian.emplace_back(value.v.data(), value.v.data() + kCoordinateCount);
  }
  return s;
}

}  // namespace slasim
