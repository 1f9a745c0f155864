#include "slasim/report/svg_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

namespace slasim::report {

namespace {

constexpr double kMarginLeft = 64, kMarginRight = 16, kMarginTop = 34, kMarginBottom = 46;

// Shortest decimal of a tick value (no "0.30000000000000004").
// A title's font size: 14 px, smaller where the text would run past the figure's edges.
// DejaVu Sans Bold averages about 0.64 em per character; UTF-8 continuation bytes are not
// characters.
double titleFontSize(const std::string& title, double width) {
  std::size_t chars = 0;
  for (unsigned char ch : title) chars += (ch & 0xC0) != 0x80;
  const double fits = (width - 16.0) / (0.64 * std::max<std::size_t>(chars, 1));
  return std::clamp(fits, 9.0, 14.0);
}

std::string tickLabel(double v, double step) {
  // As many decimals as the step needs to be exact (2.5 needs one, 0.025 three).
  int decimals = 0;
  for (double scaled = step; decimals < 12 && std::abs(scaled - std::round(scaled)) > 1e-6 * scaled; scaled *= 10.0) ++decimals;
  if (std::abs(v) < 0.5 * step) v = 0.0;
  return fmt::format("{:.{}f}", v, decimals);
}

void expand(double& lo, double& hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = std::max(1e-3, 0.05 * std::abs(lo));
    lo -= pad;
    hi += pad;
  }
}

// Whether a value can be placed on an axis: finite, and small enough that the padded range of
// any two such values stays finite. A point beyond is not drawn (as a NaN is); a band's edge
// beyond runs to the plot's edge.
bool plottable(double v) { return std::abs(v) <= 1e300; }

void append(fmt::memory_buffer& buffer, std::string_view text) { buffer.append(text.data(), text.data() + text.size()); }

// A pixel coordinate with two decimals, as "{:.2f}" writes it but without fmt's exact
// floating-point path: a curve's points are most of every plot's text, and a page update in
// `slasim serve` formats some 10 000 of them. Rounds half away from zero (fmt rounds the exact
// binary value; the two differ only on ties, a hundredth of a pixel).
void appendPixel(fmt::memory_buffer& buffer, double v) {
  if (!(std::abs(v) < 1e12)) {
    fmt::format_to(fmt::appender(buffer), "{:.2f}", v);
    return;
  }
  const long long hundredths = std::llround(std::abs(v) * 100.0);
  if (v < 0 && hundredths != 0) buffer.push_back('-');
  const fmt::format_int whole(hundredths / 100);
  buffer.append(whole.data(), whole.data() + whole.size());
  const int cents = static_cast<int>(hundredths % 100);
  const char digits[3] = {'.', static_cast<char>('0' + cents / 10), static_cast<char>('0' + cents % 10)};
  buffer.append(digits, digits + 3);
}

}  // namespace

std::string xmlEscape(const std::string& s) {
  // The markup characters as entities; what XML forbids (control characters but tab, newline and
  // carriage return) and bytes that are not UTF-8 as U+FFFD, so that any input name gives a
  // well-formed document.
  static const std::string kReplacement = "\xEF\xBF\xBD";
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f ? kReplacement : std::string(1, char(c));
      }
      ++i;
      continue;
    }
    // A multi-byte sequence: its length from the lead byte, continuation bytes 10xxxxxx, and the
    // code point neither overlong, a surrogate, nor beyond U+10FFFF.
    const int length = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c <= 0xDF ? 2 : 0;
    bool ok = length > 0 && i + length <= s.size();
    std::uint32_t cp = ok ? (c & (0xFF >> (length + 1))) : 0;
    for (int k = 1; ok && k < length; ++k) {
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      ok = (cc & 0xC0) == 0x80;
      cp = (cp << 6) | (cc & 0x3F);
    }
    if (ok) ok = !(length == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) && !(length == 4 && (cp < 0x10000 || cp > 0x10FFFF)) &&
                 cp != 0xFFFE && cp != 0xFFFF;
    if (ok) {
      out.append(s, i, length);
      i += length;
    } else {
      out += kReplacement;
      ++i;
    }
  }
  return out;
}

const std::string& paletteColor(std::size_t i) {
  static const std::array<std::string, 8> kColors = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                     "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  return kColors[i % kColors.size()];
}

// The tick step for about `target` ticks over [lo, hi]: 1, 2, 2.5 or 5 times a power of ten.
double niceStep(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  const double step = niceStep(lo, hi, target);
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(t);
  return ticks;
}

Axes axesOf(const Plot& plot) {
  Axes a;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const Series& s : plot.series)
    for (const auto& [x, y] : s.points) {
      if (!plottable(x) || !plottable(y)) continue;
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
  // A band widens the range to its edges; a one-sided band (a min- or max-only target, its
  // other edge NaN) only to the edge it has.
  for (const Band& b : plot.bands)
    for (double edge : {b.lo, b.hi})
      if (plottable(edge)) {
        y_lo = std::min(y_lo, edge);
        y_hi = std::max(y_hi, edge);
      }
  expand(x_lo, x_hi);
  expand(y_lo, y_hi);
  a.left = kMarginLeft;
  a.top = kMarginTop;
  a.width = plot.width - kMarginLeft - kMarginRight;
  a.height = plot.height - kMarginTop - kMarginBottom;
  // 5 % padding so that curves do not sit on the frame.
  const double px = 0.05 * (x_hi - x_lo), py = 0.08 * (y_hi - y_lo);
  a.x_min = x_lo - px;
  a.x_max = x_hi + px;
  a.y_min = y_lo - py;
  a.y_max = y_hi + py;
  if (!plot.equal_aspect) {
    // Each end moved out to a quarter of the tick step, so that a curve moved a little (an edit
    // in `slasim serve`) leaves the axes, ticks and grid as they were: only the moved curve's
    // line of the SVG changes, and the page's update is that line. Padding grows by at most a
    // quarter step (about 5 % of the range).
    const auto snap = [](double& lo, double& hi, int ticks) {
      const double quarter = 0.25 * niceStep(lo, hi, ticks);
      const double snapped_lo = std::floor(lo / quarter) * quarter, snapped_hi = std::ceil(hi / quarter) * quarter;
      if (std::isfinite(snapped_lo) && std::isfinite(snapped_hi) && snapped_hi > snapped_lo) {
        lo = snapped_lo;
        hi = snapped_hi;
      }
    };
    snap(a.x_min, a.x_max, 6);
    snap(a.y_min, a.y_max, 6);
  } else {
    const double per_px = std::max((a.x_max - a.x_min) / a.width, (a.y_max - a.y_min) / a.height);
    const double cx = 0.5 * (a.x_min + a.x_max), cy = 0.5 * (a.y_min + a.y_max);
    a.x_min = cx - 0.5 * per_px * a.width;
    a.x_max = cx + 0.5 * per_px * a.width;
    a.y_min = cy - 0.5 * per_px * a.height;
    a.y_max = cy + 0.5 * per_px * a.height;
  }
  return a;
}

std::string renderSvg(const Plot& plot) {
  const Axes a = axesOf(plot);
  // The legend goes below the plot, outside the data: series with a name, then bands, in rows
  // as wide as the plot allows.
  std::vector<std::pair<std::string, std::string>> entries;
  for (const Series& s : plot.series)
    if (!s.name.empty() && std::none_of(entries.begin(), entries.end(), [&](const auto& e) { return e.first == s.name; }))
      entries.emplace_back(s.name, s.color);
  for (const Band& b : plot.bands)
    if (!b.label.empty()) entries.emplace_back(b.label, b.color);
  struct Placed { double x; int row; };
  std::vector<Placed> placed;
  int rows = 0;
  {
    double x = a.left;
    for (const auto& e : entries) {
      const double w = 26 + 6.0 * e.first.size() + 12;
      if (x > a.left && x + w > plot.width - 4) {
        x = a.left;
        ++rows;
      }
      placed.push_back({x, rows});
      x += w;
    }
    if (!entries.empty()) ++rows;
  }
  const int height = plot.height + (rows > 0 ? 6 + 15 * rows : 0);
  // One growing buffer, formatted into in place: a page update draws some 20 plots of 6 kB
  // each, and a temporary string per element was most of that time.
  fmt::memory_buffer buffer;
  buffer.reserve(8192);
  fmt::appender out(buffer);
  fmt::format_to(out, 
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" id=\"{}\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "data-x-min=\"{}\" data-x-max=\"{}\" data-y-min=\"{}\" data-y-max=\"{}\" data-left=\"{}\" data-top=\"{}\" "
      "data-width=\"{}\" data-height=\"{}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" role=\"img\" aria-label=\"{}\">\n",
      xmlEscape(plot.id), plot.width, height, plot.width, height, a.x_min, a.x_max, a.y_min, a.y_max, a.left, a.top,
      a.width, a.height, xmlEscape(plot.title));
  fmt::format_to(out, "<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", plot.width, height);
  fmt::format_to(out, "<text class=\"title\" x=\"{}\" y=\"20\" text-anchor=\"middle\" font-size=\"{:.1f}\" font-weight=\"bold\">{}</text>\n",
                     plot.width / 2, titleFontSize(plot.title, plot.width), xmlEscape(plot.title));
  fmt::format_to(out, "<clipPath id=\"{}-clip\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/></clipPath>\n",
                     xmlEscape(plot.id), a.left, a.top, a.width, a.height);

  // Grid and ticks.
  const std::vector<double> xt = niceTicks(a.x_min, a.x_max, plot.equal_aspect ? 8 : 6);
  const std::vector<double> yt = niceTicks(a.y_min, a.y_max, 6);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  append(buffer, "<g class=\"grid\" stroke=\"#e0e0e0\" stroke-width=\"1\">\n");
  for (double t : xt) fmt::format_to(out, "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/>\n", a.px(t), a.top, a.top + a.height);
  for (double t : yt) fmt::format_to(out, "<line x1=\"{1:.2f}\" y1=\"{0:.2f}\" x2=\"{2:.2f}\" y2=\"{0:.2f}\"/>\n", a.py(t), a.left, a.left + a.width);
  append(buffer, "</g>\n<g class=\"ticks\" font-size=\"11\" fill=\"#333333\">\n");
  for (double t : xt)
    fmt::format_to(out, "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n", a.px(t), a.top + a.height + 15, tickLabel(t, xstep));
  for (double t : yt)
    fmt::format_to(out, "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", a.left - 6, a.py(t) + 4, tickLabel(t, ystep));
  append(buffer, "</g>\n");

  // Bands, ride-height marker, series (clipped to the plot area).
  fmt::format_to(out, "<g clip-path=\"url(#{}-clip)\">\n", xmlEscape(plot.id));
  for (const Band& b : plot.bands) {
    // A missing edge runs to the plot's edge; the rectangle is kept within the plot area (the
    // clip path hides the rest) so that its coordinates stay small.
    const double bottom = a.top + a.height, right = a.left + a.width;
    const double top = plottable(b.hi) ? std::clamp(a.py(b.hi), a.top, bottom) : a.top;
    const double low = plottable(b.lo) ? std::clamp(a.py(b.lo), a.top, bottom) : bottom;
    const double from = plottable(b.x_from) ? std::clamp(a.px(b.x_from), a.left, right) : a.left;
    const double to = plottable(b.x_to) ? std::clamp(a.px(b.x_to), a.left, right) : right;
    fmt::format_to(out, "<rect class=\"band\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\" "
                       "fill-opacity=\"0.18\" stroke=\"{}\" stroke-opacity=\"0.5\" stroke-dasharray=\"4 3\"/>\n",
                       std::min(from, to), std::min(top, low), std::max(1.0, std::abs(to - from)), std::max(1.0, low - top), b.color, b.color);
  }
  if (plot.marker_x)
    fmt::format_to(out, "<line class=\"ride-height\" x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#555555\" "
                       "stroke-width=\"1\" stroke-dasharray=\"2 3\"/>\n",
                       a.px(*plot.marker_x), a.top, a.top + a.height);
  for (const Series& s : plot.series) {
    fmt::format_to(out, "<path class=\"series\" data-series=\"{}\" d=\"", xmlEscape(s.name));
    bool pen_down = false;
    for (const auto& [x, y] : s.points) {
      if (!plottable(x) || !plottable(y)) {
        pen_down = false;
        continue;
      }
      buffer.push_back(pen_down ? 'L' : 'M');
      appendPixel(buffer, a.px(x));
      buffer.push_back(' ');
      appendPixel(buffer, a.py(y));
      buffer.push_back(' ');
      pen_down = true;
    }
    fmt::format_to(out, "\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{} stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n",
                   s.color, s.width, s.dashed ? " stroke-dasharray=\"6 4\"" : "");
    if (s.markers)
      for (const auto& [x, y] : s.points)
        if (plottable(x) && plottable(y)) {
          append(buffer, "<circle cx=\"");
          appendPixel(buffer, a.px(x));
          append(buffer, "\" cy=\"");
          appendPixel(buffer, a.py(y));
          fmt::format_to(out, "\" r=\"2.5\" fill=\"{}\"/>\n", s.color);
        }
  }
  append(buffer, "</g>\n");
  if (plot.marker_x)
    fmt::format_to(out, "<text class=\"marker-label\" x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\" fill=\"#555555\">{}</text>\n",
                       a.px(*plot.marker_x) + 3, a.top + 11, xmlEscape(plot.marker_label));

  // Frame and axis labels (with units).
  fmt::format_to(out, "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"#333333\"/>\n", a.left,
                     a.top, a.width, a.height);
  fmt::format_to(out, "<text class=\"axis-label x-label\" x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\" font-size=\"12\">{}</text>\n",
                     a.left + a.width / 2, plot.height - 8, xmlEscape(plot.x_label));
  fmt::format_to(out, "<text class=\"axis-label y-label\" x=\"14\" y=\"{0:.2f}\" text-anchor=\"middle\" font-size=\"12\" "
                     "transform=\"rotate(-90 14 {0:.2f})\">{1}</text>\n",
                     a.top + a.height / 2, xmlEscape(plot.y_label));

  if (!entries.empty()) {
    const double top = plot.height + 2;
    append(buffer, "<g class=\"legend\" font-size=\"11\">\n");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double x = placed[i].x, y = top + 12 + 15 * placed[i].row;
      fmt::format_to(out, "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" stroke-width=\"3\"/>"
                         "<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n",
                         x, y - 4, x + 18, y - 4, entries[i].second, x + 22, y, xmlEscape(entries[i].first));
    }
    append(buffer, "</g>\n");
  }
  append(buffer, "</svg>\n");
  return fmt::to_string(buffer);
}

std::string renderSvg(const BarChart& c) {
  const double label_width = 170, right = 60, top = c.subtitle.empty() ? 48 : 62, bar = 16, gap = 4;
  const double plot_width = c.width - label_width - right;
  const int height = static_cast<int>(top + c.values.size() * (bar + gap) + 46);
  double lo = 0.0, hi = 0.0;
  for (double v : c.values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (hi - lo <= 0.0) hi = lo + 1.0;
  const std::vector<double> ticks = niceTicks(lo, hi, 5);
  lo = std::min(lo, ticks.front());
  hi = std::max(hi, ticks.back());
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  auto px = [&](double v) { return label_width + (v - lo) / (hi - lo) * plot_width; };
  const double bottom = top + c.values.size() * (bar + gap);
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot bar-chart\" id=\"{}\" width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" role=\"img\" aria-label=\"{}\">\n<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
      xmlEscape(c.id), c.width, height, c.width, height, xmlEscape(c.title), c.width, height);
  svg += fmt::format("<text class=\"title\" x=\"{}\" y=\"20\" text-anchor=\"middle\" font-size=\"{:.1f}\" font-weight=\"bold\">{}</text>\n",
                     c.width / 2, titleFontSize(c.title, c.width), xmlEscape(c.title));
  if (!c.subtitle.empty())
    svg += fmt::format("<text class=\"subtitle\" x=\"{}\" y=\"36\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555555\">{}</text>\n",
                       c.width / 2, xmlEscape(c.subtitle));
  svg += "<g class=\"grid\" stroke=\"#e0e0e0\">\n";
  for (double t : ticks) svg += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/>\n", px(t), top - 4, bottom);
  svg += "</g>\n<g class=\"ticks\" font-size=\"11\" fill=\"#333333\">\n";
  for (double t : ticks)
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n", px(t), bottom + 14, tickLabel(t, step));
  svg += "</g>\n";
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    const double y = top + i * (bar + gap);
    const double x0 = px(std::min(0.0, c.values[i])), x1 = px(std::max(0.0, c.values[i]));
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" font-size=\"11\">{}</text>\n", label_width - 6,
                       y + bar - 4, xmlEscape(c.labels[i]));
    svg += fmt::format("<rect class=\"bar\" data-value=\"{}\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n",
                       c.values[i], x0, y, std::max(0.5, x1 - x0), bar, c.values[i] >= 0 ? "#1f77b4" : "#d62728");
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\" fill=\"#333333\">{:+.4g}</text>\n", x1 + 3, y + bar - 4,
                       c.values[i]);
  }
  svg += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#333333\"/>\n", px(0.0), top - 4, bottom);
  svg += fmt::format("<text class=\"axis-label x-label\" x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\" font-size=\"12\">{}</text>\n",
                     label_width + plot_width / 2, height - 8, xmlEscape(c.value_label));

  // The category axis' label heads the label column (rotated, it would not fit a short chart).
  svg += fmt::format("<text class=\"axis-label y-label\" x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" font-size=\"12\">{}</text>\n",
                     label_width - 6, top - 10, xmlEscape(c.category_label));
  svg += "</svg>\n";
  return svg;
}

}  // namespace slasim::report
