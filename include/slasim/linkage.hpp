// The linkage seam's shared vocabulary: what every linkage that holds a knuckle (the double
// wishbone, double_wishbone.hpp; the MacPherson strut, macpherson.hpp) is driven by, reports
// and is drawn as. Each linkage's header provides the same functions over its own fixed data
// and state (see double_wishbone.hpp's head); corner.hpp and pose.hpp pick one.
#pragma once

#include <cstddef>
#include <string_view>

#include "slasim/hardpoints.hpp"
#include "slasim/knuckle_state.hpp"

namespace slasim {

// The generalised coordinates of one corner.
template <typename T>
struct Inputs {
  T arm_angle;  // lower-arm angle, radians, 0 at the design position, > 0 jounce-ward
  T rack;       // rack displacement, design length unit, > 0 moves the tie rod inner joint outboard (+X)
};

enum class Assembly {
  Ok,
  UpperArmCannotReach,  // the upper outer joint's circle no longer meets the kingpin sphere
  TieRodCannotReach,    // the tie rod cannot reach the knuckle's steering arm
  RodCannotReach,       // the rod cannot reach the rocker: it has gone over centre
  DropLinkCannotReach,  // the anti-roll bar's drop link cannot reach the bar arm
  StrutCannotReach,     // the lower joint has come nearer the top mount than the strut's offset
};

// The side of the circle-sphere solution that `point` lies on (+1 or -1).
template <typename T>
int branchOf(const Circle<T>& circle, const Vec3<T>& sphere_centre, const T& radius, const Vec3<T>& point) {
  const CircleSphereSetup<T> s = circleSphereSetup(circle, sphere_centre, radius);
  return value(dot(point - s.foot, s.across)) >= 0.0 ? 1 : -1;
}

// The rate of a point turning on `circle` (normal = its rotation axis) at angular rate `rate`.
template <typename T>
Vec3<T> circleVelocity(const Circle<T>& circle, const Vec3<T>& x, const T& rate) {
  return cross(circle.normal, x - circle.centre) * rate;
}

// v turned by the angle whose cosine and sine are c and s about the unit axis n, backwards
// (by -angle): Rodrigues' formula.
template <typename T>
Vec3<T> turnedBack(const Vec3<T>& n, const T& c, const T& s, const Vec3<T>& v) {
  return v * c - cross(n, v) * s + n * (dot(n, v) * (constant<T>(1) - c));
}

// The knuckle's twist (about its origin, the lower outer joint) when the inputs change at
// `rates`, with the rate of the linkage's other moving part that the spring linkage may ride
// on: a double wishbone's upper arm (its angular rate about its pivot axis), a strut's length.
template <typename T>
struct LinkageTwist {
  KnuckleTwist<T> twist;
  T upper_rate;   // double wishbone; zero on a strut
  T strut_rate;   // d strut_length; zero on a double wishbone
};

// Second derivatives with respect to the lower-arm angle (rack held, unit rate): the knuckle
// origin's acceleration, the knuckle's angular acceleration, and the other moving part's.
template <typename T>
struct LinkageAccelerations {
  Vec3<T> origin_acceleration;
  Vec3<T> epsilon;
  T upper_acceleration;  // double wishbone; zero on a strut
  T strut_acceleration;  // d2 strut_length; zero on a double wishbone
};

// What a drawn segment of a corner is: how views draw it and its colour. A front view draws an
// arm's legs as one line from the midpoint of their chassis ends (they overlap there), the
// steering axis, the strut and the tie rod; a top view the steering arm and the tie rod; a 3D
// view all. The spring linkage's segments (corner.hpp's cornerSegments) are a rod or drop link,
// a rocker, a spring, a pivot or twist axis.
enum class SegmentKind {
  Arm,           // a leg of a control arm: chassis pivot to outer joint
  PivotAxis,     // an arm's pivot axis on the chassis
  SteeringAxis,  // the knuckle's steering axis between its two points
  SteeringArm,   // the knuckle from its lower point to the tie rod outer joint
  Upright,       // the knuckle's other edges
  TieRod,
  Wheel,         // the wheel's centre to its contact point (or spindle)
  Rod,
  Rocker,
  Spring,
  Axis,
  Strut,         // a MacPherson strut: its point on the knuckle to the top mount
};

// The kind's name in outputs ("tie_rod"): the page's views colour a segment by it.
constexpr std::string_view name(SegmentKind k) {
  switch (k) {
    case SegmentKind::Arm: return "arm";
    case SegmentKind::PivotAxis: return "pivot_axis";
    case SegmentKind::SteeringAxis: return "steering_axis";
    case SegmentKind::SteeringArm: return "steering_arm";
    case SegmentKind::Upright: return "upright";
    case SegmentKind::TieRod: return "tie_rod";
    case SegmentKind::Wheel: return "wheel";
    case SegmentKind::Rod: return "rod";
    case SegmentKind::Rocker: return "rocker";
    case SegmentKind::Spring: return "spring";
    case SegmentKind::Axis: return "axis";
    case SegmentKind::Strut: return "strut";
  }
  return "";
}

struct LinkageSegment {
  HardPoint a, b;  // for an arm's leg, a is the chassis end
  SegmentKind kind;
};

// A linkage's drawing: a view of its constant table of segments.
struct SegmentList {
  const LinkageSegment* first = nullptr;
  std::size_t count = 0;
  const LinkageSegment* begin() const { return first; }
  const LinkageSegment* end() const { return first + count; }
  std::size_t size() const { return count; }
  const LinkageSegment& operator[](std::size_t i) const { return first[i]; }
};

}  // namespace slasim
