#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slasim/corner.hpp"
#include "slasim/design.hpp"

namespace slasim {

namespace {

using V = Vec3<double>;
using P = HardPoint;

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

std::optional<GeometryProblem> problem(P p, std::string m) { return GeometryProblem{p, std::move(m)}; }
std::string named(P p) { return std::string(name(p)); }

// The spring linkage: lengths that are not zero, axes that are axes, and a design position
// away from over-centre (where the rocker could not be driven).
std::optional<GeometryProblem> checkActuation(const HardPoints<double>& hp, const ActuationLayout& a, double tiny) {
  const char* body = a.body == Body::LowerArm ? "lower arm" : a.body == Body::UpperArm ? "upper arm" : "upright";
  const P outer = a.kind == ActuationKind::Rocker ? P::RodOuter : P::SpringOuter;
  if (a.body != Body::Upright) {
    const P front = a.body == Body::LowerArm ? P::LowerFrontInner : P::UpperFrontInner;
    const P rear = a.body == Body::LowerArm ? P::LowerRearInner : P::UpperRearInner;
    if (distanceToLine(hp[outer], hp[front], hp[rear]) < tiny)
      return problem(outer, fmt::format("lies on the {}'s pivot axis: it would not move", body));
  }
  const P spring_end = a.kind == ActuationKind::Rocker ? P::SpringRocker : P::SpringOuter;
  if (norm(hp[spring_end] - hp[P::SpringChassis]) < tiny)
    return problem(P::SpringChassis, fmt::format("coincides with {}: a spring of zero length", named(spring_end)));
  if (a.kind != ActuationKind::Rocker) return std::nullopt;

  if (norm(hp[P::RockerAxisB] - hp[P::RockerAxisA]) < tiny)
    return problem(P::RockerAxisB, "coincides with rocker.axis[0]: the rocker's axis is undefined");
  if (norm(hp[P::RodInner] - hp[P::RodOuter]) < tiny) return problem(P::RodInner, "coincides with rod.outer: a rod of zero length");
  for (P on_rocker : {P::RodInner, P::SpringRocker})
    if (distanceToLine(hp[on_rocker], hp[P::RockerAxisA], hp[P::RockerAxisB]) < tiny)
      return problem(on_rocker, "lies on the rocker's axis: it would not move");
  const Circle<double> rocker = rotationCircle(hp[P::RockerAxisA], hp[P::RockerAxisB], hp[P::RodInner]);
  if (circleSphereSetup(rocker, hp[P::RodOuter], norm(hp[P::RodInner] - hp[P::RodOuter])).height_sq < tiny * tiny)
    return problem(P::RodInner, "puts the rod in line with the rocker's arm: the rod is over centre at ride height");
  const V lever = cross(rocker.normal, hp[P::SpringRocker] - rocker.centre);
  if (std::abs(dot(normalized(hp[P::SpringRocker] - hp[P::SpringChassis]), lever)) < tiny)
    return problem(P::SpringChassis, "puts the spring through the rocker's axis: it is over centre at ride height");
  if (!a.bar) return std::nullopt;

  if (norm(hp[P::BarAxisB] - hp[P::BarAxisA]) < tiny)
    return problem(P::BarAxisB, "coincides with anti_roll_bar.axis[0]: the bar's axis is undefined");
  if (distanceToLine(hp[P::BarRocker], hp[P::RockerAxisA], hp[P::RockerAxisB]) < tiny)
    return problem(P::BarRocker, "lies on the rocker's axis: it would not move");
  if (distanceToLine(hp[P::BarArmEnd], hp[P::BarAxisA], hp[P::BarAxisB]) < tiny)
    return problem(P::BarArmEnd, "lies on the bar's axis: a bar arm of zero length");
  if (norm(hp[P::BarArmEnd] - hp[P::BarRocker]) < tiny)
    return problem(P::BarArmEnd, "coincides with anti_roll_bar.rocker: a drop link of zero length");
  const Circle<double> arm = rotationCircle(hp[P::BarAxisA], hp[P::BarAxisB], hp[P::BarArmEnd]);
  if (circleSphereSetup(arm, hp[P::BarRocker], norm(hp[P::BarArmEnd] - hp[P::BarRocker])).height_sq < tiny * tiny)
    return problem(P::BarArmEnd, "puts the drop link in line with the bar's arm: it is over centre at ride height");
  return std::nullopt;
}

// A MacPherson strut: a lower arm, a strut axis through the top mount that the lower joint is
// not nearer than its offset, a steering arm off the steering axis (lower_outer to strut_top),
// and a design position where the tie rod is not locked.
std::optional<GeometryProblem> checkStrut(const HardPoints<double>& hp, double tiny) {
  const V& lower = hp[P::LowerOuter];
  const V& top = hp[P::StrutTop];
  const V& strut_lower = hp[P::StrutLower];
  const V& tie_outer = hp[P::TieRodOuter];
  const V& tie_inner = hp[P::TieRodInner];
  if (norm(top - strut_lower) < tiny) return problem(P::StrutLower, "coincides with strut_top: the strut axis is undefined");
  if (norm(top - lower) < tiny) return problem(P::StrutTop, "coincides with lower_outer (a steering axis of zero length)");
  if (std::abs(top.y - lower.y) < tiny)
    return problem(P::StrutTop, "is level with lower_outer: the steering axis would be horizontal");
  if (top.y < lower.y - tiny)
    return problem(P::StrutTop, fmt::format("lies {:g} below lower_outer: a strut's top mount must be above the lower ball joint",
                                            lower.y - top.y));
  if (strut_lower.y >= top.y)
    return problem(P::StrutLower, "lies at or above strut_top: it is a point of the strut axis on the knuckle, below the top mount");
  const V u = normalized(top - strut_lower);
  if (dot(top - lower, u) < tiny)
    return problem(P::StrutLower, "puts the strut axis across the line from lower_outer to strut_top: the strut would not reach");
  if (norm(tie_outer - tie_inner) < tiny) return problem(P::TieRodOuter, "coincides with tie_rod_inner (a tie rod of zero length)");
  if (distanceToLine(tie_outer, lower, top) < tiny)
    return problem(P::TieRodOuter, "lies on the steering axis (a steering arm of zero length)");
  if (distanceToLine(tie_inner, lower, top) < tiny) return problem(P::TieRodInner, "lies on the steering axis");
  const V e = normalized(top - lower);
  Circle<double> arm;
  arm.centre = lower + e * dot(tie_outer - lower, e);
  arm.normal = e;
  arm.radius = norm(tie_outer - arm.centre);
  if (circleSphereSetup(arm, tie_inner, norm(tie_outer - tie_inner)).height_sq < tiny * tiny)
    return problem(P::TieRodOuter, "puts the tie rod in the plane of the steering axis and tie_rod_inner: "
                                   "the steering is locked at ride height");
  return std::nullopt;
}

}  // namespace

std::optional<GeometryProblem> checkGeometry(const HardPoints<double>& hp, const CornerLayout& layout) {
  const double exact = 1e-9 * lengthScale(hp);  // what "on" means for given coordinates
  const V& contact = hp[P::ContactPatch];
  const V& wheel = hp[P::WheelCenter];
  if (layout.wheel.form == WheelForm::ContactPatch && std::abs(contact.y) > exact)
    return problem(P::ContactPatch, fmt::format("is {:g} off the ground plane; it must lie on the ground "
                                                "(the frame's origin is on the ground at ride height)", contact.y));
  if (auto p = checkLinkage(hp, layout)) return p;
  if (layout.wheel.form == WheelForm::ContactPatch && std::abs(wheel.z - contact.z) > exact)
    return problem(P::ContactPatch, fmt::format("must lie directly below wheel_center in side view "
                                                "(longitudinal offset {:g})", contact.z - wheel.z));
  return std::nullopt;
}

std::optional<GeometryProblem> checkLinkage(const HardPoints<double>& hp, const CornerLayout& layout) {
  const double tiny = 1e-6 * lengthScale(hp);  // below this a length is degenerate

  const V& contact = hp[P::ContactPatch];
  const V& wheel = hp[P::WheelCenter];
  switch (layout.wheel.form) {
    case WheelForm::ContactPatch:
      if (wheel.y - contact.y <= tiny) return problem(P::WheelCenter, "must lie above contact_patch");
      break;
    case WheelForm::Spindle: {
      const V axis = wheel - hp[P::Spindle];
      if (norm(axis) < tiny) return problem(P::Spindle, "coincides with wheel_center: the spin axis is undefined");
      if (std::abs(axis.y) >= 0.99 * norm(axis))
        return problem(P::Spindle, "puts the spin axis nearly vertical: the wheel would lie flat");
      if (axis.x <= 0.0) return problem(P::Spindle, "must lie inboard of wheel_center (on the spin axis, toward the chassis)");
      [[fallthrough]];
    }
    case WheelForm::Angles:
      if (wheel.y <= tiny) return problem(P::WheelCenter, "must lie above the ground");
      break;
  }
  struct Arm { P front, rear, outer; const char* label; };
  const bool strut = layout.suspension == Suspension::MacPherson;
  for (const Arm& arm : {Arm{P::UpperFrontInner, P::UpperRearInner, P::UpperOuter, "upper"},
                         Arm{P::LowerFrontInner, P::LowerRearInner, P::LowerOuter, "lower"}}) {
    if (strut && arm.outer == P::UpperOuter) continue;
    if (norm(hp[arm.front] - hp[arm.rear]) < tiny)
      return problem(arm.rear, fmt::format("coincides with {}: the {} arm's pivot axis is undefined",
                                           named(arm.front), arm.label));
    if (distanceToLine(hp[arm.outer], hp[arm.front], hp[arm.rear]) < tiny)
      return problem(arm.outer, fmt::format("lies on the {} arm's pivot axis (an arm of zero length)", arm.label));
  }

  if (strut) {
    if (auto p = checkStrut(hp, tiny)) return p;
    return layout.actuation.has() && layout.actuation.kind != ActuationKind::Strut ? checkActuation(hp, layout.actuation, tiny)
                                                                                    : std::nullopt;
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
  const DoubleWishbone<double> linkage = makeDoubleWishbone(hp);
  const Vec3<double> axis = normalized(upper - lower);
  const CircleSphereSetup<double> t = circleSphereSetup(steeringArmCircle(linkage, lower, axis), tie_inner, linkage.tie_rod_length);
  if (t.height_sq < tiny * tiny)
    return problem(P::TieRodOuter, "puts the tie rod in the plane of the ball joints and tie_rod_inner: "
                                   "the steering is locked at ride height");
  if (layout.actuation.has() && layout.actuation.kind != ActuationKind::Strut) return checkActuation(hp, layout.actuation, tiny);
  return std::nullopt;
}

}  // namespace slasim
