// The plots a designer looks at (the seed's Figures 4-16), built from analyses.
#pragma once

#include <string>
#include <vector>

#include "report/svg_plot.hpp"
#include "slasim/analysis.hpp"
#include "slasim/targets.hpp"

namespace slasim::report {

// One analysed design to draw; several are overlaid (start and result of an optimisation).
struct Curve {
  std::string label;
  const Analysis* analysis;
  std::string color;
  bool dashed = false;
};

// `metric` against wheel travel, for each curve. `targets` add their bands (value +- tolerance,
// min/max, static +- max for max_abs_change) and gain lines.
Plot metricPlot(const std::vector<Curve>& curves, Metric metric, Units units, const std::vector<Target>& targets = {});

// Suspension positions in the front view: ride height, half and full jounce, half and full
// rebound (the seed's Figure 5).
Plot frontViewPlot(const Design& design, const Analysis& analysis, const std::string& title, const std::string& id);

// A fixed oblique projection of the corner at full jounce over its ride-height pose (Figure 4).
Plot obliqueViewPlot(const Design& design, const Analysis& analysis);

// The cornering roll centre, lateral against height, for each curve (Figure 9).
Plot corneringPlot(const std::vector<Curve>& curves, Units units);

// Everything: front view, oblique view, camber, toe, caster, kingpin inclination, scrub radius,
// mechanical trail, roll-centre height, cornering roll centre, the anti-features that apply.
std::vector<Plot> designPlots(const Design& design, const std::vector<Curve>& curves, const std::vector<Target>& targets = {});

// "wheel travel [in]", "camber [deg]".
std::string axisLabel(const std::string& what, const std::string& unit);

}  // namespace slasim::report
