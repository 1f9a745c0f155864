// The plots a designer looks at (the seed's Figures 4-16, and those of the axle: steer, roll,
// the spring linkage), built from analyses.
#pragma once

#include <string>
#include <vector>

#include "slasim/report/svg_plot.hpp"
#include "slasim/analysis.hpp"
#include "slasim/targets.hpp"

namespace slasim::report {

// One analysed design to draw; several are overlaid (start and result of an optimisation, or a
// reference and an edited design).
struct Curve {
  std::string label;
  const Analysis* analysis;
  std::string color;
  bool dashed = false;
};

// `metric` against the variable of `motion`, for each curve. `targets` on that motion and metric
// add their bands (value +- tolerance, min/max, static +- max for max_abs_change) and gain lines.
Plot metricPlot(const std::vector<Curve>& curves, Motion motion, Metric metric, Units units, const std::vector<Target>& targets = {});

// Several metrics of one motion on one pair of axes (steer of both wheels, say), each curve's
// metrics in a colour of their own.
Plot metricsPlot(const std::vector<Curve>& curves, Motion motion, const std::vector<Metric>& metrics, Units units,
                 const std::string& id, const std::string& title, const std::string& y_label);

// Suspension positions in the front view: ride height, half and full jounce, half and full
// rebound (the seed's Figure 5), with the spring linkage where the design has one.
Plot frontViewPlot(const Design& design, const Analysis& analysis, const std::string& title, const std::string& id);

// A fixed oblique projection of the corner at full jounce over its ride-height pose (Figure 4).
Plot obliqueViewPlot(const Design& design, const Analysis& analysis);

// The cornering roll centre, lateral against height, for each curve (Figure 9).
Plot corneringPlot(const std::vector<Curve>& curves, Units units);

// Steer: both wheels' steer angles and the ideal Ackermann outer-wheel angle against rack;
// camber and caster against mean steer; the axle from above at full lock.
Plot steerAnglesPlot(const std::vector<Curve>& curves, const Design& design);
Plot againstSteerPlot(const std::vector<Curve>& curves, Metric metric, Units units);
Plot topViewPlot(const Design& design, const Analysis& analysis);

// Roll: the roll centre's path in the front view; the rolled axle at full roll over the ground.
Plot rollCentrePathPlot(const std::vector<Curve>& curves, Units units);
Plot rolledAxlePlot(const Design& design, const Analysis& analysis);

// The spring linkage in the front view at ride height and full jounce.
Plot linkagePlot(const Design& design, const Analysis& analysis);

// Every plot of the motions the last curve's analysis has, in the registry's order: heave
// (front and oblique views, camber, toe, roll centres, caster, kingpin inclination, scrub, trail,
// cornering roll centre, anti-features, the spring linkage), steer, roll; a motion without plots
// of its own gets one per metric it has.
std::vector<Plot> designPlots(const Design& design, const std::vector<Curve>& curves, const std::vector<Target>& targets = {});

// The band a target asks its statistic to lie in, over the whole x range: value ± tolerance, or
// [min, max] with a NaN for the edge it lacks.
Band targetBand(const Target& target, const std::string& label);

// "wheel travel [in]", "camber [deg]".
std::string axisLabel(const std::string& what, const std::string& unit);

}  // namespace slasim::report
