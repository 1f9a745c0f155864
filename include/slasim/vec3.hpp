// A minimal 3-vector templated on the scalar type.
//
// Eigen is not used here on purpose: Eigen constructs scalars from integer literals, which
// nested ceres::Jet types (needed for exact derivatives of gains) do not allow.
#pragma once

#include <cmath>

#include "slasim/scalar.hpp"

namespace slasim {

template <typename T>
struct Vec3 {
  T x, y, z;

  static Vec3 of(double a, double b, double c) { return {constant<T>(a), constant<T>(b), constant<T>(c)}; }

  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator-() const { return {-x, -y, -z}; }
  Vec3 operator*(const T& s) const { return {x * s, y * s, z * s}; }
  Vec3 operator/(const T& s) const {
    const T inverse = constant<T>(1) / s;  // one division, three products
    return {x * inverse, y * inverse, z * inverse};
  }
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }

  T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

  // The same vector in another scalar type, values only (derivative parts dropped).
  template <typename U>
  Vec3<U> valuesAs() const { return {valueAs<U>(x), valueAs<U>(y), valueAs<U>(z)}; }
};

// The same vector in a wider scalar U (a Jet over T), derivative parts zero. With the widen()
// of each model type (geometry, linkage, corner) a model made in T is carried to U without
// making it again from its hard points.
template <typename U, typename T>
Vec3<U> widen(const Vec3<T>& v) {
  return {U(v.x), U(v.y), U(v.z)};
}

template <typename T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <typename T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <typename T>
T squaredNorm(const Vec3<T>& a) {
  return dot(a, a);
}

template <typename T>
T norm(const Vec3<T>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}

template <typename T>
Vec3<T> normalized(const Vec3<T>& a) {
  return a / norm(a);
}

}  // namespace slasim
