#include "slasim/io/motion_limits.hpp"

#include <vector>

#include <fmt/format.h>

#include "slasim/io/input_error.hpp"

namespace slasim::io {

namespace {

// The field to blame for a sweep that binds: the spring linkage's part when it is the one that
// binds, else the range asked for.
std::string blamedField(const Sweep& sweep, const Design& design, const std::string& range) {
  for (const auto* limit : {&sweep.low_limit, &sweep.high_limit}) {
    if (!*limit) continue;
    switch ((*limit)->reach) {
      case Reach::RodCannotReach: return "actuation.rod.inner";
      case Reach::DropLinkCannotReach: return "actuation.anti_roll_bar.arm_end";
      case Reach::SpringOverCentre:
        return design.layout.actuation.kind == ActuationKind::Rocker ? "actuation.spring.rocker" : "actuation.spring.outer";
      default: break;
    }
  }
  return range;
}

}  // namespace

std::string describeReach(Reach r) {
  switch (r) {
    case Reach::UpperArmCannotReach: return "the upper arm cannot reach the knuckle";
    case Reach::TieRodCannotReach: return "the tie rod cannot reach the steering arm, or the arm goes over centre";
    case Reach::RodCannotReach: return "actuation.rod cannot reach the rocker: it goes over centre";
    case Reach::DropLinkCannotReach: return "the anti-roll bar's drop link cannot reach the bar arm: it goes over centre";
    case Reach::StrutCannotReach: return "the strut cannot reach the top mount";
    case Reach::TravelReverses: return "the wheel moves no further that way: its travel reverses";
    case Reach::SpringOverCentre: return "the spring goes over centre: its motion ratio passes through zero";
    case Reach::Ok: break;
  }
  return "";
}


std::string describeTravel(double travel, Units units) { return describePosition(Motion::Heave, travel, units); }

std::string describeSweepLimits(const Sweep& sweep, Units units) {
  std::string out;
  for (const auto* limit : {&sweep.low_limit, &sweep.high_limit}) {
    if (!*limit) continue;
    const SweepLimit& l = **limit;
    if (!out.empty()) out += "; ";
    const std::string side = !info(sweep.motion).both_wheels ? "the linkage" : l.right ? "the right corner" : "the left corner";
    if (l.requested == 0.0) {
      out += fmt::format("{} cannot be assembled at {} ({})", side, describePosition(sweep.motion, 0.0, units), describeReach(l.reach));
      continue;
    }
    out += fmt::format("cannot reach {}: {} binds at {} ({})", describePosition(sweep.motion, l.requested, units), side,
                       describePosition(sweep.motion, l.reached, units), describeReach(l.reach));
  }
  return out;
}

std::optional<MotionLimit> firstMotionLimit(const Design& design, const Analysis& a, const std::string& heave_range) {
  // Heave first; then roll before steer, the order this has always named them in; then any other.
  std::vector<const MotionResult*> order = {&a.heave(), a.result(Motion::Roll)};
  for (const MotionResult& r : a.motions)
    if (r.motion() != Motion::Heave && r.motion() != Motion::Roll) order.push_back(&r);
  for (const MotionResult* r : order) {
    if (!r || r->complete()) continue;
    const std::string range = r->motion() == Motion::Heave ? heave_range : std::string(info(r->motion()).range_field);
    return MotionLimit{blamedField(r->sweep, design, range), describeSweepLimits(r->sweep, design.units)};
  }
  return std::nullopt;
}

void requireWholeMotions(const std::string& file, const Design& design, const Analysis& analysis, const std::string& heave_range) {
  if (const auto limit = firstMotionLimit(design, analysis, heave_range)) throw io::InputError(file, limit->field, limit->problem);
}

void requireWholeBodyMotions(const VehicleDesign& v, const VehicleAnalysis& a) {
  for (Axle axle : {Axle::Front, Axle::Rear}) {
    const AxleSource& source = v.source(axle);
    const Design& d = v.axle(axle);
    const Analysis& analysis = axle == Axle::Front ? a.front : a.rear;
    if (const std::optional<MotionLimit> limit = firstMotionLimit(d, analysis, "analysis.travel"))
      throw InputError(source.file, source.prefix + limit->field, limit->problem);
  }
  if (a.problem)
    throw InputError(v.source(a.problem->axle).file, v.source(a.problem->axle).prefix + "actuation",
                     fmt::format("the {} axle has no {}: the car's rates need it", name(a.problem->axle), a.problem->what));
  std::vector<const BodyMotionResult*> motions;
  for (const BodyMotionResult& r : a.body) motions.push_back(&r);
  for (const BodyMotionResult& r : a.motions) motions.push_back(&r);
  for (const BodyMotionResult* r : motions) {
    if (r->complete()) continue;
    const BodyLimit& l = *r->limit;
    const std::string field = r->kind == BodyMotionKind::Schedule ? "analysis.motions." + r->name : "analysis." + r->name;
    throw InputError(v.vehicle_file, field,
                     fmt::format("the {} wheel cannot reach the ground at heave {:g} {}, pitch {:g} deg, roll {:g} deg, rack {:g} {}: {}",
                                 name(l.wheel), l.step.heave, name(v.units), l.step.pitch, l.step.roll, l.step.rack, name(v.units),
                                 describeReach(l.reach)));
  }
}

}  // namespace slasim::io
