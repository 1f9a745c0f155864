#include "slasim/studies.hpp"

namespace slasim {

std::vector<ScanRow> scan(const Design& design, const std::vector<StatisticRef>& statistics, HardPoint point, int file_axis,
                          double from, double to, int steps) {
  Variable v;
  v.point = point;
  v.axis = slasimAxis(design.frame, file_axis);
  v.lower = std::min(from, to);
  v.upper = std::max(from, to);
  const Problem problem = studyProblem(design, {v}, statistics);
  std::vector<ScanRow> rows;
  TargetValues<double> values;
  for (int k = 0; k <= steps; ++k) {
    ScanRow row;
    row.value = from + (to - from) * k / steps;
    row.feasibility = evaluateTargets(problem, &row.value, values);
    if (row.feasibility == Feasibility::Ok) row.statistics = values.statistics;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace slasim
