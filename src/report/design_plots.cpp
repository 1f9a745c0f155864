#include "slasim/report/design_plots.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include <fmt/format.h>

namespace slasim::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using P = HardPoint;
using V = Vec3<double>;

// The five positions of the seed's front view: full and half rebound, ride, half and full jounce.
std::vector<std::size_t> fivePositions(const Sweep& s) {
  const std::size_t last = s.positions.size() - 1, ride = s.ride_index;
  return {ride, ride + (last - ride + 1) / 2, last, ride / 2, 0};
}

// "+1.04 in jounce"; with the part of the travel it is: "half jounce, +1.00 in".
std::string positionLabel(double travel, Units u, const char* part = nullptr) {
  if (std::abs(travel) < 1e-12) return std::string(info(Motion::Heave).zero);
  const char* way = travel > 0 ? "jounce" : "rebound";
  if (part) return fmt::format("{} {}, {:+.2f} {}", part, way, travel, name(u));
  return fmt::format("{:+.2f} {} {}", travel, name(u), way);
}

// The full jounce of a complete sweep is its last position.
const char* lastPart(const Sweep& s) { return s.complete() ? "full" : nullptr; }

// Names of the lateral, vertical and longitudinal axes in the design file's frame.
struct AxisNames {
  std::string lateral, vertical, longitudinal;
};
AxisNames axisNames(const Design& d) {
  if (d.frame == Frame::Slasim) return {"x, lateral, + left", "y, vertical", "z, forward"};
  return {"y, lateral, + left", "z, vertical", "x, forward"};
}

// A core point (slasim frame, left corner) in the design file's lateral sense: a right corner
// is drawn where it is, at negative lateral coordinates.
double lateral(const Design& d, double x) { return d.side == Side::Right ? -x : x; }

void segment(Series& s, double x0, double y0, double x1, double y1) {
  s.points.emplace_back(x0, y0);
  s.points.emplace_back(x1, y1);
  s.points.emplace_back(kNaN, kNaN);
}

// Front view (lateral, vertical) of a segment between two core points.
void front(Series& s, const Design& d, const V& a, const V& b) { segment(s, lateral(d, a.x), a.y, lateral(d, b.x), b.y); }

// The linkage at pose `q` as the segments of `kinds` its drawing has (linkageSegments), each
// passed to `seg(a, b)` as core points. With `arms_as_lines`, an arm's legs are one line from the
// midpoint of their chassis ends, as front views draw them (the legs overlap there).
template <typename Seg>
void drawLinkage(const Corner<double>& c, const Pose<double>& q, std::initializer_list<SegmentKind> kinds, bool arms_as_lines, Seg&& seg) {
  const auto& segments = linkageSegments(c);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const LinkageSegment& g = segments[i];
    if (std::find(kinds.begin(), kinds.end(), g.kind) == kinds.end()) continue;
    if (g.kind != SegmentKind::Arm || !arms_as_lines) {
      seg(pointAt(c, q, g.a), pointAt(c, q, g.b));
      continue;
    }
    // The arm's line, drawn at its first leg: from the mean of its legs' chassis ends.
    bool first = true;
    V chassis{0, 0, 0};
    int legs = 0;
    for (std::size_t j = 0; j < segments.size(); ++j) {
      if (segments[j].kind != SegmentKind::Arm || segments[j].b != g.b) continue;
      first = first && j >= i;
      chassis = chassis + pointAt(c, q, segments[j].a);
      ++legs;
    }
    if (first) seg(chassis * (1.0 / legs), pointAt(c, q, g.b));
  }
}

// What a front view draws of the linkage: the arms as lines, the steering axis, a strut and the
// tie rod.
constexpr std::initializer_list<SegmentKind> kFrontViewKinds = {SegmentKind::Arm, SegmentKind::SteeringAxis, SegmentKind::Strut,
                                                                SegmentKind::TieRod};

// The axis of a motion's variable and what its 0 is, from its registry row.
std::string motionAxis(Motion m, Units u) { return axisLabel(std::string(info(m).axis), unitName(info(m).quantity, u)); }

const Sweep* sweepOfCurve(const Curve& c, Motion m) {
  const MotionResult* r = c.analysis->result(m);
  return r ? &r->sweep : nullptr;
}

Plot motionFrame(Motion motion, Units units, const std::string& id, const std::string& title, const std::string& y_label) {
  Plot p;
  p.id = id;
  p.title = title;
  p.x_label = motionAxis(motion, units);
  p.y_label = y_label;
  p.marker_x = 0.0;
  p.marker_label = std::string(info(motion).zero);
  return p;
}

// Target bands and gain lines of `targets` on (motion, metric), drawn about the last curve. A
// target with a window is drawn over its window only: the curve may leave the band outside it
// and still meet the target.
void addTargets(Plot& p, const std::vector<Curve>& curves, Motion motion, Metric metric, const std::vector<Target>& targets) {
  const Sweep* last = curves.empty() ? nullptr : sweepOfCurve(curves.back(), motion);
  const bool has_ride = last && !last->positions.empty() && last->ride().metrics.has(metric);
  for (const Target& t : targets) {
    if (t.loads || t.metric != metric || t.motion != motion) continue;
    const std::string label = "target " + t.label() + " " + t.desired();
    const double from = t.window ? t.window->from : kNaN, to = t.window ? t.window->to : kNaN;
    if (t.statistic == Statistic::Static || t.statistic == Statistic::Min || t.statistic == Statistic::Max) {
      Band band = targetBand(t, label);
      band.x_from = from;
      band.x_to = to;
      if (std::isfinite(band.lo) || std::isfinite(band.hi)) p.bands.push_back(band);
    } else if (t.statistic == Statistic::MaxAbsChange && has_ride) {
      const double ride = last->ride().metrics[metric];
      const double m = t.value ? *t.value + t.tolerance : t.max.value_or(kNaN);
      if (std::isfinite(m)) p.bands.push_back({ride - m, ride + m, label, "#2ca02c", from, to});
    } else if ((t.statistic == Statistic::Gain || t.statistic == Statistic::Slope) && has_ride) {
      const double ride = last->ride().metrics[metric];
      const double h0 = t.window ? from : last->positions.front().at, h1 = t.window ? to : last->positions.back().at;
      std::vector<double> slopes;
      if (t.value) slopes = {*t.value - t.tolerance, *t.value + t.tolerance};
      if (t.min) slopes.push_back(*t.min);
      if (t.max) slopes.push_back(*t.max);
      Series s;
      s.name = label;
      s.color = "#2ca02c";
      s.dashed = true;
      s.width = 1.2;
      for (double k : slopes) segment(s, h0, ride + k * h0, h1, ride + k * h1);
      p.series.push_back(s);
    }
  }
}

Series curveSeries(const Curve& c, const Sweep& sweep, Metric metric, const std::string& name, const std::string& color) {
  Series s;
  s.name = name;
  s.color = color;
  s.dashed = c.dashed;
  for (const SweepPosition& pos : sweep.positions) s.points.emplace_back(pos.at, pos.metrics.has(metric) ? pos.metrics[metric] : kNaN);
  return s;
}

}  // namespace

std::string axisLabel(const std::string& what, const std::string& unit) { return what + " [" + unit + "]"; }

Band targetBand(const Target& t, const std::string& label) {
  const double lo = t.value ? *t.value - t.tolerance : t.min.value_or(kNaN);
  const double hi = t.value ? *t.value + t.tolerance : t.max.value_or(kNaN);
  return {lo, hi, label, "#2ca02c"};
}

Plot metricPlot(const std::vector<Curve>& curves, Motion motion, Metric metric, Units units, const std::vector<Target>& targets) {
  const MetricInfo& mi = info(metric);
  const std::string what(motion == Motion::Heave && !mi.wording.heave_title.empty() ? mi.wording.heave_title : mi.label);
  const std::string id = motion == Motion::Heave ? "plot-" + std::string(mi.name)
                                                 : fmt::format("plot-{}-{}", info(motion).name, mi.name);
  Plot p = motionFrame(motion, units, id, what + " against " + std::string(info(motion).label), axisLabel(std::string(mi.label), unitName(mi.quantity, units)));
  for (const Curve& c : curves)
    if (const Sweep* s = sweepOfCurve(c, motion)) p.series.push_back(curveSeries(c, *s, metric, c.label, c.color));
  addTargets(p, curves, motion, metric, targets);
  return p;
}

Plot metricsPlot(const std::vector<Curve>& curves, Motion motion, const std::vector<Metric>& metrics, Units units, const std::string& id,
                 const std::string& title, const std::string& y_label) {
  Plot p = motionFrame(motion, units, id, title, y_label);
  for (const Curve& c : curves) {
    const Sweep* s = sweepOfCurve(c, motion);
    if (!s) continue;
    for (std::size_t i = 0; i < metrics.size(); ++i) {
      const std::string name = curves.size() > 1 ? c.label + ": " + std::string(info(metrics[i]).label) : std::string(info(metrics[i]).label);
      p.series.push_back(curveSeries(c, *s, metrics[i], name, c.dashed ? c.color : paletteColor(i)));
    }
  }
  return p;
}

Plot frontViewPlot(const Design& d, const Analysis& a, const std::string& title, const std::string& id) {
  Plot p;
  p.id = id;
  p.title = title;
  const AxisNames axes = axisNames(d);
  p.x_label = axisLabel(axes.lateral, std::string(name(d.units)));
  p.y_label = axisLabel(axes.vertical, std::string(name(d.units)));
  p.equal_aspect = true;
  p.height = 420;
  // Half jounce and half rebound exactly: the sweep's positions lie on its steps, and with an odd
  // number of steps none lies at half the travel (the baseline's 25 steps of 0.08 in put the
  // nearest at 1.04 of its 2 in of jounce). Two steps each way are the five positions.
  const Sweep& sweep = a.heave().sweep;
  const Sweep five = sweep.complete() && sweep.positions.size() > 1
                         ? runHeaveSweep(a.corner, sweep.params, sweep.positions.back().at - sweep.positions.front().at, 2)
                         : Sweep{};
  const bool halves = five.complete() && five.positions.size() == 5;
  const Sweep& drawn = halves ? five : sweep;
  const char* parts[] = {nullptr, "half", "full", "half", "full"};
  const std::vector<std::size_t> rows = fivePositions(drawn);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SweepPosition& pos = drawn.positions[rows[k]];
    const Pose<double>& q = pos.pose();
    Series s;
    s.name = positionLabel(pos.at, d.units, halves ? parts[k] : nullptr);
    s.color = paletteColor(k);
    s.width = k == 0 ? 2.4 : 1.4;
    s.dashed = k != 0;
    drawLinkage(a.corner, q, kFrontViewKinds, true, [&](const V& x, const V& y) { front(s, d, x, y); });
    // The wheel's vertical diameter in its centre plane, and its spin axis.
    front(s, d, q.contact, q.wheel_center + (q.wheel_center - q.contact));
    const double half_length = 0.4 * a.corner.tyre_radius;  // drawn length of the spin axis each side
    front(s, d, q.wheel_center - q.spin_axis * half_length, q.wheel_center + q.spin_axis * half_length);
    // The ground under the contact point.
    front(s, d, q.contact - V{half_length, 0, 0}, q.contact + V{half_length, 0, 0});
    if (a.corner.actuation && a.corner.actuation->layout.kind != ActuationKind::Strut) {  // (a strut's is drawn above)
      const ActuationPose<double>& ap = q.actuation;
      const bool rocker = a.corner.actuation->layout.kind == ActuationKind::Rocker;
      if (rocker) {
        front(s, d, ap.outer, ap.rod_inner);
        front(s, d, ap.spring_end, a.corner.actuation->spring_chassis);
      } else {
        front(s, d, ap.outer, a.corner.actuation->spring_chassis);
      }
    }
    p.series.push_back(s);
  }
  return p;
}

Plot obliqueViewPlot(const Design& d, const Analysis& a) {
  Plot p;
  p.id = "plot-oblique";
  p.title = "the corner in full jounce (oblique view from front, outboard, above)";
  p.x_label = axisLabel("projected, across the view", std::string(name(d.units)));
  p.y_label = axisLabel("projected, up the view", std::string(name(d.units)));
  p.equal_aspect = true;
  p.height = 420;
  // Orthographic camera 35 deg outboard of straight ahead, 20 deg above (slasim frame).
  const double az = 35.0 * M_PI / 180.0, el = 20.0 * M_PI / 180.0;
  const V toward_camera{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
  const V right = normalized(cross(V{0, 1, 0}, toward_camera));
  const V up = cross(toward_camera, right);
  auto project = [&](const V& x) { return std::pair{dot(x, right), dot(x, up)}; };
  auto draw = [&](const Pose<double>& q, const std::string& label, const std::string& color, bool dashed) {
    Series s;
    s.name = label;
    s.color = color;
    s.dashed = dashed;
    s.width = dashed ? 1.2 : 2.0;
    auto seg = [&](const V& x, const V& y) {
      const auto [x0, y0] = project(x);
      const auto [x1, y1] = project(y);
      segment(s, x0, y0, x1, y1);
    };
    drawLinkage(a.corner, q,
                {SegmentKind::Arm, SegmentKind::PivotAxis, SegmentKind::SteeringAxis, SegmentKind::SteeringArm, SegmentKind::Upright,
                 SegmentKind::Strut, SegmentKind::TieRod},
                false, seg);
    // The wheel's centre-plane circle.
    const V a1 = normalized(q.contact - q.wheel_center);
    const V a2 = cross(q.spin_axis, a1);
    for (int i = 0; i <= 48; ++i) {
      const double t = 2.0 * M_PI * i / 48;
      const auto [x, y] = project(q.wheel_center + (a1 * std::cos(t) + a2 * std::sin(t)) * a.corner.tyre_radius);
      s.points.emplace_back(x, y);
    }
    s.points.emplace_back(kNaN, kNaN);
    p.series.push_back(s);
  };
  // Not grey and dashed: that is the reference design's style where designs are overlaid. The
  // colours are the linkage view's.
  const Sweep& heave = a.heave().sweep;
  draw(heave.ride().pose(), std::string(info(Motion::Heave).zero), "#1f77b4", true);
  const SweepPosition& top = heave.positions.back();
  draw(top.pose(), positionLabel(top.at, d.units, lastPart(heave)), "#d62728", false);
  return p;
}

Plot corneringPlot(const std::vector<Curve>& curves, Units units) {
  Plot p;
  p.id = "plot-cornering-roll-center";
  p.title = "roll centre in cornering, the seed's construction (left corner in jounce, right in rebound)";
  p.x_label = axisLabel("lateral, + toward the jounced (left) corner", std::string(name(units)));
  p.y_label = axisLabel("height above the ride-height ground", std::string(name(units)));
  for (const Curve& c : curves) {
    Series s;
    const double roll = c.analysis->cornering.empty() ? 0.0 : c.analysis->cornering.back().roll_angle;
    s.name = fmt::format("{} (0 to {:.2f} deg roll)", c.label, roll);
    s.color = c.color;
    s.dashed = c.dashed;
    s.markers = true;
    for (const CorneringRollCenter& rc : c.analysis->cornering)
      s.points.emplace_back(rc.defined ? rc.lateral : kNaN, rc.defined ? rc.height : kNaN);
    p.series.push_back(s);
  }
  return p;
}

Plot steerAnglesPlot(const std::vector<Curve>& curves, const Design& d) {
  Plot p = metricsPlot(curves, Motion::Steer, {Metric::SteerLeft, Metric::SteerRight}, d.units, "plot-steer-angles",
                       "steer angle of each wheel against rack",
                       axisLabel("steer angle, + to the left", unitName(info(Metric::SteerLeft).quantity, d.units)));
  // The outer wheel's angle that ideal Ackermann asks for, for the last curve's inner wheel.
  const Curve& main = curves.back();
  const Sweep* s = sweepOfCurve(main, Motion::Steer);
  if (!s) return p;
  const double t_over_l = 2.0 * main.analysis->corner.ride_contact.x / d.vehicle.wheelbase;
  Series ideal;
  ideal.name = "ideal Ackermann, outer wheel";
  ideal.color = "#2ca02c";
  ideal.dashed = true;
  ideal.width = 1.4;
  for (const SweepPosition& pos : s->positions) {
    const double mean = pos.metrics[Metric::MeanSteer];
    if (pos.at == 0.0 || mean == 0.0) {
      ideal.points.emplace_back(pos.at, 0.0);
      continue;
    }
    const double sign = mean > 0 ? 1.0 : -1.0;
    const double inner = sign * (sign > 0 ? pos.metrics[Metric::SteerLeft] : pos.metrics[Metric::SteerRight]) * kRadiansPerDegree;
    const double outer = std::atan(1.0 / (1.0 / std::tan(inner) + t_over_l)) * kDegreesPerRadian;
    ideal.points.emplace_back(pos.at, sign * outer);
  }
  p.series.push_back(ideal);
  return p;
}

Plot againstSteerPlot(const std::vector<Curve>& curves, Metric metric, Units units) {
  const MetricInfo& mi = info(metric);
  Plot p;
  p.id = "plot-steer-" + std::string(mi.name) + "-against-steer";
  const MetricInfo& mean = info(Metric::MeanSteer);
  p.title = std::string(mi.label) + " against " + std::string(mean.label);
  p.x_label = axisLabel(std::string(mean.label) + ", + to the left", unitName(mean.quantity, units));
  p.y_label = axisLabel(std::string(mi.label), unitName(mi.quantity, units));
  p.marker_x = 0.0;
  p.marker_label = "straight ahead";
  for (const Curve& c : curves) {
    const Sweep* s = sweepOfCurve(c, Motion::Steer);
    if (!s) continue;
    Series series;
    series.name = c.label;
    series.color = c.color;
    series.dashed = c.dashed;
    for (const SweepPosition& pos : s->positions)
      series.points.emplace_back(pos.metrics[Metric::MeanSteer], pos.metrics.has(metric) ? pos.metrics[metric] : kNaN);
    p.series.push_back(series);
  }
  return p;
}

Plot topViewPlot(const Design& d, const Analysis& a) {
  Plot p;
  p.id = "plot-top-view";
  p.title = "the axle from above, rack centred and at full lock";
  const AxisNames axes = axisNames(d);
  p.x_label = axisLabel(axes.lateral, std::string(name(d.units)));
  p.y_label = axisLabel(axes.longitudinal, std::string(name(d.units)));
  p.equal_aspect = true;
  p.height = 460;
  const MotionResult* steer = a.result(Motion::Steer);
  if (!steer || steer->sweep.positions.empty()) return p;
  const double r = a.corner.tyre_radius;
  auto draw = [&](const SweepPosition& pos, const std::string& label, const std::string& color, bool dashed) {
    Series s;
    s.name = label;
    s.color = color;
    s.dashed = dashed;
    s.width = dashed ? 1.2 : 2.0;
    // Each wheel: its ground line through the contact point, the steering arm, the tie rod.
    for (int side = 0; side < 2; ++side) {
      const Pose<double>& q = side == 0 ? pos.state.left : pos.state.right;
      auto top = [&](const V& x) { return std::pair{lateral(d, side == 0 ? x.x : -x.x), x.z}; };
      const V heading = normalized(cross(V{0, 1, 0}, q.spin_axis));  // forward along the wheel plane
      auto seg = [&](const V& x, const V& y) {
        const auto [x0, z0] = top(x);
        const auto [x1, z1] = top(y);
        segment(s, x0, z0, x1, z1);
      };
      seg(q.contact - heading * r, q.contact + heading * r);
      drawLinkage(a.corner, q, {SegmentKind::SteeringArm, SegmentKind::TieRod}, false, seg);
    }
    // The rack between the two tie rod inner joints.
    const V li = pointAt(a.corner, pos.state.left, HardPoint::TieRodInner), ri = mirrored(pointAt(a.corner, pos.state.right, HardPoint::TieRodInner));
    segment(s, lateral(d, li.x), li.z, lateral(d, ri.x), ri.z);
    p.series.push_back(s);
  };
  const Sweep& s = steer->sweep;
  // Not grey and dashed, the reference design's style (as the oblique view).
  draw(s.ride(), std::string(info(Motion::Steer).zero), "#1f77b4", true);
  draw(s.positions.back(), fmt::format("rack {:+.2f} {}", s.positions.back().at, name(d.units)), "#d62728", false);
  return p;
}

Plot rollCentrePathPlot(const std::vector<Curve>& curves, Units units) {
  Plot p;
  p.id = "plot-roll-center-path";
  p.title = "roll centre in roll (both wheels on the rolled ground)";
  p.x_label = axisLabel("lateral, body axes, + left", std::string(name(units)));
  p.y_label = axisLabel("height above the rolled ground", std::string(name(units)));
  for (const Curve& c : curves) {
    const Sweep* s = sweepOfCurve(c, Motion::Roll);
    if (!s) continue;
    Series series;
    series.name = fmt::format("{} ({:+g} to {:+g} deg)", c.label, s->positions.front().at, s->positions.back().at);
    series.color = c.color;
    series.dashed = c.dashed;
    series.markers = true;
    for (const SweepPosition& pos : s->positions) {
      const bool ok = pos.metrics.has(Metric::RollCenterLateral) && pos.metrics.has(Metric::RollCenterHeight);
      series.points.emplace_back(ok ? pos.metrics[Metric::RollCenterLateral] : kNaN, ok ? pos.metrics[Metric::RollCenterHeight] : kNaN);
    }
    p.series.push_back(series);
  }
  return p;
}

Plot rolledAxlePlot(const Design& d, const Analysis& a) {
  Plot p;
  p.id = "plot-rolled-axle";
  p.equal_aspect = true;
  p.height = 420;
  p.x_label = axisLabel("along the ground, + left", std::string(name(d.units)));
  p.y_label = axisLabel("above the ground", std::string(name(d.units)));
  const MotionResult* roll = a.result(Motion::Roll);
  if (!roll || roll->sweep.positions.empty()) return p;
  const SweepPosition& pos = roll->sweep.positions.back();
  const double phi = pos.at * kRadiansPerDegree;
  p.title = fmt::format("the axle at {:+g} deg of roll, seen from the front over level ground", pos.at);
  // Body axes turned by phi so that the ground's normal is vertical, the ground at height 0.
  const double c = std::cos(phi), s = std::sin(phi);
  const V n = groundNormal(pos.at, false);
  const Pose<double>& left = pos.state.left;
  const V c_left = lowestPoint(left.wheel_center, left.spin_axis, a.corner.tyre_radius, n);
  const double ground = c_left.x * s + c_left.y * c;
  auto g = [&](const V& x) { return std::pair{x.x * c - x.y * s, x.x * s + x.y * c - ground}; };
  Series body, wheels, ground_line;
  body.name = "body and arms";
  body.color = "#1f77b4";
  wheels.name = "wheels";
  wheels.color = "#d62728";
  ground_line.name = "ground";
  ground_line.color = "#555555";
  auto seg = [&](Series& series, const V& x, const V& y) {
    const auto [x0, y0] = g(x);
    const auto [x1, y1] = g(y);
    segment(series, x0, y0, x1, y1);
  };
  // The body across the axle between each arm's chassis ends (the arms drawn as lines).
  drawLinkage(a.corner, left, {SegmentKind::Arm}, true, [&](const V& chassis, const V&) { seg(body, chassis, mirrored(chassis)); });
  for (int side = 0; side < 2; ++side) {
    const Pose<double>& q = side == 0 ? pos.state.left : pos.state.right;
    auto m = [&](const V& x) { return side == 0 ? x : mirrored(x); };
    drawLinkage(a.corner, q, {SegmentKind::Arm, SegmentKind::SteeringAxis, SegmentKind::Strut}, true,
                [&](const V& x, const V& y) { seg(body, m(x), m(y)); });
    const V contact = lowestPoint(q.wheel_center, q.spin_axis, a.corner.tyre_radius, groundNormal(pos.at, side == 1));
    seg(wheels, m(contact), m(q.wheel_center + (q.wheel_center - contact)));
  }
  const double span = 1.2 * a.corner.ride_contact.x;
  segment(ground_line, -span, 0.0, span, 0.0);
  p.series = {body, wheels, ground_line};
  if (pos.metrics.has(Metric::RollCenterLateral)) {
    Series rc;
    rc.name = "roll centre";
    rc.color = "#2ca02c";
    rc.markers = true;
    // Back to body axes from (lateral, height above the ground), then turned like the rest.
    const double x = pos.metrics[Metric::RollCenterLateral], above = pos.metrics[Metric::RollCenterHeight];
    const double y = (above + ground - x * s) / c;
    rc.points.push_back(g(V{x, y, 0}));
    p.series.push_back(rc);
  }
  return p;
}

Plot linkagePlot(const Design& d, const Analysis& a) {
  Plot p;
  p.id = "plot-linkage";
  p.title = "the spring linkage from the front, ride height and full jounce";
  const AxisNames axes = axisNames(d);
  p.x_label = axisLabel(axes.lateral, std::string(name(d.units)));
  p.y_label = axisLabel(axes.vertical, std::string(name(d.units)));
  p.equal_aspect = true;
  p.height = 420;
  if (!a.corner.actuation) return p;
  const Actuation<double>& act = *a.corner.actuation;
  const HardPoints<double>& h = a.corner.design;
  auto draw = [&](const SweepPosition& pos, const std::string& label, const std::string& color, bool dashed) {
    const Pose<double>& q = pos.pose();
    const ActuationPose<double>& ap = q.actuation;
    Series s;
    s.name = label;
    s.color = color;
    s.dashed = dashed;
    s.width = dashed ? 1.2 : 2.0;
    drawLinkage(a.corner, q, {SegmentKind::Arm, SegmentKind::SteeringAxis, SegmentKind::Strut}, true,
                [&](const V& x, const V& y) { front(s, d, x, y); });
    if (act.layout.kind == ActuationKind::Strut) {  // the spring is the strut, drawn with the linkage
      p.series.push_back(s);
      return;
    }
    if (act.layout.kind == ActuationKind::Rocker) {
      const V pivot = (h[P::RockerAxisA] + h[P::RockerAxisB]) * 0.5;
      front(s, d, ap.outer, ap.rod_inner);
      front(s, d, pivot, ap.rod_inner);
      front(s, d, pivot, ap.spring_end);
      if (act.layout.bar) {
        front(s, d, pivot, ap.bar_rocker);
        front(s, d, ap.bar_rocker, ap.bar_arm_end);
      }
    }
    front(s, d, ap.spring_end, act.spring_chassis);
    p.series.push_back(s);
  };
  const Sweep& heave = a.heave().sweep;
  draw(heave.ride(), std::string(info(Motion::Heave).zero), "#1f77b4", false);
  const SweepPosition& top = heave.positions.back();
  draw(top, positionLabel(top.at, d.units, lastPart(heave)), "#d62728", true);
  return p;
}

namespace {

// The plots of one motion of the last curve's analysis, appended to `plots`.
using MotionPlots = void (*)(std::vector<Plot>& plots, const Design& d, const std::vector<Curve>& curves, const std::vector<Target>& targets);

void heavePlots(std::vector<Plot>& plots, const Design& d, const std::vector<Curve>& curves, const std::vector<Target>& targets) {
  const Analysis& main = *curves.back().analysis;
  const Units u = d.units;
  plots.push_back(frontViewPlot(d, main, "suspension positions, front view", "plot-front-view"));
  plots.push_back(obliqueViewPlot(d, main));
  for (Metric m : {Metric::Camber, Metric::Toe, Metric::RollCenterHeight, Metric::KinematicRollCenterHeight, Metric::Caster,
                   Metric::KingpinInclination, Metric::ScrubRadius, Metric::MechanicalTrail})
    plots.push_back(metricPlot(curves, Motion::Heave, m, u, targets));
  plots.push_back(corneringPlot(curves, u));
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d)) plots.push_back(metricPlot(curves, Motion::Heave, m, u, targets));
  if (d.layout.actuation.has()) {
    plots.push_back(linkagePlot(d, main));
    for (Metric m : {Metric::MotionRatio, Metric::WheelRate, Metric::RockerAngle, Metric::SpringTravel})
      if (applies(m, d)) plots.push_back(metricPlot(curves, Motion::Heave, m, u, targets));
  }
}

void steerPlots(std::vector<Plot>& plots, const Design& d, const std::vector<Curve>& curves, const std::vector<Target>& targets) {
  const Units u = d.units;
  plots.push_back(steerAnglesPlot(curves, d));
  plots.push_back(metricPlot(curves, Motion::Steer, Metric::Ackermann, u, targets));
  plots.push_back(againstSteerPlot(curves, Metric::Camber, u));
  plots.push_back(againstSteerPlot(curves, Metric::Caster, u));
  plots.push_back(topViewPlot(d, *curves.back().analysis));
}

void rollPlots(std::vector<Plot>& plots, const Design& d, const std::vector<Curve>& curves, const std::vector<Target>& targets) {
  const Units u = d.units;
  const std::string against = " against " + std::string(info(Motion::Roll).label);
  Plot camber = metricsPlot(curves, Motion::Roll, {Metric::CamberGroundLeft, Metric::CamberGroundRight}, u, "plot-roll-camber-ground",
                            "camber to the ground" + against,
                            axisLabel("camber to the ground", unitName(info(Metric::CamberGroundLeft).quantity, u)));
  addTargets(camber, curves, Motion::Roll, Metric::CamberGroundLeft, targets);
  plots.push_back(camber);
  Plot toe = metricsPlot(curves, Motion::Roll, {Metric::ToeLeft, Metric::ToeRight}, u, "plot-roll-toe",
                         std::string(info(Metric::Toe).label) + against + " (roll steer)",
                         axisLabel(std::string(info(Metric::Toe).label), unitName(info(Metric::ToeLeft).quantity, u)));
  addTargets(toe, curves, Motion::Roll, Metric::ToeLeft, targets);
  plots.push_back(toe);
  plots.push_back(rollCentrePathPlot(curves, u));
  plots.push_back(rolledAxlePlot(d, *curves.back().analysis));
  if (applies(Metric::BarTwist, d)) plots.push_back(metricPlot(curves, Motion::Roll, Metric::BarTwist, u, targets));
}

// The motions with plots of their own; any other gets one plot per metric it has.
const std::pair<Motion, MotionPlots> kMotionPlots[] = {
    {Motion::Heave, heavePlots},
    {Motion::Steer, steerPlots},
    {Motion::Roll, rollPlots},
};

void everyMetricPlot(Motion motion, std::vector<Plot>& plots, const Design& d, const std::vector<Curve>& curves,
                     const std::vector<Target>& targets) {
  for (const MetricInfo& m : kMetricInfo)
    if (applies(m.metric, motion, d)) plots.push_back(metricPlot(curves, motion, m.metric, d.units, targets));
}

}  // namespace

std::vector<Plot> designPlots(const Design& d, const std::vector<Curve>& curves, const std::vector<Target>& targets) {
  std::vector<Plot> plots;
  for (const MotionResult& r : curves.back().analysis->motions) {
    MotionPlots own = nullptr;
    for (const auto& [motion, f] : kMotionPlots)
      if (motion == r.motion()) own = f;
    if (own) own(plots, d, curves, targets);
    else everyMetricPlot(r.motion(), plots, d, curves, targets);
  }
  return plots;
}

}  // namespace slasim::report
