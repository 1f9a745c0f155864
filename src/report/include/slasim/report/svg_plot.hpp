// A small SVG plotting module: line plots with axes, ticks, unit-labelled axes, grid, legend,
// target bands and a ride-height marker. Output is plain SVG 1.1 (no scripts, no fonts to
// fetch), well-formed XML so that it can be inlined in XHTML.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace slasim::report {

// A polyline; a NaN point breaks it into separate pieces.
struct Series {
  std::string name;  // legend entry; empty: not in the legend
  std::vector<std::pair<double, double>> points;
  std::string color = "#1f77b4";
  bool dashed = false;
  bool markers = false;
  double width = 2.0;
};

// A horizontal band lo <= y <= hi (a target's tolerance), over x_from <= x <= x_to (a target's
// window). A NaN edge runs to the plot's edge.
struct Band {
  double lo = 0.0, hi = 0.0;
  std::string label;
  std::string color = "#2ca02c";
  double x_from = std::numeric_limits<double>::quiet_NaN();
  double x_to = std::numeric_limits<double>::quiet_NaN();
};

struct Plot {
  std::string id;
  std::string title;
  std::string x_label;  // with its unit: "wheel travel [in]"
  std::string y_label;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::optional<double> marker_x;  // a vertical line at the motion's zero, labelled
  std::string marker_label = "ride height";
  bool equal_aspect = false;       // one unit is as long in x as in y (geometry views)
  int width = 560;
  int height = 360;
};

// The data-to-pixel mapping a plot uses (also written on the <svg> as data attributes).
struct Axes {
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  double left = 0, top = 0, width = 1, height = 1;  // the plot area, pixels
  double px(double x) const { return left + (x - x_min) / (x_max - x_min) * width; }
  double py(double y) const { return top + height - (y - y_min) / (y_max - y_min) * height; }
};

Axes axesOf(const Plot& plot);

// A horizontal bar chart: one bar per label, values signed, on an axis labelled with units.
struct BarChart {
  std::string id;
  std::string title;
  std::string subtitle;  // a second, lighter line under the title (optional)
  std::string value_label;     // with its unit
  std::string category_label;  // what the bars are, with its unit or frame in brackets
  std::vector<std::string> labels;
  std::vector<double> values;
  int width = 560;
};
std::string renderSvg(const BarChart& chart);
std::string renderSvg(const Plot& plot);

// Round tick values (1, 2, 5 x 10^k) covering [lo, hi], about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target);

// Escapes text for XML content and attributes.
std::string xmlEscape(const std::string& s);

// A palette of distinguishable colours.
const std::string& paletteColor(std::size_t i);

}  // namespace slasim::report
