// KnuckleState<T>: what any linkage's solve gives the rest of slasim, and all that the metrics
// read. A linkage (the double wishbone, the MacPherson strut) maps its generalised coordinates
// to this state; the metrics, the motions' constraints and the velocity analysis of the wheel
// never ask which linkage produced it.
#pragma once

#include "slasim/geometry.hpp"

namespace slasim {

// Orthonormal frame of the knuckle from three of its points: e1 along the steering axis
// (from `lower` toward `upper`), e2 toward `toward` across the axis, e3 = e1 x e2.
template <typename T>
struct KnuckleFrame {
  Vec3<T> origin, e1, e2, e3;

  static KnuckleFrame through(const Vec3<T>& lower, const Vec3<T>& upper, const Vec3<T>& toward) {
    KnuckleFrame f;
    f.origin = lower;
    f.e1 = normalized(upper - lower);
    const Vec3<T> t = toward - lower;
    f.e2 = normalized(t - f.e1 * dot(t, f.e1));
    f.e3 = cross(f.e1, f.e2);
    return f;
  }

  Vec3<T> toLocal(const Vec3<T>& p) const { return directionToLocal(p - origin); }
  Vec3<T> directionToLocal(const Vec3<T>& d) const { return {dot(d, e1), dot(d, e2), dot(d, e3)}; }
  Vec3<T> pointFromLocal(const Vec3<T>& l) const { return origin + e1 * l.x + e2 * l.y + e3 * l.z; }
  Vec3<T> directionFromLocal(const Vec3<T>& l) const { return e1 * l.x + e2 * l.y + e3 * l.z; }
};

// The knuckle's instant axis in heave (the linkage gives it beside the state, where a metric
// needs it), as the line where two planes meet (a line is any two
// planes through it). A double wishbone gives its two arms' planes; a strut its lower arm's
// plane and the plane through the top mount perpendicular to the strut. The front- and
// side-view instant centres are this line's traces.
template <typename T>
struct InstantAxis {
  Plane<T> first, second;
};

template <typename T>
struct KnuckleState {
  KnuckleFrame<T> frame;  // the knuckle's rigid frame; its origin is the twist's reference point
  Vec3<T> wheel_center;   // W
  Vec3<T> spin_axis;      // s: unit, outboard
  Vec3<T> contact;        // C: lowest point of the wheel's centre-plane circle, level ground
  T travel;               // C.y - C.y at ride height, positive in jounce
  // Two points of the steering axis: the lower ball joint and the upper one (or the top mount).
  Vec3<T> axis_lower, axis_upper;
  // The spring linkage's extra lengths and angles (with one): the spring's length, the
  // rocker's angle from design (cos, sin; rocker linkage).
  T spring_length;
  T rocker_cos, rocker_sin;
  T strut_length;  // a strut's: top mount to strut_lower (strut linkage only)
};

// The knuckle's velocity state (its twist) for a unit rate of whatever drives it: the velocity
// of the frame's origin and the angular velocity.
template <typename T>
struct KnuckleTwist {
  Vec3<T> origin_velocity;
  Vec3<T> omega;

  // Velocity of the knuckle's material point that is at `x` in state `k`.
  Vec3<T> velocityAt(const KnuckleState<T>& k, const Vec3<T>& x) const { return origin_velocity + cross(omega, x - k.frame.origin); }
};

// What the metrics need of the linkage's motion at a state, for a unit rate of its driving
// coordinate (the lower-arm angle) with the rack held: the knuckle's twist, the rates of the
// wheel travel and the spring length, and (for the wheel rate) their second derivatives.
template <typename T>
struct KnuckleRates {
  KnuckleTwist<T> twist;
  T travel_rate;
  T spring_rate;           // with a spring linkage
  bool second_order = false;
  T travel_acceleration;   // with second_order
  T spring_acceleration;
};

}  // namespace slasim
