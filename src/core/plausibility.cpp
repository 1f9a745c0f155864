#include "slasim/plausibility.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "slasim/corner.hpp"

namespace slasim {

namespace {

using P = HardPoint;
using V = Vec3<double>;

std::string field(P p) { return "hardpoints." + std::string(name(p)); }

}  // namespace

std::vector<Finding> checkPlausibility(const Design& d) {
  std::vector<Finding> out;
  const HardPoints<double>& h = d.hardpoints;
  const std::string unit(name(d.units));
  const double inch = d.units == Units::Inch ? 1.0 : 25.4;  // one inch in the design's unit
  auto error = [&](std::string f, std::string m) { out.push_back({true, std::move(f), std::move(m)}); };
  auto warn = [&](std::string f, std::string m) { out.push_back({false, std::move(f), std::move(m)}); };

  // Impossible layouts. (Points are those of the left corner: +x is outboard.) The steering
  // axis runs from lower_outer up to the upper ball joint, or a strut's top mount.
  const bool strut = d.layout.suspension == Suspension::MacPherson;
  const P top = strut ? P::StrutTop : P::UpperOuter;
  const V& upper = h[top];
  const V& lower = h[P::LowerOuter];
  // (A strut's top mount below the ball joint is refused by the geometry check, design_check.cpp.)
  if (!strut && upper.y <= lower.y)
    error(field(top), fmt::format("lies {:g} {} below lower_outer: the upper and lower outer joints look swapped",
                                  lower.y - upper.y, unit));
  // strut_lower is on the knuckle, between the ball joint and the top mount (the damper body's
  // lower mount): below the ball joint or above the top mount it is not on this strut.
  const V& strut_lower = h[P::StrutLower];
  if (strut && upper.y > lower.y && (strut_lower.y <= lower.y || strut_lower.y >= upper.y))
    error(field(P::StrutLower), fmt::format("lies {} (height {:g} {}): a point of the strut fixed to the knuckle lies between "
                                            "lower_outer ({:g}) and strut_top ({:g})",
                                            strut_lower.y <= lower.y ? "at or below lower_outer" : "at or above strut_top",
                                            strut_lower.y, unit, lower.y, upper.y));
  for (P inner : {P::UpperFrontInner, P::UpperRearInner, P::LowerFrontInner, P::LowerRearInner}) {
    const bool is_upper = inner == P::UpperFrontInner || inner == P::UpperRearInner;
    if (strut && is_upper) continue;
    const V& outer = is_upper ? upper : lower;
    if (h[inner].x >= outer.x)
      error(field(inner), fmt::format("lies {:g} {} outboard of {}: an arm's inner pivots must be inboard of its ball joint "
                                      "(are the points of the {} arm swapped?)",
                                      h[inner].x - outer.x, unit, is_upper ? "upper_outer" : "lower_outer", is_upper ? "upper" : "lower"));
  }
  if (h[P::TieRodOuter].x <= h[P::TieRodInner].x)
    error(field(P::TieRodOuter), fmt::format("lies {:g} {} inboard of tie_rod_inner: the tie rod's points look swapped",
                                             h[P::TieRodInner].x - h[P::TieRodOuter].x, unit));
  // The wheel centre outboard of the steering axis (at its height). Inboard is unusual, not
  // impossible (a hub motor or a wide kingpin can put it there): the metrics hold either way,
  // the spindle length is then negative.
  const V axis = upper - lower;
  const double axis_x = lower.x + axis.x * ((h[P::WheelCenter].y - lower.y) / axis.y);
  if (axis.y > 0.0 && h[P::WheelCenter].x < axis_x)
    warn(field(P::WheelCenter), fmt::format("lies {:g} {} inboard of the steering axis (a negative spindle length): unusual, "
                                            "as with a hub motor or a wide kingpin; are the wheel centre and the ball joints right?",
                                            axis_x - h[P::WheelCenter].x, unit));
  const Corner<double> corner = makeCorner(h, CornerLayout{d.layout.wheel, {}, d.layout.suspension});
  if (corner.ride_contact.x <= 0.0)
    error(field(P::ContactPatch), fmt::format("lies at or across the vehicle's centreline (lateral {:g} {}): the wheel's lowest "
                                              "point must be on its own side", corner.ride_contact.x, unit));

  // Sizes for the units: a wheel given in millimetres in a file without "units" is a wheel
  // 25 times too large.
  const double radius = corner.tyre_radius;
  if (radius < 6.0 * inch || radius > 20.0 * inch) {
    std::string hint;
    if (d.units == Units::Inch && radius > 150.0 && radius < 520.0)
      hint = "; it looks like millimetres: lengths are in inches unless the file says \"units\": \"mm\"";
    if (d.units == Units::Millimetre && radius > 6.0 && radius < 20.0) hint = "; it looks like inches: set \"units\": \"in\"";
    warn(field(P::WheelCenter), fmt::format("gives a tyre of {:g} {} loaded radius, outside the {:g}-{:g} {} of car wheels{}", radius,
                                            unit, 6.0 * inch, 20.0 * inch, unit, hint));
  }
  struct Link { P a, b; const char* what; };
  const std::vector<Link> links =
      strut ? std::vector<Link>{{P::LowerFrontInner, P::LowerOuter, "the lower arm"}, {P::TieRodInner, P::TieRodOuter, "the tie rod"},
                                {P::LowerOuter, P::StrutTop, "the steering axis (lower_outer to strut_top)"}}
            : std::vector<Link>{{P::UpperFrontInner, P::UpperOuter, "the upper arm"}, {P::LowerFrontInner, P::LowerOuter, "the lower arm"},
                                {P::TieRodInner, P::TieRodOuter, "the tie rod"}, {P::LowerOuter, P::UpperOuter, "the kingpin"}};
  for (const Link& l : links) {
    const double length = norm(h[l.b] - h[l.a]);
    if (length < 2.0 * inch || length > 40.0 * inch)
      warn(field(l.b), fmt::format("makes {} {:g} {} long, outside the {:g}-{:g} {} of car suspensions", l.what, length, unit, 2.0 * inch,
                                   40.0 * inch, unit));
  }
  // A sweep needs a travel it can divide into steps: far below any real one is a typo (and
  // near the smallest double, the steps' positions would underflow).
  const double least_travel = 0.01 * inch;
  if (!(d.analysis.travel >= least_travel))
    error("analysis.travel", fmt::format("{:g} {} of total travel is too small to sweep: the plausible range is {:g} {} up to the "
                                         "tyre's {:g} {} loaded radius", d.analysis.travel, unit, least_travel, unit, radius, unit));
  else if (d.analysis.travel > radius)
    warn("analysis.travel", fmt::format("{:g} {} of total travel is more than the tyre's {:g} {} radius: travel is the whole range, "
                                        "rebound to jounce (not each way)", d.analysis.travel, unit, radius, unit));
  if (d.analysis.roll > 10.0)
    warn("analysis.roll", fmt::format("{:g} deg of roll is far beyond what cars roll (1-4 deg); the roll sweep runs to +-{:g} deg",
                                      d.analysis.roll, d.analysis.roll));
  const double bias = d.vehicle.brake_bias_front;
  if (bias > 0.0 && bias <= 1.0)
    warn("vehicle.brake_bias_front", fmt::format("{:g} looks like a fraction: it is a percentage ({:g} for {:g} %)", bias, bias * 100.0,
                                                 bias * 100.0));
  if (d.vehicle.wheelbase < 30.0 * inch || d.vehicle.wheelbase > 200.0 * inch)
    warn("vehicle.wheelbase", fmt::format("{:g} {} is outside the {:g}-{:g} {} of cars", d.vehicle.wheelbase, unit, 30.0 * inch,
                                          200.0 * inch, unit));
  if (d.vehicle.cg_height < 3.0 * inch || d.vehicle.cg_height > 40.0 * inch)
    warn("vehicle.cg_height", fmt::format("{:g} {} is outside the {:g}-{:g} {} of cars", d.vehicle.cg_height, unit, 3.0 * inch,
                                          40.0 * inch, unit));
  if (d.vehicle.rim_radius && *d.vehicle.rim_radius >= radius)
    error("vehicle.rim_radius", fmt::format("{:g} {} is not less than the tyre's {:g} {} loaded radius: the rim's inner radius must "
                                            "fit inside the tyre", *d.vehicle.rim_radius, unit, radius, unit));
  if (d.steering && d.steering->rack_travel > 12.0 * inch)
    warn("steering.rack_travel", fmt::format("{:g} {} of total rack travel is more than racks have (2-8 in)", d.steering->rack_travel, unit));
  return out;
}

}  // namespace slasim
