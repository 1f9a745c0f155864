#include "slasim/io/targets_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "slasim/io/json_reader.hpp"
#include "slasim/io/loads_reader.hpp"
#include "slasim/analysis.hpp"
#include "slasim/vehicle_problem.hpp"

namespace slasim::io {

namespace {

// The targets file's own frame and unit (it says which, or that it follows the design's); its
// axes and values are converted to the design's.
struct Convention {
  Frame frame = Frame::Slasim;
  Units units = Units::Inch;
  double length = 1.0;  // a length of the targets file in the design's unit
};

Convention conventionOf(const Field& root, const Design& design) {
  Convention c;
  const std::string units = root["units"].word({"in", "mm", "design"});
  const std::string frame = root["frame"].word({"slasim", "iso8855", "design"});
  c.units = units == "design" ? design.units : *unitsFromName(units);
  c.frame = frame == "design" ? design.frame : *frameFromName(frame);
  c.length = unitScale(Quantity::Length, c.units, design.units);
  return c;
}

// The largest magnitude a target's statistic plausibly has, in the inch system (deg, in, %,
// lbf/in, ...), and for a gain or slope that much per inch of travel or rack or per degree of
// roll: far beyond any suspension (a steering wheel three turns from the centre, an instant
// centre 1000 in away), yet far from where a merit, the squared miss over the tolerance, would
// overflow. The smallest tolerance is kFinestTolerance of the same unit.
double plausibleMagnitude(Quantity q) {
  switch (q) {
    case Quantity::Angle: return 1080.0;
    case Quantity::Length: return 1000.0;
    case Quantity::Percent: return 1000.0;
    case Quantity::Ratio:
    case Quantity::AngleRatio: return 100.0;
    case Quantity::Stiffness: return 1e5;
    case Quantity::RollStiffness: return 1e7;
  }
  return 0.0;
}
constexpr double kFinestTolerance = 1e-6;
constexpr double kLargestWeight = 1e6;
constexpr double kLargestDistance = 1000.0;  // in: a packaging distance, as a length target

// A number of the targets file within `largest` of zero (`positive`: within [finest, largest]),
// both in the file's unit; refused naming the plausible range.
double plausible(const Field& f, double largest, double finest, bool positive, const std::string& unit, const std::string& what) {
  const double v = positive ? f.positiveNumber() : f.number();
  if (positive ? !(v >= finest && v <= largest) : !(std::abs(v) <= largest))
    f.fail(positive ? fmt::format("{:g} {} lies outside the plausible {:g} to {:g} {} for {}", v, unit, finest, largest, unit, what)
                    : fmt::format("{:g} {} lies outside the plausible ±{:g} {} for {}", v, unit, largest, unit, what));
  return v;
}

// The name of a slasim axis in the design file's frame.
std::string axisName(Frame frame, int slasim_axis) {
  for (int a = 0; a < 3; ++a)
    if (slasimAxis(frame, a) == slasim_axis) return std::string(1, "xyz"[a]);
  return "?";
}

// A core coordinate as the targets file writes it: its unit, its side (a right corner's lateral
// coordinates are mirrored in the core), so messages quote the file's own numbers.
double fileStart(double core_value, int axis, const Design& design, const Convention& conv) {
  return core_value / conv.length * (design.side == Side::Right && axis == 0 ? -1.0 : 1.0);
}

Variable variableFrom(const Field& f, const Design& design, const Convention& conv, const std::vector<Variable>& earlier) {
  f.allowOnly({"point", "points", "axis", "min", "max", "range"});
  // "point": one hard point, or "points": several moved together (offsets kept).
  std::vector<HardPoint> points;
  std::vector<std::string> names;
  if (f.has("point") == f.has("points")) f.fail("give either point or points (a list moved together)");
  if (auto one = f.optional("point")) {
    names.push_back(one->string());
  } else {
    const Field list = f["points"];
    if (list.arraySize() < 2) list.fail("must list at least two hard points (use point for one)");
    for (std::size_t i = 0; i < list.arraySize(); ++i) names.push_back(list.at(i).string());
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto p = hardPointFromName(names[i]);
    const Field where = f.has("point") ? f["point"] : f["points"].at(i);
    if (!p) where.fail(fmt::format("unknown hard point \"{}\" (expected one of: {})", names[i], hardPointList()));
    for (HardPoint q : points)
      if (q == *p) where.fail(fmt::format("{} is listed twice", names[i]));
    points.push_back(*p);
  }
  const std::string given_axis = f["axis"].word({"x", "y", "z"});
  const int file_axis = given_axis == "x" ? 0 : given_axis == "y" ? 1 : 2;
  Variable v;
  v.point = points.front();
  v.axis = slasimAxis(conv.frame, file_axis);
  const std::string axis_name = axisName(design.frame, v.axis);  // labels are in the design's frame
  std::string joined;
  for (const std::string& n : names) joined += (joined.empty() ? "" : "+") + n;
  v.label = joined + "." + axis_name;
  for (HardPoint p : points) {
    const std::string coordinate = std::string(name(p)) + "." + axis_name;
    if (!design.points.has(p))
      f.fail(fmt::format("{} cannot move: the design {}", coordinate,
                         p == HardPoint::ContactPatch ? "derives its contact patch from the spin axis (move wheel_center or the spindle)"
                                                      : "has no such point"));
    if (p == HardPoint::ContactPatch && v.axis != 0)
      f.fail(fmt::format("{} cannot move: the contact patch stays on the ground below the wheel centre "
                         "(move wheel_center instead)", coordinate));
    // A coordinate may be in one group and once alone ("raise both pivots, then tilt"), the two
    // displacements adding; twice alone or in two groups it would be moved twice the same way.
    for (std::size_t j = 0; j < earlier.size(); ++j) {
      const Variable& e = earlier[j];
      bool taken = e.point == p;
      for (const Follower& other : e.followers) taken = taken || other.point == p;
      if (!taken || e.axis != v.axis || e.followers.empty() != (points.size() == 1)) continue;
      f.fail(points.size() == 1 ? fmt::format("{} is listed twice", coordinate)
                                : fmt::format("{} is already in the group of variables[{}]: a coordinate may be in one group "
                                              "(and alone once)", coordinate, j));
    }
  }
  const double start = design.hardpoints[v.point][v.axis];
  for (std::size_t i = 1; i < points.size(); ++i) v.followers.push_back({points[i], design.hardpoints[points[i]][v.axis] - start});

  const auto range = f.optional("range");
  const auto min = f.optional("min");
  const auto max = f.optional("max");
  if (range && (min || max)) f.fail("give either range or min and max, not both");
  if (range) {
    const double r = range->positiveNumberIn(conv.length);
    v.lower = start - r;
    v.upper = start + r;
    // Movements are measured relative to the range: one that cannot move the coordinate at all
    // (below the coordinate's rounding) would divide by zero.
    if (!(v.upper - v.lower > 1e-9 * std::max(1.0, std::abs(start))))
      range->fail(fmt::format("{:g} is too small to move the coordinate (its value is {:g})", range->number(),
                              fileStart(start, v.axis, design, conv)));
    if (!std::isfinite(v.upper - v.lower)) range->fail(fmt::format("{:g} is too large: the bounds' width overflows", range->number()));
  } else {
    if (!min || !max) f.fail("needs min and max, or range");
    v.lower = min->numberIn(conv.length);
    v.upper = max->numberIn(conv.length);
    if (design.side == Side::Right && v.axis == 0) {  // the file's lateral bounds, mirrored into the core's left corner
      const double lo = v.lower;
      v.lower = -v.upper;
      v.upper = -lo;
    }
    // Messages speak the targets file's numbers: its unit, its side.
    const double file_min = min->number(), file_max = max->number();
    const double file_start = fileStart(start, v.axis, design, conv);
    if (!(v.lower < v.upper)) f.fail(fmt::format("min {:g} must be less than max {:g}", file_min, file_max));
    if (!(v.upper - v.lower > 1e-9 * std::max(1.0, std::abs(start))))
      f.fail(fmt::format("[{:g}, {:g}] is too narrow to move the coordinate", file_min, file_max));
    if (!std::isfinite(v.upper - v.lower)) f.fail(fmt::format("[{:g}, {:g}] is too wide: its width overflows", file_min, file_max));
    if (start < v.lower || start > v.upper)
      f.fail(fmt::format("the design's value {:g} lies outside [{:g}, {:g}]: the start must be within the bounds",
                         file_start, file_min, file_max));
  }
  return v;
}

// A target's goal: its value with a tolerance, or a min and/or max (with an optional
// tolerance), and its weight. `bound` and `tolerance` read one number each in the target's unit.
template <typename Bound, typename Tolerance>
void readGoal(const Field& f, Target& t, const Bound& bound, const Tolerance& tolerance) {
  if (auto v = f.optional("value")) {
    if (f.has("min") || f.has("max")) f.fail("give either value (with tolerance) or min and/or max, not both");
    t.value = bound(*v);
    t.tolerance = tolerance(f["tolerance"]);
  } else {
    if (auto mn = f.optional("min")) t.min = bound(*mn);
    if (auto mx = f.optional("max")) t.max = bound(*mx);
    if (!t.min && !t.max) f.fail("needs value and tolerance, or min and/or max");
    if (t.min && t.max && *t.min > *t.max) f.fail(fmt::format("min {:g} is greater than max {:g}", *t.min, *t.max));
    if (auto tol = f.optional("tolerance")) t.tolerance = tolerance(*tol);
  }
  if (auto w = f.optional("weight")) {
    t.weight = w->positiveNumber();
    if (t.weight > kLargestWeight) w->fail(fmt::format("{:g} lies outside the plausible weights, above 0 up to {:g}", t.weight, kLargestWeight));
  }
}

// A target's `robust` block: the manufacturing tolerance of every hard-point coordinate, its
// distribution and the share of cars that must meet the target.
RobustSpec readRobust(const Field& r, const Design& design, const Convention& conv) {
  r.allowOnly({"tolerance", "distribution", "quantile"});
  RobustSpec spec;
  // A manufacturing tolerance: a small fraction of the corner, at most the wheel's own radius
  // (as `slasim tolerance --tolerance`).
  const double radius = makeCorner(design.hardpoints, design.layout).tyre_radius / conv.length;
  const std::string length_unit(name(conv.units));
  spec.tolerance = plausible(r["tolerance"], radius, kFinestTolerance * unitScale(Quantity::Length, Units::Inch, conv.units), true,
                             length_unit, "a manufacturing tolerance (up to the tyre's loaded radius)") *
                   conv.length;
  if (auto d = r.optional("distribution")) spec.distribution = d->word({"uniform", "normal"}) == "normal" ? Distribution::Normal : Distribution::Uniform;
  if (auto q = r.optional("quantile")) {
    spec.quantile = q->number();
    if (!(spec.quantile > 0.0 && spec.quantile < 1.0)) q->fail(fmt::format("must lie strictly between 0 and 1, not {:g}", spec.quantile));
  }
  return spec;
}

// A target on the loads in the members (docs/loads.md): "motion": "loads", a case, a member's
// force or buckling safety factor, over the sweep of the case's motion.
Target loadTargetFrom(const Field& f, const Design& design, const Convention& conv) {
  f.allowOnly({"motion", "case", "metric", "statistic", "value", "tolerance", "min", "max", "weight", "window", "robust"});
  if (design.loads.empty()) f["motion"].fail("a loads target needs a design with load cases (its loads block, docs/loads.md)");
  Target t;
  const Field which = f["case"], metric = f["metric"], statistic = f["statistic"];
  LoadTargetProblem why;
  const std::optional<LoadTarget> lt = loadTargetOf(design, which.string(), metric.string(), statistic.string(), t.statistic, why);
  if (!lt) (why.part == "case" ? which : why.part == "metric" ? metric : statistic).fail(why.message);
  t.loads = *lt;
  t.motion = lt->motion;

  // Forces in the targets file's unit system (lbf with in, N with mm), converted to the design's;
  // a slope per its length unit; a safety factor has none.
  const bool factor = lt->quantity == LoadQuantity::BucklingSafetyFactor;
  const double newtons = 4.4482216152605;
  const double force_scale = conv.units == design.units ? 1.0 : conv.units == Units::Inch ? newtons : 1.0 / newtons;
  const double per_motion = info(t.motion).quantity == Quantity::Length ? conv.length : 1.0;  // a unit of the motion variable
  const double scale = factor ? 1.0 : t.statistic == Statistic::Slope ? force_scale / per_motion : force_scale;
  const double largest = factor ? 1e6 : 1e6 * (conv.units == Units::Inch ? 1.0 : newtons);  // as a load case's force
  const std::string unit = t.ref().unit(conv.units);
  const double finest = kFinestTolerance;
  auto bound = [&](const Field& b) { return plausible(b, largest, finest, false, unit, t.ref().label()) * scale; };
  auto tolerance = [&](const Field& b) { return plausible(b, largest, finest, true, unit, "a tolerance on " + t.ref().label()) * scale; };
  readGoal(f, t, bound, tolerance);
  if (auto r = f.optional("robust")) t.robust = readRobust(*r, design, conv);
  if (auto w = f.optional("window")) {
    const std::vector<double> values = motionValues(t.motion, design);
    const std::string length = unitName(info(t.motion).quantity, design.units);
    if (w->arraySize() != 2) w->fail(fmt::format("must be [from, to] of the {} ({})", info(t.motion).label, length));
    t.window = Window{w->at(0).numberIn(per_motion), w->at(1).numberIn(per_motion)};
    if (t.window->from > t.window->to) w->fail(fmt::format("from {:g} must not be greater than to {:g}", t.window->from, t.window->to));
    if (t.window->from < values.front() - 1e-9 || t.window->to > values.back() + 1e-9)
      w->fail(fmt::format("[{:g}, {:g}] lies outside the {} [{:g}, {:g}] {}", t.window->from, t.window->to,
                          t.motion == Motion::Heave ? std::string("travel") : std::string(info(t.motion).label), values.front(), values.back(), length));
    if (t.statistic == Statistic::Static) w->fail("a window has no meaning for the static statistic");
    int in = 0;
    for (double h : values) in += t.window->contains(h) ? 1 : 0;
    if (in < (t.statistic == Statistic::Slope ? 2 : 1)) w->fail("holds too few sweep positions");
  }
  return t;
}

Target targetFrom(const Field& f, const Design& design, const Convention& conv) {
  if (auto m = f.optional("motion"); m && m->raw().is_string() && m->raw().get<std::string>() == "loads") return loadTargetFrom(f, design, conv);
  if (auto m = f.optional("motion"); m && m->raw().is_string() && m->raw().get<std::string>() == "vehicle")
    m->fail("is a target on the whole car: it needs a vehicle file (docs/vehicle.md), not a design file");
  f.allowOnly({"motion", "metric", "statistic", "value", "tolerance", "min", "max", "weight", "window", "robust"});
  Target t;
  if (auto m = f.optional("motion")) {
    std::vector<std::string_view> names = motionNames();
    names.push_back("loads");    // read by loadTargetFrom
    names.push_back("vehicle");  // refused above: a vehicle file's
    t.motion = *motionFromName(m->word(names));
  }
  const std::string motion_name(info(t.motion).name);
  if (!hasMotion(t.motion, design))
    f.fail(fmt::format("a {0} target needs a design that has the {0} motion ({1} is not given)", motion_name, info(t.motion).range_field));
  const Field metric = f["metric"];
  const std::string metric_name = metric.string();
  const auto m = metricFromName(metric_name);
  if (!m || !belongsTo(*m, t.motion))
    metric.fail(fmt::format("unknown {} metric \"{}\" (expected one of: {})", motion_name, metric_name, metricList(t.motion)));
  t.metric = *m;
  if (!applies(t.metric, design))
    metric.fail(fmt::format("{} does not apply to this design ({} axle, brakes {}, drive {}{}{})", metric_name,
                            name(design.vehicle.axle), name(design.vehicle.brakes), name(design.vehicle.drive),
                            design.layout.actuation.has() ? "" : ", no spring linkage",
                            design.steering && design.steering->c_factor ? "" : ", no steering c_factor"));
  const Field statistic = f["statistic"];
  t.statistic = *statisticFromName(statistic.word({"static", "gain", "slope", "max_abs_change", "min", "max"}));

  // Values in the targets file's unit, converted to the design's; each within the plausible
  // range of its statistic, in the file's unit.
  const double scale = statisticScale(t.metric, t.statistic, t.motion, conv.units, design.units);
  const double inch_system = statisticScale(t.metric, t.statistic, t.motion, Units::Inch, conv.units);
  const double largest = plausibleMagnitude(info(t.metric).quantity) * inch_system, finest = kFinestTolerance * inch_system;
  const std::string statistic_unit = statisticUnit(t.metric, t.statistic, t.motion, conv.units);
  auto bound = [&](const Field& b) { return plausible(b, largest, finest, false, statistic_unit, t.ref().label()) * scale; };
  auto tolerance = [&](const Field& b) {
    return plausible(b, largest, finest, true, statistic_unit, "a tolerance on " + t.ref().label()) * scale;
  };
  readGoal(f, t, bound, tolerance);
  const std::vector<double> values = motionValues(t.motion, design);
  const std::string variable(info(t.motion).variable);
  const std::string unit = unitName(info(t.motion).quantity, design.units);
  if (auto w = f.optional("window")) {
    if (w->arraySize() != 2) w->fail(fmt::format("must be [from, to] of the {} ({})", variable, unit));
    const double per = unitScale(info(t.motion).quantity, conv.units, design.units);
    t.window = Window{w->at(0).numberIn(per), w->at(1).numberIn(per)};
    if (t.window->from > t.window->to) w->fail(fmt::format("from {:g} must not be greater than to {:g}", t.window->from, t.window->to));
    if (t.window->from < values.front() - 1e-9 || t.window->to > values.back() + 1e-9)
      w->fail(fmt::format("[{:g}, {:g}] lies outside the {} [{:g}, {:g}] {}", t.window->from, t.window->to, variable, values.front(),
                          values.back(), unit));
    if (t.statistic == Statistic::Static || t.statistic == Statistic::Gain)
      w->fail(fmt::format("a window has no meaning for the {} statistic", name(t.statistic)));
    int in = 0;
    for (double h : values) in += t.window->contains(h) ? 1 : 0;
    if (in < (t.statistic == Statistic::Slope ? 2 : 1)) w->fail("holds too few sweep positions");
  }
  if (auto r = f.optional("robust")) t.robust = readRobust(*r, design, conv);
  // Ackermann is undefined without steer (rack 0): its statistics need a window that leaves it out.
  if (t.metric == Metric::Ackermann || t.metric == Metric::AckermannError) {
    const bool includes_centre = t.statistic == Statistic::Static || t.statistic == Statistic::Gain ||
                                 t.statistic == Statistic::MaxAbsChange || !t.window || t.window->contains(0.0);
    if (includes_centre)
      f.fail(fmt::format("{} is undefined at rack 0 (no steer): use min, max or slope over a window that leaves it out, "
                         "e.g. \"window\": [{:g}, {:g}]", metric_name, 0.5 * values.back(), values.back()));
  }
  return t;
}

// A hard point the design gives, named at `f`.
HardPoint pointAt(const Field& f, const Design& design) {
  const std::string n = f.string();
  const auto p = hardPointFromName(n);
  if (!p) f.fail(fmt::format("unknown hard point \"{}\" (expected one of: {})", n, hardPointList()));
  if (!design.points.has(*p)) f.fail(fmt::format("the design has no {} (it is not given, or derived)", n));
  return *p;
}

// A point or direction [x, y, z] of the targets file into the design's core frame (slasim, left
// corner, the design's unit).
Vec3<double> vectorAt(const Field& f, const Design& design, const Convention& conv, double scale) {
  if (f.arraySize() != 3) f.fail(fmt::format("must have 3 coordinates [x, y, z], not {}", f.arraySize()));
  Vec3<double> v = toSlasim(conv.frame, Vec3<double>{f.at(0).numberIn(scale), f.at(1).numberIn(scale), f.at(2).numberIn(scale)});
  if (design.side == Side::Right) v = mirrored(v);
  return v;
}

Constraint constraintFrom(const Field& f, const Design& design, const Convention& conv) {
  Constraint c;
  const std::string type = f["type"].word({"inside_wheel", "min_distance", "max_distance", "on_plane", "joint_angle"});
  auto points = [&](std::size_t at_least, std::size_t at_most) {
    const Field list = f["points"];
    const std::size_t n = list.arraySize();
    if (n < at_least || n > at_most)
      list.fail(at_least == at_most ? fmt::format("must name {} hard points, not {}", at_least, n)
                                    : fmt::format("must name at least {} hard point, not {}", at_least, n));
    for (std::size_t i = 0; i < n; ++i) {
      const HardPoint p = pointAt(list.at(i), design);
      if (std::find(c.points.begin(), c.points.end(), p) != c.points.end()) list.at(i).fail("is named twice");
      c.points.push_back(p);
    }
  };
  if (type == "inside_wheel") {
    f.allowOnly({"type", "points", "clearance"});
    c.type = ConstraintType::InsideWheel;
    points(1, kHardPointCount);
    const ActuationLayout& al = design.layout.actuation;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const HardPoint p = c.points[i];
      const bool strut = design.layout.suspension == Suspension::MacPherson;
      const bool knuckle = p == HardPoint::UpperOuter || p == HardPoint::LowerOuter || p == HardPoint::TieRodOuter ||
                           p == HardPoint::StrutLower ||
                           (al.has() && al.body == Body::Upright && (p == HardPoint::RodOuter || p == HardPoint::SpringOuter));
      if (!knuckle)
        f["points"].at(i).fail(fmt::format("{} is not a point of the knuckle ({})", name(p),
                                           strut ? "lower_outer, strut_lower, tie_rod_outer"
                                                 : "upper_outer, lower_outer, tie_rod_outer, or the rod's outer point on the upright"));
    }
    if (auto cl = f.optional("clearance")) {
      c.value = cl->numberIn(conv.length);
      if (c.value < 0.0) cl->fail(fmt::format("must not be negative, not {:g}", cl->number()));
    }
    if (!design.vehicle.rim_radius) f.fail("inside_wheel needs the rim's inner radius: set vehicle.rim_radius in the design");
    if (*design.vehicle.rim_radius - c.value <= 0.0)
      f.fail(fmt::format("leaves no room: the rim's {:g} {} less the clearance is not positive", *design.vehicle.rim_radius, name(design.units)));
  } else if (type == "min_distance" || type == "max_distance") {
    f.allowOnly({"type", "points", "value"});
    c.type = type == "min_distance" ? ConstraintType::MinDistance : ConstraintType::MaxDistance;
    points(2, 2);
    const double in_file = unitScale(Quantity::Length, Units::Inch, conv.units);
    c.value = plausible(f["value"], kLargestDistance * in_file, kFinestTolerance * in_file, true, std::string(name(conv.units)),
                        "a distance between hard points") *
              conv.length;
  } else if (type == "on_plane") {
    f.allowOnly({"type", "points", "origin", "normal"});
    c.type = ConstraintType::OnPlane;
    points(1, kHardPointCount);
    c.origin = vectorAt(f["origin"], design, conv, conv.length);
    const Vec3<double> n = vectorAt(f["normal"], design, conv, 1.0);
    if (!(norm(n) > 0.0)) f["normal"].fail("is zero: a plane needs a direction");
    c.normal = normalized(n);
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const double off = dot(design.hardpoints[c.points[i]] - c.origin, c.normal);
      if (std::abs(off) > 1e-9)
        f["points"].at(i).fail(fmt::format("{} lies {:g} {} off the plane: a point must start on its plane", name(c.points[i]), off,
                                           name(design.units)));
    }
  } else {
    f.allowOnly({"type", "point", "max"});
    c.type = ConstraintType::JointAngle;
    const Field where = f["point"];
    const HardPoint p = pointAt(where, design);
    if (p != HardPoint::UpperOuter && p != HardPoint::LowerOuter && p != HardPoint::TieRodOuter && p != HardPoint::TieRodInner &&
        p != HardPoint::StrutTop)
      where.fail(fmt::format("{} is not a ball joint ({})", name(p),
                             design.layout.suspension == Suspension::MacPherson ? "lower_outer, strut_top (the top mount), tie_rod_outer, tie_rod_inner"
                                                                                : "upper_outer, lower_outer, tie_rod_outer, tie_rod_inner"));
    c.points = {p};
    const Field mx = f["max"];
    c.value = mx.positiveNumber();
    if (c.value >= 90.0) mx.fail(fmt::format("is a joint's largest angle in degrees and must be below 90, not {:g}", c.value));
  }
  return c;
}

Problem problemFrom(const Design& design, const Field& root) {
  root.allowOnly({"description", "units", "frame", "variables", "targets", "constraints"});
  if (auto d = root.optional("description")) d->string();
  const Convention conv = conventionOf(root, design);
  Problem p;
  p.design = design;
  const Field vars = root["variables"];
  const std::size_t nv = vars.arraySize();
  if (nv == 0) vars.fail("lists no variables");
  for (std::size_t i = 0; i < nv; ++i) p.variables.push_back(variableFrom(vars.at(i), design, conv, p.variables));
  const Field targets = root["targets"];
  const std::size_t nt = targets.arraySize();
  if (nt == 0) targets.fail("lists no targets");
  for (std::size_t i = 0; i < nt; ++i) p.targets.push_back(targetFrom(targets.at(i), design, conv));
  if (auto cs = root.optional("constraints"))
    for (std::size_t i = 0; i < cs->arraySize(); ++i) p.constraints.push_back(constraintFrom(cs->at(i), design, conv));
  return p;
}

// A target on the car: "motion": "vehicle", "metric" a vehicle value, its band; in the car's unit
// (a quantity of the registry converted from the targets file's).
VehicleTarget vehicleTargetFrom(const Field& f, const VehicleDesign& v, const Convention& conv) {
  f.allowOnly({"motion", "metric", "statistic", "value", "tolerance", "min", "max", "weight"});
  if (f["motion"].string() != "vehicle")
    f["motion"].fail("a vehicle targets file's targets are on the car (\"motion\": \"vehicle\"); an axle's own targets go in a "
                     "targets file for its design file");
  const Field metric = f["metric"];
  const std::optional<VehicleValue> value = vehicleValueFromName(metric.string());
  if (!value) {
    std::string names;
    for (const VehicleValueInfo& i : kVehicleValueInfo) names += (names.empty() ? "" : ", ") + std::string(i.key);
    metric.fail(fmt::format("\"{}\" is not a vehicle value (expected one of: {})", metric.string(), names));
  }
  if (auto s = f.optional("statistic")) s->word({"static"});
  VehicleTarget t;
  t.value = *value;
  const VehicleValueInfo& i = info(*value);
  double scale = 1.0;  // the targets file's unit in the car's
  if (i.unit == VehicleUnit::Quantity) scale = unitScale(i.quantity, conv.units, v.units);
  else if (i.unit == VehicleUnit::MomentPerRadian) scale = unitScale(Quantity::RollStiffness, conv.units, v.units);
  const auto bound = [&](const Field& x) { return x.numberIn(scale); };
  const auto tolerance = [&](const Field& x) {
    const double t = x.numberIn(scale);
    if (!(t >= 0.0)) x.fail(fmt::format("must not be negative, not {:g}", t));
    return t;
  };
  readGoal(f, t.goal, bound, tolerance);
  if (t.value == VehicleValue::AntiDive || t.value == VehicleValue::AntiSquat || t.value == VehicleValue::AntiLift) {
    const Design& axle = t.value == VehicleValue::AntiDive ? v.front : v.rear;
    const Metric m = t.value == VehicleValue::AntiDive ? Metric::AntiDive : t.value == VehicleValue::AntiSquat ? Metric::AntiSquat : Metric::AntiLift;
    if (!applies(m, axle)) metric.fail(fmt::format("does not apply to this car's {} axle (its brakes or drive)", name(axle.vehicle.axle)));
  }
  return t;
}

VehicleProblem vehicleProblemFrom(const VehicleDesign& v, const Field& root) {
  root.allowOnly({"description", "units", "frame", "variables", "targets"});
  if (auto d = root.optional("description")) d->string();
  VehicleProblem p;
  p.vehicle = v;
  const Field vars = root["variables"];
  const std::size_t nv = vars.arraySize();
  if (nv == 0) vars.fail("lists no variables");
  for (std::size_t k = 0; k < nv; ++k) {
    const Field f = vars.at(k);
    f.requireObject();
    const Axle axle = *axleFromName(f["axle"].word({"front", "rear"}));
    const int a = axle == Axle::Front ? 0 : 1;
    const Design& d = v.axle(axle);
    // The variable as a corner's targets file gives it, without the axle it belongs to.
    json without_axle = f.raw();
    without_axle.erase("axle");
    const Field corner_field(f.file(), without_axle, f.path());
    Variable var = variableFrom(corner_field, d, conventionOf(root, d), p.variables[a]);
    var.label = std::string(name(axle)) + "." + var.label;
    p.variables[a].push_back(std::move(var));
  }
  const Convention conv = conventionOf(root, v.front);
  const Field targets = root["targets"];
  const std::size_t nt = targets.arraySize();
  if (nt == 0) targets.fail("lists no targets");
  for (std::size_t k = 0; k < nt; ++k) p.targets.push_back(vehicleTargetFrom(targets.at(k), v, conv));
  return p;
}

}  // namespace

VehicleProblem readVehicleProblem(const VehicleDesign& vehicle, const std::string& path) {
  const json j = parseJsonFile(path);
  return vehicleProblemFrom(vehicle, Field(path, j));
}

Problem parseProblem(const Design& design, const std::string& text, const std::string& path) {
  const json j = parseJsonText(text, path);
  return problemFrom(design, Field(path, j));
}

Problem problemFromJson(const Design& design, const json& j, const std::string& label) { return problemFrom(design, Field(label, j)); }

Problem readProblem(const Design& design, const std::string& path) {
  const json j = parseJsonFile(path);
  return problemFrom(design, Field(path, j));
}

int targetNamed(const Problem& p, const std::string& given, const std::string& targets_name, const std::string& where) {
  if (!given.empty() && std::all_of(given.begin(), given.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    // More digits than any index could have are out of range too (and not an overflow).
    const std::size_t j = given.size() > 9 ? p.targets.size() : std::stoul(given);
    if (j >= p.targets.size())
      throw InputError(where, "", fmt::format("{} is not a target index of {} (0 to {})", given, targets_name, p.targets.size() - 1));
    return static_cast<int>(j);
  }
  int found = -1;
  for (std::size_t j = 0; j < p.targets.size(); ++j) {
    if (p.targets[j].ref().label() != given) continue;
    if (found >= 0)
      throw InputError(where, "", fmt::format("\"{}\" names two targets of {} ({} and {}): give the index", given, targets_name, found, j));
    found = static_cast<int>(j);
  }
  if (found < 0) {
    std::string known;
    for (std::size_t j = 0; j < p.targets.size(); ++j) known += fmt::format("{}{} {}", j == 0 ? "" : ", ", j, p.targets[j].ref().label());
    throw InputError(where, "", fmt::format("\"{}\" is not a target of {} (its targets, by index and label: {})", given, targets_name, known));
  }
  return found;
}

}  // namespace slasim::io
