// Closed-form geometric primitives of the linkage solve, templated on the scalar type.
//
// Every primitive reports failure (a link cannot reach) through its return value instead of
// producing NaN, so a caller can end a sweep cleanly and name the travel at which it binds.
#pragma once

#include <cmath>

#include "slasim/scalar.hpp"
#include "slasim/vec3.hpp"

// Forces a function inline (see circleSphere).
// The same for a lambda (after its parameter list): [&](int i) SLASIM_ALWAYS_INLINE_LAMBDA { ... }.
#if defined(__GNUC__) || defined(__clang__)
#define SLASIM_ALWAYS_INLINE __attribute__((always_inline)) inline
#define SLASIM_ALWAYS_INLINE_LAMBDA __attribute__((always_inline))
#else
#define SLASIM_ALWAYS_INLINE inline
#define SLASIM_ALWAYS_INLINE_LAMBDA
#endif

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
    return atCosSin(cos(angle), sin(angle));
  }
  // The point at the angle whose cosine and sine are given (no trigonometry).
  Vec3<T> atCosSin(const T& c, const T& s) const { return centre + (u * c + v * s) * radius; }
  // The cosine and sine of the angle of a point of the circle (or of its projection).
  void cosSinOf(const Vec3<T>& p, T& c, T& s) const {
    const Vec3<T> r = p - centre;
    const T inverse = constant<T>(1) / radius;
    c = dot(r, u) * inverse;
    s = dot(r, v) * inverse;
  }
  // The same circle turning the other way (normal and v reversed).
  Circle reversed() const { return {centre, -normal, u, -v, radius}; }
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

namespace detail {

// A sphere seen in a circle's plane. The sphere cuts the plane in a circle of radius rho about
// the sphere centre's projection, which lies at `line` (length d) from the circle's centre. The
// two circles' common chord crosses that line at half_power / d from the circle's centre, where
// half_power = (r^2 - rho^2 + d^2) / 2.
template <typename T>
struct PlaneCut {
  Vec3<T> line;
  T d_sq;
  T half_power;
};

template <typename T>
SLASIM_ALWAYS_INLINE PlaneCut<T> planeCut(const Vec3<T>& centre, const Vec3<T>& normal, const T& radius_sq, const Vec3<T>& sphere_centre,
                                          const T& sphere_radius) {
  const Vec3<T> relative = sphere_centre - centre;
  const T offset = dot(relative, normal);
  PlaneCut<T> cut;
  cut.line = relative - normal * offset;
  cut.d_sq = squaredNorm(cut.line);
  cut.half_power = (radius_sq - sphere_radius * sphere_radius + offset * offset + cut.d_sq) * constant<T>(0.5);
  return cut;
}

template <typename T>
SLASIM_ALWAYS_INLINE PlaneCut<T> planeCut(const Circle<T>& circle, const Vec3<T>& sphere_centre, const T& sphere_radius) {
  return planeCut(circle.centre, circle.normal, circle.radius * circle.radius, sphere_centre, sphere_radius);
}

}  // namespace detail

// The intersection of a circle and a sphere, before choosing a side. The two solutions are
// foot +- across * sqrt(scale_sq): `foot` lies on the line between the circle's centre and the
// sphere's centre projected into the circle's plane, `across` is perpendicular to it in that
// plane (its length is that line's, d), and height_sq = scale_sq * d^2 is the squared distance
// of each solution from `foot`, negative when they do not meet.
template <typename U, typename T>
Circle<U> widen(const Circle<T>& c) {
  return {widen<U>(c.centre), widen<U>(c.normal), widen<U>(c.u), widen<U>(c.v), U(c.radius)};
}

template <typename T>
struct CircleSphereSetup {
  Vec3<T> foot;
  Vec3<T> across;
  T scale_sq;
  T height_sq;
};

template <typename T>
CircleSphereSetup<T> circleSphereSetup(const Circle<T>& circle, const Vec3<T>& sphere_centre,
                                       const T& sphere_radius) {
  const detail::PlaneCut<T> cut = detail::planeCut(circle, sphere_centre, sphere_radius);
  const T inverse_d_sq = constant<T>(1) / cut.d_sq;
  const T q = cut.half_power * inverse_d_sq;  // the chord's distance from the centre, in units of d
  CircleSphereSetup<T> s;
  s.foot = circle.centre + cut.line * q;
  s.across = cross(circle.normal, cut.line);
  s.scale_sq = circle.radius * circle.radius * inverse_d_sq - q * q;
  s.height_sq = s.scale_sq * cut.d_sq;
  return s;
}

// Intersection of a circle and a sphere: the solution on side `branch` (+1 or -1) of the
// centre line. Returns false when they do not meet.
//
// The same solution as circleSphereSetup's, centre + (line A +- across sqrt(r^2 d^2 - A^2)) / d^2
// with A the half power, written so that the square root and the one division do not wait for
// each other: this runs six times per position of a sweep, on the path each position waits on.
// Always inlined: called, its arguments (the points the pose solve has just written) go through
// memory, and depending on where the stack falls those loads were falsely held behind the
// sweep's stores, making some runs 20 % slower than others.
// ... of the circle about `centre` with unit `normal` and squared radius `radius_sq`: a caller
// that has the square need not wait for its root.
template <typename T>
SLASIM_ALWAYS_INLINE bool circleSphere(const Vec3<T>& centre, const Vec3<T>& normal, const T& radius_sq, const Vec3<T>& sphere_centre,
                                       const T& sphere_radius, int branch, Vec3<T>& out) {
  using std::sqrt;
  const detail::PlaneCut<T> cut = detail::planeCut(centre, normal, radius_sq, sphere_centre, sphere_radius);
  const T discriminant = radius_sq * cut.d_sq - cut.half_power * cut.half_power;
  if (!(value(discriminant) > 0.0)) return false;
  const T inverse_d_sq = constant<T>(1) / cut.d_sq;
  const Vec3<T> across = cross(normal, cut.line);
  out = centre + (cut.line * cut.half_power + across * (constant<T>(branch) * sqrt(discriminant))) * inverse_d_sq;
  return true;
}

template <typename T>
SLASIM_ALWAYS_INLINE bool circleSphere(const Circle<T>& circle, const Vec3<T>& sphere_centre, const T& sphere_radius,
                  int branch, Vec3<T>& out) {
  return circleSphere(circle.centre, circle.normal, circle.radius * circle.radius, sphere_centre, sphere_radius, branch, out);
}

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

// Mirror image in the vehicle's centre plane (x -> -x): the right-hand corner's points.
template <typename T>
Vec3<T> mirrored(const Vec3<T>& p) {
  return {-p.x, p.y, p.z};
}

template <typename T>
Homogeneous2<T> mirroredX(const Homogeneous2<T>& p) {
  return {-p.x, p.y, p.w};
}

// True when the homogeneous point lies farther than `far` from the origin (or at infinity).
template <typename T>
bool isFarOrInfinite(const Homogeneous2<T>& p, double far) {
  const double x = value(p.x), y = value(p.y), w = value(p.w);
  return w * w * far * far <= x * x + y * y;
}

}  // namespace slasim
