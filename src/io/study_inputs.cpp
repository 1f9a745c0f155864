#include "io/study_inputs.hpp"

#include <sstream>

#include <fmt/format.h>

#include "io/json_reader.hpp"

namespace slasim::io {

std::vector<StatisticRef> parseStatisticList(const std::string& list, const Design& design, const std::string& option) {
  std::vector<StatisticRef> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto dot = item.find('.');
    if (item.empty() || dot == std::string::npos)
      throw InputError(option, "", fmt::format("\"{}\" is not metric.statistic (e.g. camber.gain)", item));
    const std::string metric = item.substr(0, dot), statistic = item.substr(dot + 1);
    const auto m = metricFromName(metric);
    if (!m) throw InputError(option, "", fmt::format("unknown metric \"{}\" in \"{}\"", metric, item));
    const auto s = statisticFromName(statistic);
    if (!s)
      throw InputError(option, "", fmt::format("unknown statistic \"{}\" in \"{}\" (static, gain, slope, max_abs_change, min, max)",
                                               statistic, item));
    if (!applies(*m, design.vehicle))
      throw InputError(option, "", fmt::format("{} does not apply to a {} axle with brakes {} and drive {}", metric,
                                               name(design.vehicle.axle), name(design.vehicle.brakes), name(design.vehicle.drive)));
    out.push_back({*m, *s});
  }
  if (out.empty()) throw InputError(option, "", "lists no statistics");
  return out;
}

std::array<double, kCoordinateCount> readTolerances(double all, const std::string& path) {
  std::array<double, kCoordinateCount> t;
  t.fill(all);
  if (path.empty()) return t;
  const json j = parseJsonFile(path);
  const Field root(path, j);
  root.requireObject();
  for (const auto& [key, value] : j.items()) {
    const Field f = root[key];
    const auto p = hardPointFromName(key);
    if (!p) f.fail("unknown hard point");
    for (int axis = 0; axis < 3; ++axis) {
      double v;
      if (value.is_array()) {
        if (f.arraySize() != 3) f.fail(fmt::format("must be one tolerance or 3 [x, y, z], not {}", f.arraySize()));
        v = f.at(axis).number();
      } else {
        v = f.number();
      }
      if (v < 0.0) f.fail(fmt::format("a tolerance must not be negative, not {:g}", v));
      t[coordinateIndex(*p, axis)] = v;  // file-frame axis order, as allCoordinates() orders them
    }
  }
  return t;
}

}  // namespace slasim::io
