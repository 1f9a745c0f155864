#include "slasim/studies.hpp"

namespace slasim {

namespace {

// The scanned coordinate as an optimizer variable (bounds from..to, in the file's frame).
Variable scanned(const Design& design, HardPoint point, int file_axis, double from, double to) {
  Variable v;
  v.point = point;
  v.axis = slasimAxis(design.frame, file_axis);
  v.lower = std::min(from, to);
  v.upper = std::max(from, to);
  return v;
}

}  // namespace

std::vector<ScanRow> scan(const Design& design, const std::vector<StatisticRef>& statistics, HardPoint point, int file_axis,
                          double from, double to, int steps) {
  const Variable v = scanned(design, point, file_axis, from, to);
  const Problem problem = studyProblem(design, {v}, statistics);
  const double sign = fileSign(design, v);  // rows are in the file's coordinate, the core's may be mirrored
  std::vector<ScanRow> rows;
  TargetValues<double> values;
  for (int k = 0; k <= steps; ++k) {
    ScanRow row;
    row.value = from + (to - from) * k / steps;
    const double core = sign * row.value;
    row.feasibility = evaluateTargets(problem, &core, values);
    if (row.feasibility == Feasibility::Ok) row.statistics = values.statistics;
    rows.push_back(row);
  }
  return rows;
}

double scannedCoordinate(const Design& design, HardPoint point, int file_axis) {
  const Variable v = scanned(design, point, file_axis, 0.0, 0.0);
  return fileSign(design, v) * studyProblem(design, {v}, {}).start()[0];
}

}  // namespace slasim
