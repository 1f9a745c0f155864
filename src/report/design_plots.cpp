#include "report/design_plots.hpp"

#include <cmath>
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

std::string positionLabel(double travel, Units u) {
  if (std::abs(travel) < 1e-12) return "ride height";
  return fmt::format("{:+.2f} {} {}", travel, name(u), travel > 0 ? "jounce" : "rebound");
}

// Names of the lateral and vertical axes in the design file's frame.
std::pair<std::string, std::string> viewAxes(Frame f) {
  if (f == Frame::Slasim) return {"x, lateral (left)", "y, vertical"};
  return {"y, lateral (left)", "z, vertical"};
}

void line(Series& s, const V& a, const V& b, int u, int v) {
  s.points.emplace_back(a[u], a[v]);
  s.points.emplace_back(b[u], b[v]);
  s.points.emplace_back(kNaN, kNaN);
}

}  // namespace

std::string axisLabel(const std::string& what, const std::string& unit) { return what + " [" + unit + "]"; }

Plot metricPlot(const std::vector<Curve>& curves, Metric metric, Units units, const std::vector<Target>& targets) {
  const MetricInfo& mi = info(metric);
  Plot p;
  p.id = "plot-" + std::string(mi.name);
  p.title = std::string(metric == Metric::Toe ? "toe (bump steer)" : mi.label) + " against wheel travel";
  p.x_label = axisLabel("wheel travel, + jounce", std::string(name(units)));
  p.y_label = axisLabel(std::string(mi.label), unitName(mi.quantity, units));
  p.marker_x = 0.0;
  for (const Curve& c : curves) {
    Series s;
    s.name = c.label;
    s.color = c.color;
    s.dashed = c.dashed;
    for (const SweepPosition& pos : c.analysis->heave.sweep.positions)
      s.points.emplace_back(pos.at, pos.metrics.has(metric) ? pos.metrics[metric] : kNaN);
    p.series.push_back(s);
  }
  // Target bands, and gain targets as lines through the last curve's ride-height value.
  const Analysis* last = curves.empty() ? nullptr : curves.back().analysis;
  for (const Target& t : targets) {
    if (t.metric != metric) continue;
    const std::string label = "target " + t.label() + " " + t.desired();
    if (t.statistic == Statistic::Static || t.statistic == Statistic::Min || t.statistic == Statistic::Max) {
      const double lo = t.value ? *t.value - t.tolerance : t.min.value_or(kNaN);
      const double hi = t.value ? *t.value + t.tolerance : t.max.value_or(kNaN);
      if (std::isfinite(lo) && std::isfinite(hi)) p.bands.push_back({lo, hi, label, "#2ca02c"});
    } else if (t.statistic == Statistic::MaxAbsChange && last && last->ride().has(metric)) {
      const double ride = last->ride()[metric];
      const double m = t.value ? *t.value + t.tolerance : t.max.value_or(kNaN);
      if (std::isfinite(m)) p.bands.push_back({ride - m, ride + m, label, "#2ca02c"});
    } else if ((t.statistic == Statistic::Gain || t.statistic == Statistic::Slope) && last && last->ride().has(metric)) {
      const double ride = last->ride()[metric];
      const double h0 = last->heave.sweep.positions.front().at, h1 = last->heave.sweep.positions.back().at;
      std::vector<double> slopes;
      if (t.value) slopes = {*t.value - t.tolerance, *t.value + t.tolerance};
      if (t.min) slopes.push_back(*t.min);
      if (t.max) slopes.push_back(*t.max);
      Series s;
      s.name = label;
      s.color = "#2ca02c";
      s.dashed = true;
      s.width = 1.2;
      for (double k : slopes) {
        s.points.emplace_back(h0, ride + k * h0);
        s.points.emplace_back(h1, ride + k * h1);
        s.points.emplace_back(kNaN, kNaN);
      }
      p.series.push_back(s);
    }
  }
  return p;
}

Plot frontViewPlot(const Design& d, const Analysis& a, const std::string& title, const std::string& id) {
  Plot p;
  p.id = id;
  p.title = title;
  const auto [lateral, vertical] = viewAxes(d.frame);
  p.x_label = axisLabel(lateral, std::string(name(d.units)));
  p.y_label = axisLabel(vertical, std::string(name(d.units)));
  p.equal_aspect = true;
  p.height = 420;
  const HardPoints<double>& h = a.corner.design;
  const std::vector<std::size_t> rows = fivePositions(a.heave.sweep);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SweepPosition& pos = a.heave.sweep.positions[rows[k]];
    const Pose<double>& q = pos.pose();
    Series s;
    s.name = positionLabel(pos.at, d.units);
    s.color = paletteColor(k);
    s.width = k == 0 ? 2.4 : 1.4;
    s.dashed = k != 0;
    // Front view: slasim x (lateral) and y (vertical). Each arm from the midpoint of its pivots.
    line(s, (h[P::UpperFrontInner] + h[P::UpperRearInner]) * 0.5, q.upper_outer, 0, 1);
    line(s, (h[P::LowerFrontInner] + h[P::LowerRearInner]) * 0.5, q.lower_outer, 0, 1);
    line(s, q.lower_outer, q.upper_outer, 0, 1);
    line(s, h[P::TieRodInner], q.tie_rod_outer, 0, 1);
    // The wheel's vertical diameter in its centre plane, and its spin axis.
    line(s, q.contact, q.wheel_center + (q.wheel_center - q.contact), 0, 1);
    const double half_length = 0.4 * a.corner.tyre_radius;  // drawn length of the spin axis each side
    line(s, q.wheel_center - q.spin_axis * half_length, q.wheel_center + q.spin_axis * half_length, 0, 1);
    // The ground under the contact point.
    line(s, q.contact - V{half_length, 0, 0}, q.contact + V{half_length, 0, 0}, 0, 1);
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
  auto project = [&](const V& x) { return V{dot(x, right), dot(x, up), 0.0}; };
  const HardPoints<double>& h = a.corner.design;
  auto draw = [&](const Pose<double>& q, const std::string& label, const std::string& color, bool dashed) {
    Series s;
    s.name = label;
    s.color = color;
    s.dashed = dashed;
    s.width = dashed ? 1.2 : 2.0;
    auto seg = [&](const V& x, const V& y) { line(s, project(x), project(y), 0, 1); };
    seg(h[P::UpperFrontInner], q.upper_outer);
    seg(q.upper_outer, h[P::UpperRearInner]);
    seg(h[P::UpperFrontInner], h[P::UpperRearInner]);
    seg(h[P::LowerFrontInner], q.lower_outer);
    seg(q.lower_outer, h[P::LowerRearInner]);
    seg(h[P::LowerFrontInner], h[P::LowerRearInner]);
    seg(q.lower_outer, q.upper_outer);
    seg(q.upper_outer, q.tie_rod_outer);
    seg(q.tie_rod_outer, q.lower_outer);
    seg(h[P::TieRodInner], q.tie_rod_outer);
    // The wheel's centre-plane circle.
    const V a1 = normalized(q.contact - q.wheel_center);
    const V a2 = cross(q.spin_axis, a1);
    for (int i = 0; i <= 48; ++i) {
      const double t = 2.0 * M_PI * i / 48;
      const V w = project(q.wheel_center + (a1 * std::cos(t) + a2 * std::sin(t)) * a.corner.tyre_radius);
      s.points.emplace_back(w.x, w.y);
    }
    s.points.emplace_back(kNaN, kNaN);
    p.series.push_back(s);
  };
  draw(a.heave.sweep.ride().pose(), "ride height", "#9a9a9a", true);
  const SweepPosition& top = a.heave.sweep.positions.back();
  draw(top.pose(), positionLabel(top.at, d.units), "#1f77b4", false);
  return p;
}

Plot corneringPlot(const std::vector<Curve>& curves, Units units) {
  Plot p;
  p.id = "plot-cornering-roll-center";
  p.title = "roll centre in cornering (left corner in jounce, right in rebound)";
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

std::vector<Plot> designPlots(const Design& d, const std::vector<Curve>& curves, const std::vector<Target>& targets) {
  std::vector<Plot> plots;
  const Analysis& main = *curves.back().analysis;
  plots.push_back(frontViewPlot(d, main, "suspension positions, front view", "plot-front-view"));
  plots.push_back(obliqueViewPlot(d, main));
  for (Metric m : {Metric::Camber, Metric::Toe, Metric::RollCenterHeight, Metric::Caster, Metric::KingpinInclination,
                   Metric::ScrubRadius, Metric::MechanicalTrail})
    plots.push_back(metricPlot(curves, m, d.units, targets));
  plots.push_back(corneringPlot(curves, d.units));
  for (Metric m : {Metric::AntiDive, Metric::AntiLift, Metric::AntiSquat})
    if (applies(m, d)) plots.push_back(metricPlot(curves, m, d.units, targets));
  return plots;
}

}  // namespace slasim::report
