#include <algorithm>
#include <cmath>

#include <ceres/jet.h>

#include "slasim/constants.hpp"
#include "slasim/jet.hpp"
#include "slasim/studies.hpp"

namespace slasim {

namespace {
constexpr int kChunk = 30;  // derivatives per pass: the ten corner points' coordinates in one
}

std::optional<Sensitivity> sensitivity(const Design& design, const std::vector<StatisticRef>& statistics, Feasibility* why) {
  const std::vector<Variable> coordinates = allCoordinates(design);
  const Problem problem = studyProblem(design, coordinates, statistics);
  const std::vector<double> x0 = problem.start();
  Sensitivity s;
  s.variables = coordinates;
  for (const Variable& c : coordinates) s.coordinates.push_back(c.label);
  s.statistics = statistics;
  s.jacobian.assign(statistics.size(), std::vector<double>(coordinates.size(), 0.0));
  // Derivatives in passes of kChunk coordinates (a Jet as wide as the pass).
  using J = ceres::Jet<double, kChunk>;
  std::vector<J> x(coordinates.size());
  for (std::size_t first = 0; first < coordinates.size(); first += kChunk) {
    const std::size_t last = std::min(coordinates.size(), first + kChunk);
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = i >= first && i < last ? J(x0[i], static_cast<int>(i - first)) : J(x0[i]);
    TargetValues<J> v;
    const Feasibility f = evaluateTargets(problem, x.data(), v);
    if (why) *why = f;
    if (f != Feasibility::Ok) return std::nullopt;
    s.values.clear();
    for (std::size_t r = 0; r < v.statistics.size(); ++r) {
      s.values.push_back(v.statistics[r].a);
      for (std::size_t i = first; i < last; ++i) s.jacobian[r][i] = v.statistics[r].v[static_cast<int>(i - first)];
    }
  }
  // Derivatives with respect to the file's coordinates (a right corner's lateral ones mirrored).
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (fileSign(design, coordinates[i]) < 0.0)
      for (std::vector<double>& row : s.jacobian) row[i] = -row[i];
  // Round-off is not an influence: a derivative that the arithmetic leaves at 1e-16 where the
  // statistic does not depend on the coordinate (static camber on the arms' points) is an exact
  // zero. Anything below kRoundOff of the statistic's own scale is far below a physical influence.
  for (std::size_t r = 0; r < s.jacobian.size(); ++r) {
    double scale = std::max(1.0, std::abs(s.values[r]));
    for (double d : s.jacobian[r]) scale = std::max(scale, std::abs(d));
    for (double& d : s.jacobian[r])
      if (std::abs(d) <= kRoundOff * scale) d = 0.0;
  }
  return s;
}

}  // namespace slasim
