#include "slasim/io/design_reader.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "slasim/io/json_reader.hpp"
#include "slasim/io/loads_reader.hpp"
#include "slasim/plausibility.hpp"

namespace slasim::io {

namespace {

using P = HardPoint;

// Reads a point [x, y, z] of the file into the slasim frame of the left corner.
class PointReader {
 public:
  PointReader(Frame frame, Side side) : frame_(frame), side_(side) {}
  Vec3<double> operator()(const Field& f) const {
    const std::size_t n = f.arraySize();
    if (n != 3) f.fail(fmt::format("must have 3 coordinates [x, y, z], not {}", n));
    const Vec3<double> v = toSlasim(frame_, Vec3<double>{f.at(0).number(), f.at(1).number(), f.at(2).number()});
    return side_ == Side::Right ? mirrored(v) : v;
  }

 private:
  Frame frame_;
  Side side_;
};

// Ranges of the spring linkage's and the steering's values, in the inch system (lbf, in, deg),
// converted to the design's unit: far beyond any car, yet far from where a number derived from
// them (a wheel rate, a steering-wheel angle) would overflow or vanish.
struct Plausible {
  double lo, hi;
  Quantity quantity;
  bool force = false;    // the quantity times a length: lbf (N), from lbf/in (N/mm)
  const char* per = "";  // what the unit is per, when not the quantity's own
};
constexpr Plausible kSpringRate{1.0, 1e5, Quantity::Stiffness};    // lbf/in
constexpr Plausible kPreload{-1e5, 1e5, Quantity::Stiffness, true};  // lbf
constexpr Plausible kBarRate{1.0, 1e7, Quantity::RollStiffness};   // lbf·in/deg
constexpr Plausible kCFactor{0.1, 20.0, Quantity::Length, false, " per pinion revolution"};  // in

// The number at `f`, refused in one line naming the range unless it lies within `range`.
double plausibleNumber(const Field& f, const Plausible& range, Units units) {
  const double v = range.lo > 0.0 ? f.positiveNumber() : f.number();
  const double scale = unitScale(range.quantity, Units::Inch, units) * (range.force ? unitScale(Quantity::Length, Units::Inch, units) : 1.0);
  const std::string unit = range.force ? (units == Units::Inch ? "lbf" : "N") : unitName(range.quantity, units) + range.per;
  const double lo = range.lo * scale, hi = range.hi * scale;
  if (!(v >= lo && v <= hi)) f.fail(fmt::format("{:g} lies outside the plausible {:g} to {:g} {}", v, lo, hi, unit));
  return v;
}

int positiveSteps(const Field& f, int largest) {
  const int n = f.integer();
  if (n < 1 || n > largest) f.fail(fmt::format("must be a whole number from 1 to {}, not {}", largest, n));
  return n;
}

void readWheel(const Field& root, const Field& points, const PointReader& read, Design& d) {
  const bool has_patch = points.has("contact_patch"), has_spindle = points.has("spindle");
  const std::optional<Field> wheel = root.optional("wheel");
  if (has_spindle && wheel) wheel->fail("give the spin axis one way: a spindle point or wheel angles, not both");
  WheelSetting& w = d.layout.wheel;
  if (wheel) {
    wheel->allowOnly({"static_camber", "static_toe"});
    w.form = WheelForm::Angles;
    for (auto [key, angle] : {std::pair<const char*, double*>{"static_camber", &w.static_camber}, {"static_toe", &w.static_toe}}) {
      if (auto f = wheel->optional(key)) {
        *angle = f->number();
        if (std::abs(*angle) > 45.0) f->fail(fmt::format("must lie within ±45 deg, not {:g}", *angle));
      }
    }
  } else if (has_spindle) {
    w.form = WheelForm::Spindle;
    d.hardpoints[P::Spindle] = read(points["spindle"]);
    d.points.add(P::Spindle);
  } else if (!has_patch) {
    points.fail("needs contact_patch, or a spindle point (or wheel angles) to give the wheel's spin axis");
  }
  if (has_patch) d.hardpoints[P::ContactPatch] = read(points["contact_patch"]);
}

// The wheel given by a spindle point or angles: its lowest point is derived. A contact patch
// given as well must be that point.
void deriveContact(const Field& points, Design& d, const std::string& path) {
  if (d.layout.wheel.form == WheelForm::ContactPatch) return;
  const Vec3<double> lowest = makeCorner(d.hardpoints, CornerLayout{d.layout.wheel, {}, d.layout.suspension}).ride_contact;
  if (points.has("contact_patch")) {
    const double off = norm(lowest - d.hardpoints[P::ContactPatch]);
    if (off > 1e-6)
      points["contact_patch"].fail(fmt::format("is not the lowest point of the wheel that the {} gives ({:g} {} away): give the "
                                               "spin axis one way", d.layout.wheel.form == WheelForm::Spindle ? "spindle" : "wheel angles",
                                               off, name(d.units)));
  }
  (void)path;
  d.hardpoints[P::ContactPatch] = lowest;
  d.points.remove(P::ContactPatch);  // derived: not a coordinate of its own
}

Body bodyFrom(const Field& f) {
  const std::string b = f.word({"lower_arm", "upper_arm", "upright"});
  return b == "lower_arm" ? Body::LowerArm : b == "upper_arm" ? Body::UpperArm : Body::Upright;
}

void readAxis(const Field& f, const PointReader& read, Design& d, P a, P b) {
  if (f.arraySize() != 2) f.fail(fmt::format("must be two points [[x, y, z], [x, y, z]], not {}", f.arraySize()));
  d.hardpoints[a] = read(f.at(0));
  d.hardpoints[b] = read(f.at(1));
  d.points.add(a);
  d.points.add(b);
}

void readPoint(const Field& f, const PointReader& read, Design& d, P p) {
  d.hardpoints[p] = read(f);
  d.points.add(p);
}

// The spring's rate and preload (either linkage).
void readSpringRate(const Field& spring, Design& d) {
  ActuationLayout& al = d.layout.actuation;
  if (auto r = spring.optional("rate")) al.rate = plausibleNumber(*r, kSpringRate, d.units);
  if (auto p = spring.optional("preload")) {
    if (!al.rate) p->fail("a preload needs a rate");
    al.preload = plausibleNumber(*p, kPreload, d.units);
  }
}

// A strut's coil-over sits on the strut: its only actuation is the spring on it.
void readStrutActuation(const Field& a, Design& d) {
  for (const char* part : {"rod", "rocker", "anti_roll_bar"})
    if (a.has(part))
      a[part].fail("is not part of a MacPherson corner: its spring sits on the strut (actuation.spring: on \"strut\", rate, preload)");
  a.allowOnly({"spring"});
  const Field spring = a["spring"];
  spring.allowOnly({"on", "rate", "preload"});
  const Field on = spring["on"];
  if (on.string() != "strut")
    on.fail(fmt::format("is \"{}\", but a MacPherson corner's spring sits on its strut: \"on\": \"strut\"", on.string()));
  d.layout.actuation.kind = ActuationKind::Strut;
  readSpringRate(spring, d);
}

void readActuation(const Field& a, const PointReader& read, Design& d) {
  if (d.layout.suspension == Suspension::MacPherson) return readStrutActuation(a, d);
  a.allowOnly({"rod", "rocker", "spring", "anti_roll_bar"});
  ActuationLayout& al = d.layout.actuation;
  const Field spring = a["spring"];
  if (auto rod = a.optional("rod")) {
    rod->allowOnly({"on", "outer", "inner"});
    al.kind = ActuationKind::Rocker;
    al.body = bodyFrom((*rod)["on"]);
    readPoint((*rod)["outer"], read, d, P::RodOuter);
    readPoint((*rod)["inner"], read, d, P::RodInner);
    const Field rocker = a["rocker"];
    rocker.allowOnly({"axis"});
    readAxis(rocker["axis"], read, d, P::RockerAxisA, P::RockerAxisB);
    spring.allowOnly({"rocker", "chassis", "rate", "preload"});
    readPoint(spring["rocker"], read, d, P::SpringRocker);
  } else {
    if (a.has("rocker")) a["rocker"].fail("a rocker needs a rod (actuation.rod: on, outer, inner)");
    spring.allowOnly({"on", "outer", "chassis", "rate", "preload"});
    if (!spring.has("on")) spring.fail("needs a rod and rocker (actuation.rod, actuation.rocker), or is direct acting: on, outer, chassis");
    if (spring["on"].raw().is_string() && spring["on"].string() == "strut")
      spring["on"].fail("is \"strut\", but this corner is a double wishbone: a spring on a strut needs \"suspension\": \"macpherson\"");
    al.kind = ActuationKind::Direct;
    al.body = bodyFrom(spring["on"]);
    readPoint(spring["outer"], read, d, P::SpringOuter);
  }
  readPoint(spring["chassis"], read, d, P::SpringChassis);
  readSpringRate(spring, d);
  if (auto bar = a.optional("anti_roll_bar")) {
    if (al.kind != ActuationKind::Rocker) bar->fail("an anti-roll bar needs a rocker to drive its drop link");
    bar->allowOnly({"rocker", "arm_end", "axis", "rate"});
    al.bar = true;
    readPoint((*bar)["rocker"], read, d, P::BarRocker);
    readPoint((*bar)["arm_end"], read, d, P::BarArmEnd);
    readAxis((*bar)["axis"], read, d, P::BarAxisA, P::BarAxisB);
    if (auto r = bar->optional("rate")) al.bar_rate = plausibleNumber(*r, kBarRate, d.units);
  }
}

// The field path of a hard point in the design file.
std::string fieldOf(HardPoint p) {
  if (inHardpointsBlock(p)) return "hardpoints." + std::string(name(p));
  return "actuation." + std::string(name(p));
}

Design designFrom(const Field& root, const std::string& path, const CarValues* car = nullptr) {
  // The field path of a check made on the whole design: under the axle's key in a vehicle file.
  auto at = [&](const std::string& field) { return root.path().empty() ? field : root.path() + "." + field; };
  root.allowOnly({"name", "description", "units", "frame", "side", "suspension", "hardpoints", "wheel", "vehicle", "analysis", "steering",
                  "actuation", "tubes", "loads"});
  Design d;
  d.name = root.optional("name") ? root["name"].string() : std::filesystem::path(path).stem().string();
  if (auto s = root.optional("description")) d.description = s->string();
  if (auto u = root.optional("units")) d.units = *unitsFromName(u->word({"in", "mm"}));
  if (auto f = root.optional("frame")) d.frame = *frameFromName(f->word({"slasim", "iso8855"}));
  if (auto s = root.optional("side")) d.side = s->word({"left", "right"}) == "right" ? Side::Right : Side::Left;
  if (auto s = root.optional("suspension"))
    d.layout.suspension = s->word({"double_wishbone", "macpherson"}) == "macpherson" ? Suspension::MacPherson : Suspension::DoubleWishbone;
  const Suspension suspension = d.layout.suspension;
  const PointReader read(d.frame, d.side);

  const Field points = root["hardpoints"];
  points.requireObject();
  const PointSet linkage_points = PointSet::corner(suspension);
  const PointSet other_points = PointSet::corner(suspension == Suspension::MacPherson ? Suspension::DoubleWishbone : Suspension::MacPherson);
  auto expected = [&] {
    std::string list;
    for (int i = 0; i < kHardPointCount; ++i)
      if (const P p = static_cast<P>(i); linkage_points.has(p) || p == P::Spindle) list += (list.empty() ? "" : ", ") + std::string(name(p));
    return list;
  };
  for (const auto& [key, value] : points.raw().items()) {
    const auto p = hardPointFromName(key);
    if (p && inHardpointsBlock(*p) && !linkage_points.has(*p) && other_points.has(*p))
      points[key].fail(suspension == Suspension::MacPherson
                           ? "is a double wishbone's point: a MacPherson corner (\"suspension\": \"macpherson\") has no upper arm (its hard "
                             "points: " + expected() + ")"
                           : "is a MacPherson strut's point: this corner is a double wishbone (set \"suspension\": \"macpherson\" for a "
                             "strut; a double wishbone's hard points: " + expected() + ")");
    if (!p || !inHardpointsBlock(*p))
      points[key].fail("unknown hard point (expected: " + expected() + "; the spring linkage's points go in actuation)");
  }
  d.points = linkage_points;
  for (int i = 0; i < kHardPointCount; ++i) {
    const P p = static_cast<P>(i);
    if (!linkage_points.has(p) || p == P::ContactPatch) continue;
    d.hardpoints[p] = read(points[kHardPointNames[i]]);
  }
  // The file's side: a left corner's wheel lies at +x (slasim), a right corner's at -x; after
  // mirroring in, both must be at +x.
  if (d.hardpoints[P::WheelCenter].x <= 0.0) {
    const char* expected = d.side == Side::Left ? "left" : "right";
    const char* where = d.frame == Frame::Slasim ? (d.side == Side::Left ? "x > 0" : "x < 0") : (d.side == Side::Left ? "y > 0" : "y < 0");
    throw InputError(path, at("hardpoints.wheel_center"),
                     fmt::format("lies on the wrong side of the centreline for side \"{}\" (a {} corner has its wheel at {} in the "
                                 "{} frame); set \"side\" to the corner the file describes",
                                 expected, expected, where, name(d.frame)));
  }
  readWheel(root, points, read, d);
  if (auto a = root.optional("actuation")) readActuation(*a, read, d);
  if (const auto problem = checkGeometry(d.hardpoints, d.layout)) throw InputError(path, at(fieldOf(problem->point)), problem->message);
  deriveContact(points, d, path);

  const Field v = root["vehicle"];
  v.allowOnly({"axle", "wheelbase", "cg_height", "brake_bias_front", "brakes", "drive", "rim_radius"});
  d.vehicle.axle = *axleFromName(v["axle"].word({"front", "rear"}));
  // In a vehicle file the car gives these; an axle may repeat them, but only with the same value.
  auto carValue = [&](std::string_view key, std::optional<double> of_car) {
    const std::optional<Field> f = v.optional(key);
    if (!f) return of_car ? *of_car : v[key].positiveNumber();  // (the required field's error)
    const double value = f->positiveNumber();
    if (of_car && std::abs(value - *of_car) > 1e-9 * std::max(1.0, std::abs(*of_car)))
      f->fail(fmt::format("is {:g} but the vehicle file's vehicle.{} is {:g} ({}): give it once, in the vehicle file", value, key,
                          *of_car, car->file));
    return value;
  };
  d.vehicle.wheelbase = carValue("wheelbase", car ? std::optional<double>(car->wheelbase) : std::nullopt);
  d.vehicle.cg_height = carValue("cg_height", car ? std::optional<double>(car->cg_height) : std::nullopt);
  if (car && car->brake_bias_front) d.vehicle.brake_bias_front = *car->brake_bias_front;
  if (auto b = v.optional("brake_bias_front")) {
    if (car && car->brake_bias_front && std::abs(b->number() - *car->brake_bias_front) > 1e-9)
      b->fail(fmt::format("is {:g} but the vehicle file's vehicle.brake_bias_front is {:g} ({}): give it once, in the vehicle file",
                          b->number(), *car->brake_bias_front, car->file));
    d.vehicle.brake_bias_front = b->number();
    if (d.vehicle.brake_bias_front < 0.0 || d.vehicle.brake_bias_front > 100.0)
      b->fail(fmt::format("is a percentage and must lie in 0-100, not {:g}", d.vehicle.brake_bias_front));
  }
  d.vehicle.brakes = Reaction::Outboard;
  if (auto b = v.optional("brakes")) d.vehicle.brakes = *reactionFromName(b->word({"outboard", "inboard", "none"}));
  d.vehicle.drive = d.vehicle.axle == Axle::Rear ? Reaction::Inboard : Reaction::None;
  if (auto dr = v.optional("drive")) d.vehicle.drive = *reactionFromName(dr->word({"none", "inboard", "outboard"}));
  if (auto r = v.optional("rim_radius")) d.vehicle.rim_radius = r->positiveNumber();

  d.analysis.travel = defaultTravel(d.units);
  if (auto a = root.optional("analysis")) {
    a->allowOnly({"travel", "steps", "roll", "roll_steps"});
    if (auto t = a->optional("travel")) d.analysis.travel = t->positiveNumber();
    if (auto s = a->optional("steps")) d.analysis.steps = positiveSteps(*s, kMaxSweepSteps);
    if (auto r = a->optional("roll")) {
      d.analysis.roll = r->positiveNumber();
      if (d.analysis.roll >= 45.0) r->fail(fmt::format("is the largest roll angle in degrees and must be below 45, not {:g}", d.analysis.roll));
    }
    if (auto s = a->optional("roll_steps")) d.analysis.roll_steps = positiveSteps(*s, kMaxSweepSteps);
  }

  if (auto s = root.optional("steering")) {
    s->allowOnly({"rack_travel", "steps", "c_factor"});
    if (d.vehicle.axle != Axle::Front) s->fail("only a front axle steers here (rear-wheel steering is not modelled)");
    SteeringSettings st;
    st.rack_travel = (*s)["rack_travel"].positiveNumber();
    if (auto n = s->optional("steps")) st.steps = positiveSteps(*n, kMaxSweepSteps);
    if (auto c = s->optional("c_factor")) st.c_factor = plausibleNumber(*c, kCFactor, d.units);
    d.steering = st;
  }
  // After the spring linkage and the vehicle, which a load case needs (docs/loads.md).
  if (auto t = root.optional("tubes")) readTubes(*t, d);
  if (auto l = root.optional("loads")) readLoads(*l, d);
  // Impossible layouts are errors here; suspicious values are warnings for the caller to show.
  for (const Finding& f : checkPlausibility(d))
    if (f.error) throw InputError(path, at(f.field), f.message);
  return d;
}

}  // namespace

double defaultTravel(Units units) { return 4.0 * 25.4 / millimetresPer(units); }

std::string designField(HardPoint p) { return fieldOf(p); }

Design parseDesign(const std::string& text, const std::string& path) {
  const json j = parseJsonText(text, path);
  return designFrom(Field(path, j), path);
}

Design designFromJson(const json& j, const std::string& label) { return designFrom(Field(label, j), label); }

Design axleDesignFrom(const json& j, const std::string& file, const std::string& root_path, const CarValues& car) {
  return designFrom(Field(file, j, root_path), file, &car);
}

Design readDesign(const std::string& path) {
  const json j = parseJsonFile(path);
  return designFrom(Field(path, j), path);
}

}  // namespace slasim::io
