#include "slasim/io/vehicle_reader.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "slasim/io/design_reader.hpp"
#include "slasim/io/json_reader.hpp"

namespace slasim::io {

namespace {

namespace fs = std::filesystem;

int positiveSteps(const Field& f) {
  const int n = f.integer();
  if (n < 1 || n > kMaxSweepSteps) f.fail(fmt::format("must be a whole number from 1 to {}, not {}", kMaxSweepSteps, n));
  return n;
}

double angleBelow45(const Field& f) {
  const double v = f.number();
  if (!(std::abs(v) < 45.0)) f.fail(fmt::format("is an angle in degrees and must lie within ±45, not {:g}", v));
  return v;
}

// The axle's unit, before its design is read (whose sizes are checked in it): the car's, or an error.
void requireUnits(const Field& axle_root, Units units, const std::string& vehicle_file) {
  if (!axle_root.raw().is_object()) return;  // the design reader says what it must be
  const std::optional<Field> u = axle_root.optional("units");
  const Units given = u ? *unitsFromName(u->word({"in", "mm"})) : Units::Inch;
  if (given != units)
    (u ? *u : axle_root)
        .fail(fmt::format("{} \"{}\" but the vehicle file ({}) is in \"{}\": both axles must use the car's unit",
                          u ? "is" : "leaves the unit at its default", name(given), vehicle_file, name(units)));
}

// One axle: a path to its design file or the design inline. Errors in an axle file name that
// file; a missing file, an axle of the other end, or another unit names the vehicle file's key.
Design readAxle(const Field& root, std::string_view key, Axle axle, Units units, const std::string& base_dir, const CarValues& car,
                AxleSource& source) {
  const Field f = root[key];
  Design d;
  std::string file = f.file(), path = f.path();
  if (f.raw().is_string()) {
    const std::string given = f.string();
    if (given.empty()) f.fail("must name the axle's design file, not \"\"");
    const fs::path resolved = fs::path(given).is_absolute() ? fs::path(given) : fs::path(base_dir) / given;
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec) || !std::ifstream(resolved))
      f.fail(fmt::format("names the design file \"{}\", which cannot be read ({})", given,
                         fs::exists(resolved, ec) ? "not a readable file" : "no such file"));
    file = resolved.string();
    source = {file, "", given};
    const json j = parseJsonFile(file);
    requireUnits(Field(file, j), units, car.file);
    d = axleDesignFrom(j, file, "", car);
    path.clear();
  } else if (f.raw().is_object()) {
    source = {f.file(), std::string(key) + ".", "inline"};
    requireUnits(f, units, car.file);
    d = axleDesignFrom(f.raw(), f.file(), std::string(key), car);
  } else {
    f.fail(fmt::format("must be a design file's path or an inline design, not {}", typeName(f.raw())));
  }
  const std::string prefix = path.empty() ? "" : path + ".";
  if (d.vehicle.axle != axle)
    throw InputError(file, prefix + "vehicle.axle",
                     fmt::format("is \"{}\" but the vehicle file ({}) joins this design as its {} axle", name(d.vehicle.axle),
                                 car.file, name(axle)));
  if (!d.layout.actuation.rate)
    throw InputError(file, prefix + "actuation",
                     fmt::format("the {} axle needs a spring (actuation.spring.rate) for the car's ride and roll rates", name(axle)));
  return d;
}

BodyStep readStep(const Field& f, bool steers) {
  f.requireObject();
  f.allowOnly({"heave", "pitch", "roll", "rack"});
  BodyStep s;
  if (auto h = f.optional("heave")) s.heave = h->number();
  if (auto p = f.optional("pitch")) s.pitch = angleBelow45(*p);
  if (auto r = f.optional("roll")) s.roll = angleBelow45(*r);
  if (auto r = f.optional("rack")) {
    if (!steers) r->fail("moves the rack, but the front axle has no steering block");
    s.rack = r->number();
  }
  return s;
}

void readAnalysis(const Field& a, VehicleDesign& v) {
  a.allowOnly({"heave", "pitch", "roll", "steps", "motions"});
  BodyMotionSettings& s = v.analysis;
  if (auto h = a.optional("heave")) s.heave = h->positiveNumber();
  if (auto p = a.optional("pitch")) {
    s.pitch = p->positiveNumber();
    angleBelow45(*p);
  }
  if (auto r = a.optional("roll")) {
    s.roll = r->positiveNumber();
    angleBelow45(*r);
  }
  if (auto n = a.optional("steps")) s.steps = positiveSteps(*n);
  if (auto m = a.optional("motions")) {
    m->requireObject();
    for (const auto& [name, steps] : m->raw().items()) {
      const Field list = (*m)[name];
      const std::size_t n = list.arraySize();
      if (n == 0) list.fail("must list at least one step {\"heave\", \"pitch\", \"roll\", \"rack\"}");
      if (n > 2 * static_cast<std::size_t>(kMaxSweepSteps) + 1)
        list.fail(fmt::format("lists {} steps; at most {}", n, 2 * kMaxSweepSteps + 1));
      NamedMotion motion{name, {}};
      for (std::size_t k = 0; k < n; ++k) motion.steps.push_back(readStep(list.at(k), v.front.steering.has_value()));
      s.motions.push_back(std::move(motion));
    }
  }
}

}  // namespace

bool isVehicleJson(const json& j) { return j.is_object() && (j.contains("front") || j.contains("rear")); }

bool isVehicleFile(const std::string& path) {
  try {
    return isVehicleJson(parseJsonFile(path));
  } catch (const InputError&) {
    return false;
  }
}

VehicleDesign vehicleFromJson(const json& j, const std::string& label, const std::string& base_dir) {
  const Field root(label, j);
  root.allowOnly({"name", "description", "units", "front", "rear", "vehicle", "analysis"});
  VehicleDesign v;
  v.vehicle_file = label;
  v.name = root.optional("name") ? root["name"].string() : fs::path(label).stem().string();
  if (auto d = root.optional("description")) v.description = d->string();
  v.units = *unitsFromName(root["units"].word({"in", "mm"}));

  const Field car = root["vehicle"];
  car.allowOnly({"wheelbase", "weight", "weight_front", "cg_height", "tyre_rate", "brake_bias_front"});
  VehicleParameters& p = v.vehicle;
  p.wheelbase = car["wheelbase"].positiveNumber();
  p.weight = car["weight"].positiveNumber();
  const Field front_share = car["weight_front"];
  p.weight_front = front_share.number();
  if (!(p.weight_front > 0.0 && p.weight_front < 100.0))
    front_share.fail(fmt::format("is the front axle's share of the weight in percent and must lie strictly between 0 and 100, not {:g}",
                                 p.weight_front));
  p.cg_height = car["cg_height"].positiveNumber();
  if (auto t = car.optional("tyre_rate")) p.tyre_rate = t->positiveNumber();
  if (auto b = car.optional("brake_bias_front")) {
    p.brake_bias_front = b->number();
    if (*p.brake_bias_front < 0.0 || *p.brake_bias_front > 100.0)
      b->fail(fmt::format("is a percentage and must lie in 0-100, not {:g}", *p.brake_bias_front));
  }

  const CarValues values{p.wheelbase, p.cg_height, p.brake_bias_front, label};
  if (!root.has("front")) root.fail("a vehicle file needs both axles: \"front\" is missing");
  if (!root.has("rear")) root.fail("a vehicle file needs both axles: \"rear\" is missing");
  v.front = readAxle(root, "front", Axle::Front, v.units, base_dir, values, v.front_source);
  v.rear = readAxle(root, "rear", Axle::Rear, v.units, base_dir, values, v.rear_source);
  // Without the car's own, the axles' brake biases (or their defaults) must agree: one car, one bias.
  if (!p.brake_bias_front) {
    if (v.front.vehicle.brake_bias_front != v.rear.vehicle.brake_bias_front)
      root["rear"].fail(fmt::format("has a brake_bias_front of {:g} but the front axle's is {:g}: give the car's in vehicle.brake_bias_front",
                                    v.rear.vehicle.brake_bias_front, v.front.vehicle.brake_bias_front));
    p.brake_bias_front = v.front.vehicle.brake_bias_front;
  }

  v.analysis.heave = defaultTravel(v.units) / 4.0;  // 1 in, 25.4 mm
  if (auto a = root.optional("analysis")) readAnalysis(*a, v);
  return v;
}

VehicleDesign readVehicle(const std::string& path) {
  const json j = parseJsonFile(path);
  return vehicleFromJson(j, path, fs::path(path).parent_path().string());
}

}  // namespace slasim::io
