// Corner<T>: the fixed model of one corner, derived once from its hard points.
//
// It holds what never changes while the suspension moves: the linkage that holds the knuckle
// (double_wishbone.hpp or macpherson.hpp), the wheel centre and spin axis in the knuckle's own frame, and (with a
// spring linkage) the rod, rocker, spring and bar.
// What a solve writes lives in Pose<T> (pose.hpp).
#pragma once

#include <optional>
#include <variant>
#include <vector>

#include "slasim/constants.hpp"
#include "slasim/double_wishbone.hpp"
#include "slasim/geometry.hpp"
#include "slasim/hardpoints.hpp"
#include "slasim/macpherson.hpp"

namespace slasim {

// How the design gives the wheel's spin axis at ride height.
enum class WheelForm {
  ContactPatch,  // by the contact patch below the wheel centre: zero static toe (the seed's form)
  Spindle,       // by a second point on the spin axis, inboard of the wheel centre (Lotus' form)
  Angles,        // by static camber and toe angles
};

struct WheelSetting {
  WheelForm form = WheelForm::ContactPatch;
  double static_camber = 0.0;  // deg, ISO sign (WheelForm::Angles only)
  double static_toe = 0.0;     // deg, toe-in positive (WheelForm::Angles only)
};

// The body a rod (or a direct-acting spring) is mounted on.
enum class Body { LowerArm, UpperArm, Upright };

enum class ActuationKind {
  None,
  Rocker,  // a pushrod or pullrod turns a rocker (bell crank), which works the spring
  Direct,  // the spring runs from a point on an arm or the upright straight to the chassis
  Strut,   // a MacPherson strut's coil-over: the spring is the strut (its length, its travel)
};

// What the spring linkage consists of; its points are hard points (RodOuter ... BarAxisB).
struct ActuationLayout {
  ActuationKind kind = ActuationKind::None;
  Body body = Body::LowerArm;    // what the rod (or direct spring) is mounted on
  bool bar = false;              // an anti-roll bar, driven by a drop link from the rocker
  std::optional<double> rate;    // spring rate, force per length unit (lbf/in, N/mm)
  double preload = 0.0;          // spring force at the design position, positive in compression
  std::optional<double> bar_rate;  // bar torsional rate, moment per degree of twist

  bool has() const { return kind != ActuationKind::None; }
};

struct CornerLayout {
  WheelSetting wheel;
  ActuationLayout actuation;
  Suspension suspension = Suspension::DoubleWishbone;
};

// The linkage of a corner: one of the seam's implementations, picked once per solve.
template <typename T>
using Linkage = std::variant<DoubleWishbone<T>, MacPherson<T>>;

// The spring linkage of a corner, fixed part.
template <typename T>
struct Actuation {
  ActuationLayout layout;
  // The rod's (or direct spring's) outer point: on a circle about its arm's pivot axis,
  // oriented like that arm's circle (LowerArm, UpperArm), or fixed in the knuckle (Upright).
  Circle<T> outer_circle;
  Vec3<T> outer_local;
  T rod_length;
  Circle<T> rocker_rod;     // the rod's rocker end about the rocker axis; angle > 0 right-handed
  int rocker_branch = 1;
  Circle<T> rocker_spring;  // the spring's rocker end about the rocker axis
  Circle<T> rocker_bar;     // the drop link's rocker end about the rocker axis
  Vec3<T> spring_chassis;
  T spring_length;          // at the design position
  Circle<T> bar_arm;        // the bar arm's end about the bar axis; angle > 0 right-handed
  T drop_link_length;
  int bar_branch = 1;
};

template <typename T>
struct Corner {
  HardPoints<T> design;      // the ride-height hard points, slasim frame
  CornerLayout layout;
  Linkage<T> linkage;        // how the knuckle is held and steered (double_wishbone.hpp, macpherson.hpp)
  Vec3<T> wheel_center_local;  // wheel centre in the knuckle frame
  Vec3<T> spin_axis_local;     // spin axis (unit, outboard) in the knuckle frame
  T tyre_radius;               // loaded radius: wheel centre to the lowest point of the wheel
  Vec3<T> ride_spin_axis;      // s0, unit, outboard
  Vec3<T> ride_contact;        // the lowest point of the wheel at ride height
  T steering_axis_length;      // at ride height: the scale of "nearly zero" for the axis's metrics
  std::optional<Actuation<T>> actuation;
};

// Calls f(linkage) with the corner's linkage as its own type. std::visit's table costs an
// indirect call per visit, and these are in the sweeps' inner loops: a branch on the index,
// which predicts perfectly for a given corner, costs nothing measurable.
template <typename T, typename F>
SLASIM_ALWAYS_INLINE decltype(auto) withLinkage(const Corner<T>& c, F&& f) {
  if (const auto* strut = std::get_if<MacPherson<T>>(&c.linkage)) return f(*strut);
  return f(*std::get_if<DoubleWishbone<T>>(&c.linkage));
}

// The double wishbone's lower-arm circle, or the strut's: the arm that drives both.
template <typename T>
const Circle<T>& lowerCircle(const Corner<T>& c) {
  return withLinkage(c, [](const auto& l) -> const Circle<T>& { return l.lower_circle; });
}

// The spin axis at ride height, unit and outboard, as the wheel setting gives it.
template <typename T>
Vec3<T> rideSpinAxis(const HardPoints<T>& hp, const WheelSetting& wheel) {
  using P = HardPoint;
  switch (wheel.form) {
    case WheelForm::Spindle: return normalized(hp[P::WheelCenter] - hp[P::Spindle]);
    case WheelForm::Angles: {
      const double c = wheel.static_camber * kRadiansPerDegree, t = wheel.static_toe * kRadiansPerDegree;
      return Vec3<T>::of(std::cos(c) * std::cos(t), -std::sin(c), std::cos(c) * std::sin(t));
    }
    case WheelForm::ContactPatch: break;
  }
  // s0 = unit((W0 - C0) x z): perpendicular to the fore-aft axis, zero static toe.
  return normalized(cross(hp[P::WheelCenter] - hp[P::ContactPatch], Vec3<T>::of(0, 0, 1)));
}

// The corner as a drawing, for the page's views: the linkage's segments (its header's
// segments()), the wheel's spindle line when a spindle point gives the spin axis,
// and the spring linkage's rod, rocker, spring and bar. A segment joins two named hard points;
// one whose point a design does not give (a derived contact patch) is left out by whoever draws.
inline std::vector<LinkageSegment> cornerSegments(const CornerLayout& layout) {
  using P = HardPoint;
  using K = SegmentKind;
  std::vector<LinkageSegment> s;
  if (layout.suspension == Suspension::MacPherson) s.assign(kMacPhersonSegments.begin(), kMacPhersonSegments.end());
  else s.assign(kDoubleWishboneSegments.begin(), kDoubleWishboneSegments.end());
  if (layout.wheel.form == WheelForm::Spindle) s.push_back({P::WheelCenter, P::Spindle, K::Wheel});
  const ActuationLayout& a = layout.actuation;
  if (a.kind == ActuationKind::Rocker) {
    s.push_back({P::RodOuter, P::RodInner, K::Rod});
    s.push_back({P::RockerAxisA, P::RockerAxisB, K::Axis});
    s.push_back({P::RodInner, P::SpringRocker, K::Rocker});
    if (a.bar) s.push_back({P::RodInner, P::BarRocker, K::Rocker});
    s.push_back({P::SpringRocker, P::SpringChassis, K::Spring});
    if (a.bar) {
      s.push_back({P::BarRocker, P::BarArmEnd, K::Rod});
      s.push_back({P::BarAxisA, P::BarAxisB, K::Axis});
    }
  } else if (a.kind == ActuationKind::Direct) {
    s.push_back({P::SpringOuter, P::SpringChassis, K::Spring});
  }
  return s;
}

// Builds the model. The hard points must have passed checkLinkage() (design.hpp).
template <typename T>
Corner<T> makeCorner(const HardPoints<T>& hp, const CornerLayout& layout = {}) {
  using P = HardPoint;
  using std::sqrt;
  Corner<T> c;
  c.design = hp;
  c.layout = layout;
  if (layout.suspension == Suspension::MacPherson) c.linkage = makeMacPherson(hp);
  else c.linkage = makeDoubleWishbone(hp);

  c.ride_spin_axis = rideSpinAxis(hp, layout.wheel);
  const Vec3<T>& wheel = hp[P::WheelCenter];
  const T level = sqrt(constant<T>(1) - c.ride_spin_axis.y * c.ride_spin_axis.y);  // cos(camber)
  // The contact patch form measures the radius; the others put the lowest point on y = 0.
  c.tyre_radius = layout.wheel.form == WheelForm::ContactPatch ? norm(wheel - hp[P::ContactPatch]) : wheel.y / level;
  const KnuckleFrame<T> frame = withLinkage(c, [&](const auto& l) { return designKnuckleFrame(l, hp); });
  c.steering_axis_length = withLinkage(c, [](const auto& l) { return steeringAxisLength(l); });
  c.wheel_center_local = frame.toLocal(wheel);
  c.spin_axis_local = frame.directionToLocal(c.ride_spin_axis);
  c.ride_contact = wheel + normalized(Vec3<T>::of(0, -1, 0) + c.ride_spin_axis * c.ride_spin_axis.y) * c.tyre_radius;

  const ActuationLayout& al = layout.actuation;
  if (al.has()) {
    Actuation<T> a{};  // the parts of other layouts zero, not indeterminate (widen() copies them)
    a.layout = al;
    if (al.kind == ActuationKind::Strut) {
      a.spring_length = std::get<MacPherson<T>>(c.linkage).strut_length;
      c.actuation = a;
      return c;
    }
    const bool lower_reversed = withLinkage(c, [](const auto& l) { return l.lower_reversed; });
    const P outer = al.kind == ActuationKind::Rocker ? P::RodOuter : P::SpringOuter;
    if (al.body == Body::LowerArm) {
      a.outer_circle = rotationCircle(hp[P::LowerRearInner], hp[P::LowerFrontInner], hp[outer]);
      if (lower_reversed) a.outer_circle = a.outer_circle.reversed();
    } else if (al.body == Body::UpperArm) {
      a.outer_circle = rotationCircle(hp[P::UpperRearInner], hp[P::UpperFrontInner], hp[outer]);
    }
    a.outer_local = frame.toLocal(hp[outer]);
    a.spring_chassis = hp[P::SpringChassis];
    if (al.kind == ActuationKind::Rocker) {
      a.rod_length = norm(hp[P::RodInner] - hp[P::RodOuter]);
      a.rocker_rod = rotationCircle(hp[P::RockerAxisA], hp[P::RockerAxisB], hp[P::RodInner]);
      a.rocker_branch = branchOf(a.rocker_rod, hp[P::RodOuter], a.rod_length, hp[P::RodInner]);
      a.rocker_spring = rotationCircle(hp[P::RockerAxisA], hp[P::RockerAxisB], hp[P::SpringRocker]);
      a.spring_length = norm(hp[P::SpringRocker] - hp[P::SpringChassis]);
      if (al.bar) {
        a.rocker_bar = rotationCircle(hp[P::RockerAxisA], hp[P::RockerAxisB], hp[P::BarRocker]);
        a.bar_arm = rotationCircle(hp[P::BarAxisA], hp[P::BarAxisB], hp[P::BarArmEnd]);
        a.drop_link_length = norm(hp[P::BarArmEnd] - hp[P::BarRocker]);
        a.bar_branch = branchOf(a.bar_arm, hp[P::BarRocker], a.drop_link_length, hp[P::BarArmEnd]);
      }
    } else {
      a.spring_length = norm(hp[P::SpringOuter] - hp[P::SpringChassis]);
    }
    c.actuation = a;
  }
  return c;
}

// The same spring linkage in a wider scalar U (vec3.hpp's widen()).
template <typename U, typename T>
Actuation<U> widen(const Actuation<T>& a) {
  Actuation<U> b;
  b.layout = a.layout;
  b.outer_circle = widen<U>(a.outer_circle);
  b.outer_local = widen<U>(a.outer_local);
  b.rod_length = U(a.rod_length);
  b.rocker_rod = widen<U>(a.rocker_rod);
  b.rocker_branch = a.rocker_branch;
  b.rocker_spring = widen<U>(a.rocker_spring);
  b.rocker_bar = widen<U>(a.rocker_bar);
  b.spring_chassis = widen<U>(a.spring_chassis);
  b.spring_length = U(a.spring_length);
  b.bar_arm = widen<U>(a.bar_arm);
  b.drop_link_length = U(a.drop_link_length);
  b.bar_branch = a.bar_branch;
  return b;
}

// The same corner in a wider scalar U (a Jet over T), derivative parts zero: what makeCorner
// would make of hard points cast to U, without making it again (vec3.hpp's widen()). The exact
// gains of a Jet evaluation differentiate a corner again by its motion; making it anew in the
// nested Jet cost a third of a sensitivity Jacobian.
template <typename U, typename T>
Corner<U> widen(const Corner<T>& c) {
  Corner<U> w;
  w.design = c.design.template cast<U>();
  w.layout = c.layout;
  withLinkage(c, [&](const auto& l) { w.linkage = widen<U>(l); });
  w.wheel_center_local = widen<U>(c.wheel_center_local);
  w.spin_axis_local = widen<U>(c.spin_axis_local);
  w.tyre_radius = U(c.tyre_radius);
  w.ride_spin_axis = widen<U>(c.ride_spin_axis);
  w.ride_contact = widen<U>(c.ride_contact);
  w.steering_axis_length = U(c.steering_axis_length);
  if (c.actuation) w.actuation = widen<U>(*c.actuation);
  return w;
}

}  // namespace slasim
