#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slasim/corner.hpp"
#include "slasim/design.hpp"

namespace slasim {

namespace {

using V = Vec3<double>;

double distanceToLine(const V& p, const V& a, const V& b) {
  const V d = normalized(b - a);
  const V r = p - a;
  return norm(r - d * dot(r, d));
}

double lengthScale(const HardPoints<double>& hp) {
  double scale = 1.0;
  for (const V& p : hp.points) scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return scale;
}

}  // namespace

std::optional<GeometryProblem> checkGeometry(const HardPoints<double>& hp) {
  using P = HardPoint;
  const double exact = 1e-9 * lengthScale(hp);  // what "on" means for given coordinates
  const V& contact = hp[P::ContactPatch];
  const V& wheel = hp[P::WheelCenter];
  if (std::abs(contact.y) > exact)
    return GeometryProblem{P::ContactPatch, fmt::format("is {:g} off the ground plane; it must lie on the ground "
                                                        "(the frame's origin is on the ground at ride height)", contact.y)};
  if (auto p = checkLinkage(hp)) return p;
  if (std::abs(wheel.z - contact.z) > exact)
    return GeometryProblem{P::ContactPatch, fmt::format("must lie directly below wheel_center in side view "
                                                        "(longitudinal offset {:g})", contact.z - wheel.z)};
  return std::nullopt;
}

std::optional<GeometryProblem> checkLinkage(const HardPoints<double>& hp) {
  using P = HardPoint;
  const double tiny = 1e-6 * lengthScale(hp);  // below this a length is degenerate
  auto problem = [](P p, std::string m) { return std::optional<GeometryProblem>(GeometryProblem{p, std::move(m)}); };
  auto named = [](P p) { return std::string(name(p)); };

  const V& contact = hp[P::ContactPatch];
  const V& wheel = hp[P::WheelCenter];
  if (wheel.y - contact.y <= tiny) return problem(P::WheelCenter, "must lie above contact_patch");
  struct Arm { P front, rear, outer; const char* label; };
  for (const Arm& arm : {Arm{P::UpperFrontInner, P::UpperRearInner, P::UpperOuter, "upper"},
                         Arm{P::LowerFrontInner, P::LowerRearInner, P::LowerOuter, "lower"}}) {
    if (norm(hp[arm.front] - hp[arm.rear]) < tiny)
      return problem(arm.rear, fmt::format("coincides with {}: the {} arm's pivot axis is undefined",
                                           named(arm.front), arm.label));
    if (distanceToLine(hp[arm.outer], hp[arm.front], hp[arm.rear]) < tiny)
      return problem(arm.outer, fmt::format("lies on the {} arm's pivot axis (an arm of zero length)", arm.label));
  }

  const V& lower = hp[P::LowerOuter];
  const V& upper = hp[P::UpperOuter];
  const V& tie_outer = hp[P::TieRodOuter];
  const V& tie_inner = hp[P::TieRodInner];
  if (norm(upper - lower) < tiny) return problem(P::UpperOuter, "coincides with lower_outer (a kingpin of zero length)");
  if (std::abs(upper.y - lower.y) < tiny)
    return problem(P::UpperOuter, "is level with lower_outer: the steering axis would be horizontal");
  if (norm(tie_outer - tie_inner) < tiny) return problem(P::TieRodOuter, "coincides with tie_rod_inner (a tie rod of zero length)");
  if (distanceToLine(tie_outer, lower, upper) < tiny)
    return problem(P::TieRodOuter, "lies on the steering axis (a steering arm of zero length)");
  if (distanceToLine(tie_inner, lower, upper) < tiny) return problem(P::TieRodInner, "lies on the steering axis");

  // The design position must not be a locked (singular) pose, where the branch of the
  // solution is ambiguous and the linkage cannot move.
  const Circle<double> upper_circle = rotationCircle(hp[P::UpperRearInner], hp[P::UpperFrontInner], upper);
  const V in_plane = lower - upper_circle.normal * dot(lower - upper_circle.centre, upper_circle.normal);
  if (norm(in_plane - upper_circle.centre) < tiny)
    return problem(P::LowerOuter, "lies on the upper arm's pivot axis: the upper arm is locked");
  const CircleSphereSetup<double> s = circleSphereSetup(upper_circle, lower, norm(upper - lower));
  if (s.height_sq < tiny * tiny)
    return problem(P::UpperOuter, "puts the upper arm in line with the kingpin: the linkage is locked at ride height");
  const Corner<double> corner = makeCorner(hp);
  const Vec3<double> axis = normalized(upper - lower);
  const CircleSphereSetup<double> t = circleSphereSetup(steeringArmCircle(corner, lower, axis), tie_inner, corner.tie_rod_length);
  if (t.height_sq < tiny * tiny)
    return problem(P::TieRodOuter, "puts the tie rod in the plane of the ball joints and tie_rod_inner: "
                                   "the steering is locked at ride height");
  return std::nullopt;
}

}  // namespace slasim
