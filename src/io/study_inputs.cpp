#include "slasim/io/study_inputs.hpp"

#include <sstream>

#include <fmt/format.h>

#include "slasim/io/json_reader.hpp"
#include "slasim/io/loads_reader.hpp"

namespace slasim::io {

std::vector<StatisticRef> parseStatisticList(const std::string& list, const Design& design, const std::string& option) {
  std::vector<StatisticRef> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    // loads.CASE.METRIC.STATISTIC: a member's load under one case (the case's name may hold dots).
    if (item.rfind("loads.", 0) == 0) {
      const std::size_t last = item.rfind('.'), second = last == std::string::npos || last < 7 ? std::string::npos : item.rfind('.', last - 1);
      if (second == std::string::npos || second < 6)
        throw InputError(option, "", fmt::format("\"{}\" is not loads.CASE.METRIC.STATISTIC (e.g. loads.bump 3 g.tie_rod_force.max_abs)", item));
      StatisticRef ref;
      LoadTargetProblem why;
      const std::optional<LoadTarget> lt =
          loadTargetOf(design, item.substr(6, second - 6), item.substr(second + 1, last - second - 1), item.substr(last + 1), ref.statistic, why);
      if (!lt) throw InputError(option, "", fmt::format("\"{}\": {}", item, why.message));
      ref.loads = *lt;
      ref.motion = lt->motion;
      out.push_back(ref);
      continue;
    }
    // metric.statistic (heave), or motion.metric.statistic.
    std::vector<std::string> parts;
    std::stringstream dots(item);
    for (std::string part; std::getline(dots, part, '.');) parts.push_back(part);
    if (item.empty() || parts.size() < 2 || parts.size() > 3)
      throw InputError(option, "", fmt::format("\"{}\" is not metric.statistic or motion.metric.statistic (e.g. camber.gain, "
                                               "roll.camber_ground_left.gain)", item));
    StatisticRef ref;
    // "roll.camber": a motion and a metric, no statistic. Read as metric.statistic it would name
    // an unknown heave metric "roll", which says nothing of the motion syntax.
    if (const auto motion = parts.size() == 2 ? motionFromName(parts[0]) : std::nullopt)
      throw InputError(option, "", fmt::format("\"{}\" names the {} motion but no statistic: write {}.metric.statistic, e.g. {}.{}.gain "
                                               "({} metrics: {})", item, parts[0], parts[0], parts[0],
                                               info(*motion).example_metric,
                                               parts[0], metricList(*motion)));
    if (parts.size() == 3) {
      const auto motion = motionFromName(parts[0]);
      if (!motion) throw InputError(option, "", fmt::format("unknown motion \"{}\" in \"{}\" ({})", parts[0], item, motionList()));
      ref.motion = *motion;
      parts.erase(parts.begin());
    }
    if (!hasMotion(ref.motion, design))
      throw InputError(option, "", fmt::format("\"{}\": the design has no steering block", item));
    const auto m = metricFromName(parts[0]);
    if (!m || !belongsTo(*m, ref.motion))
      throw InputError(option, "", fmt::format("unknown {} metric \"{}\" in \"{}\" (expected one of: {})", info(ref.motion).name,
                                               parts[0], item, metricList(ref.motion)));
    const auto s = statisticFromName(parts[1]);
    if (!s)
      throw InputError(option, "", fmt::format("unknown statistic \"{}\" in \"{}\" (static, gain, slope, max_abs_change, min, max)",
                                               parts[1], item));
    if (!applies(*m, design))
      throw InputError(option, "", fmt::format("{} does not apply to this design ({} axle, brakes {}, drive {})", parts[0],
                                               name(design.vehicle.axle), name(design.vehicle.brakes), name(design.vehicle.drive)));
    if ((*m == Metric::Ackermann || *m == Metric::AckermannError))
      throw InputError(option, "", fmt::format("{} is undefined at rack 0: study mean_steer or steer_left instead", parts[0]));
    ref.metric = *m;
    ref.statistic = *s;
    out.push_back(ref);
  }
  if (out.empty()) throw InputError(option, "", "lists no statistics");
  return out;
}

std::array<double, kCoordinateCount> readTolerances(double all, const std::string& path, double largest) {
  std::array<double, kCoordinateCount> t;
  t.fill(all);
  if (path.empty()) return t;
  const json j = parseJsonFile(path);
  const Field root(path, j);
  root.requireObject();
  for (const auto& [key, value] : j.items()) {
    const Field f = root[key];
    const auto p = hardPointFromName(key);
    if (!p) f.fail("unknown hard point (expected one of: " + hardPointList() + ")");
    for (int axis = 0; axis < 3; ++axis) {
      double v;
      if (value.is_array()) {
        if (f.arraySize() != 3) f.fail(fmt::format("must be one tolerance or 3 [x, y, z], not {}", f.arraySize()));
        v = f.at(axis).number();
      } else {
        v = f.number();
      }
      if (v < 0.0) f.fail(fmt::format("a tolerance must not be negative, not {:g}", v));
      if (v > largest) f.fail(fmt::format("{:g} is larger than the wheel itself (its loaded radius is {:g})", v, largest));
      t[coordinateIndex(*p, axis)] = v;  // file-frame axis order, as allCoordinates() orders them
    }
  }
  return t;
}

}  // namespace slasim::io
