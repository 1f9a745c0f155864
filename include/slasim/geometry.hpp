// Closed-form geometric primitives of the linkage solve, templated on the scalar type.
//
// Every primitive reports failure (a link cannot reach) through its return value instead of
// producing NaN, so a caller can end a sweep cleanly and name the travel at which it binds.
#pragma once

#include <cmath>

#include "slasim/scalar.hpp"
#include "slasim/vec3.hpp"

namespace slasim {

// A circle in space: centre, unit normal (the rotation axis), radius, and an in-plane unit
// basis (u, v) with v = normal x u.
template <typename T>
struct Circle {
  Vec3<T> centre;
  Vec3<T> normal;
  Vec3<T> u;
  Vec3<T> v;
  T radius;

  Vec3<T> at(const T& angle) const {
    using std::cos;
    using std::sin;
    return centre + (u * cos(angle) + v * sin(angle)) * radius;
  }
};

// The circle traced by `point` rotating about the axis through `a` and `b`.
template <typename T>
Circle<T> rotationCircle(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& point) {
  Circle<T> c;
  c.normal = normalized(b - a);
  c.centre = a + c.normal * dot(point - a, c.normal);
  const Vec3<T> radial = point - c.centre;
  c.radius = norm(radial);
  c.u = radial / c.radius;
  c.v = cross(c.normal, c.u);
  return c;
}

// Squared height of the intersection points of `circle` and the sphere (centre, radius) above
// the line joining the two circles' centres in the circle's plane; negative when they do not
// meet. Also returns the in-plane foot point and directions needed by circleSphere().
template <typename T>
struct CircleSphereSetup {
  Vec3<T> foot;     // on the centre line, midway between the two solutions
  Vec3<T> across;   // unit, in the circle's plane, perpendicular to the centre line
  T height_sq;      // squared distance of each solution from `foot`
};

template <typename T>
CircleSphereSetup<T> circleSphereSetup(const Circle<T>& circle, const Vec3<T>& sphere_centre,
                                       const T& sphere_radius) {
  // Project the sphere into the circle's plane: it cuts the plane in a circle of radius rho.
  const T offset = dot(sphere_centre - circle.centre, circle.normal);
  const Vec3<T> projected = sphere_centre - circle.normal * offset;
  const T rho_sq = sphere_radius * sphere_radius - offset * offset;
  const Vec3<T> to_projected = projected - circle.centre;
  const T d = norm(to_projected);
  const Vec3<T> along = to_projected / d;
  // Two coplanar circles: distance of the chord from circle.centre along `along`.
  const T a = (circle.radius * circle.radius - rho_sq + d * d) / (constant<T>(2) * d);
  CircleSphereSetup<T> s;
  s.foot = circle.centre + along * a;
  s.across = cross(circle.normal, along);
  s.height_sq = circle.radius * circle.radius - a * a;
  return s;
}

// Intersection of a circle and a sphere: the solution on side `branch` (+1 or -1) of the
// centre line. Returns false when they do not meet.
template <typename T>
bool circleSphere(const Circle<T>& circle, const Vec3<T>& sphere_centre, const T& sphere_radius,
                  int branch, Vec3<T>& out) {
  using std::sqrt;
  const CircleSphereSetup<T> s = circleSphereSetup(circle, sphere_centre, sphere_radius);
  if (!(value(s.height_sq) > 0.0)) return false;
  out = s.foot + s.across * (constant<T>(branch) * sqrt(s.height_sq));
  return true;
}

// Local frame for trilateration from three sphere centres a, b, c: ex along a->b, ey in the
// plane of the three, ez = ex x ey.
template <typename T>
struct Trilateration {
  Vec3<T> origin, ex, ey, ez;
  T d, i, j;  // |b - a|, and c's coordinates along ex and ey

  Trilateration(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) : Trilateration(a, b, c, norm(b - a)) {}

  // With the distance |b - a| known (a rigid body's fixed length).
  Trilateration(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const T& ab_length) : origin(a) {
    d = ab_length;
    ex = (b - a) / d;
    const Vec3<T> ac = c - a;
    i = dot(ex, ac);
    const Vec3<T> perp = ac - ex * i;
    j = norm(perp);
    ey = perp / j;
    ez = cross(ex, ey);
  }

  // The point at distances ra, rb, rc from a, b, c on side `branch` of their plane, or false.
  bool solve(const T& ra, const T& rb, const T& rc, int branch, Vec3<T>& out) const {
    using std::sqrt;
    const T two = constant<T>(2);
    const T x = (ra * ra - rb * rb + d * d) / (two * d);
    const T y = (ra * ra - rc * rc + i * i + j * j) / (two * j) - (i / j) * x;
    const T z_sq = ra * ra - x * x - y * y;
    if (!(value(z_sq) > 0.0)) return false;
    out = origin + ex * x + ey * y + ez * (constant<T>(branch) * sqrt(z_sq));
    return true;
  }

  // Which side of the plane of a, b, c the point p lies on (+1 or -1).
  int sideOf(const Vec3<T>& p) const { return value(dot(p - origin, ez)) >= 0.0 ? 1 : -1; }
};

// A plane n . x = d through three points (n not normalised).
template <typename T>
struct Plane {
  Vec3<T> normal;
  T offset;
};

template <typename T>
Plane<T> planeThrough(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) {
  Plane<T> p;
  p.normal = cross(b - a, c - a);
  p.offset = dot(p.normal, a);
  return p;
}

// A homogeneous point or line of the projective plane: (x, y, w). A point with w = 0 is at
// infinity in direction (x, y). Lines through points and points on lines are cross products,
// so parallel lines and points at infinity need no special cases.
template <typename T>
struct Homogeneous2 {
  T x, y, w;
};

template <typename T>
Homogeneous2<T> join(const Homogeneous2<T>& a, const Homogeneous2<T>& b) {
  return {a.y * b.w - a.w * b.y, a.w * b.x - a.x * b.w, a.x * b.y - a.y * b.x};
}

template <typename T>
Homogeneous2<T> point2(const T& x, const T& y) {
  return {x, y, constant<T>(1)};
}

// True when the homogeneous point lies farther than `far` from the origin (or at infinity).
template <typename T>
bool isFarOrInfinite(const Homogeneous2<T>& p, double far) {
  const double x = value(p.x), y = value(p.y), w = value(p.w);
  return std::abs(w) * far <= std::hypot(x, y);
}

}  // namespace slasim
