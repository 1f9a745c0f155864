#include "cli/motion_limits.hpp"

#include "cli/summary_printer.hpp"
#include "io/input_error.hpp"

namespace slasim::cli {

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

std::optional<MotionLimit> firstMotionLimit(const Design& design, const Analysis& a, const std::string& heave_range) {
  if (!a.heave.complete())
    return MotionLimit{blamedField(a.heave.sweep, design, heave_range), describeSweepLimits(a.heave.sweep, design.units)};
  if (a.roll && !a.roll->complete())
    return MotionLimit{blamedField(a.roll->sweep, design, "analysis.roll"), describeSweepLimits(a.roll->sweep, design.units)};
  if (a.steer && !a.steer->complete())
    return MotionLimit{blamedField(a.steer->sweep, design, "steering.rack_travel"), describeSweepLimits(a.steer->sweep, design.units)};
  return std::nullopt;
}

void requireWholeMotions(const std::string& file, const Design& design, const Analysis& analysis, const std::string& heave_range) {
  if (const auto limit = firstMotionLimit(design, analysis, heave_range)) throw io::InputError(file, limit->field, limit->problem);
}

}  // namespace slasim::cli
