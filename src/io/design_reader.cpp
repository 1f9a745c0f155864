#include "io/design_reader.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "io/json_reader.hpp"

namespace slasim::io {

namespace {

Design designFrom(const Field& root, const std::string& path) {
  root.allowOnly({"name", "units", "frame", "hardpoints", "vehicle", "analysis"});
  Design d;
  d.name = root.optional("name") ? root["name"].string() : std::filesystem::path(path).stem().string();
  if (auto u = root.optional("units")) d.units = *unitsFromName(u->word({"in", "mm"}));
  if (auto f = root.optional("frame")) d.frame = *frameFromName(f->word({"slasim", "iso8855"}));

  const Field points = root["hardpoints"];
  points.requireObject();
  for (const auto& [key, value] : points.raw().items())
    if (!hardPointFromName(key)) points[key].fail("unknown hard point (expected the ten of SPEC §2: upper_front_inner, ...)");
  for (int i = 0; i < kHardPointCount; ++i) {
    const Field p = points[kHardPointNames[i]];
    const std::size_t n = p.arraySize();
    if (n != 3) p.fail(fmt::format("must have 3 coordinates [x, y, z], not {}", n));
    const Vec3<double> v{p.at(0).number(), p.at(1).number(), p.at(2).number()};
    d.hardpoints.points[i] = toSlasim(d.frame, v);
  }
  if (const auto problem = checkGeometry(d.hardpoints))
    throw InputError(path, "hardpoints." + std::string(name(problem->point)), problem->message);

  const Field v = root["vehicle"];
  v.allowOnly({"axle", "wheelbase", "cg_height", "brake_bias_front", "brakes", "drive"});
  d.vehicle.axle = *axleFromName(v["axle"].word({"front", "rear"}));
  d.vehicle.wheelbase = v["wheelbase"].positiveNumber();
  d.vehicle.cg_height = v["cg_height"].positiveNumber();
  if (auto b = v.optional("brake_bias_front")) {
    d.vehicle.brake_bias_front = b->number();
    if (d.vehicle.brake_bias_front < 0.0 || d.vehicle.brake_bias_front > 100.0)
      b->fail(fmt::format("is a percentage and must lie in 0-100, not {:g}", d.vehicle.brake_bias_front));
  }
  d.vehicle.brakes = Reaction::Outboard;
  if (auto b = v.optional("brakes")) d.vehicle.brakes = *reactionFromName(b->word({"outboard", "inboard", "none"}));
  d.vehicle.drive = d.vehicle.axle == Axle::Rear ? Reaction::Inboard : Reaction::None;
  if (auto dr = v.optional("drive")) d.vehicle.drive = *reactionFromName(dr->word({"none", "inboard", "outboard"}));

  d.analysis.travel = defaultTravel(d.units);
  if (auto a = root.optional("analysis")) {
    a->allowOnly({"travel", "steps"});
    if (auto t = a->optional("travel")) d.analysis.travel = t->positiveNumber();
    if (auto s = a->optional("steps")) {
      d.analysis.steps = s->integer();
      if (d.analysis.steps < 1 || d.analysis.steps > 100000)
        s->fail(fmt::format("must be a whole number from 1 to 100000, not {}", d.analysis.steps));
    }
  }
  return d;
}

}  // namespace

double defaultTravel(Units units) { return 4.0 * 25.4 / millimetresPer(units); }

Design parseDesign(const std::string& text, const std::string& path) {
  const json j = parseJsonText(text, path);
  return designFrom(Field(path, j), path);
}

Design readDesign(const std::string& path) {
  const json j = parseJsonFile(path);
  return designFrom(Field(path, j), path);
}

}  // namespace slasim::io
