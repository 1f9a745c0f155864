// Scalar-type plumbing for the templated core.
//
// The kinematics run on `double` and on `ceres::Jet` (also nested Jets, which the exact gain
// derivatives need). Nested Jets cannot be built from a `double` literal and are not Eigen
// scalars, so the core writes every constant as `constant<T>(k)`, reads plain values with
// `value(x)`, and uses its own small `Vec3` instead of Eigen.
#pragma once

#include <cmath>
#include <type_traits>

namespace slasim {

// Primary template: arithmetic types. `include/slasim/jet.hpp` specialises it for ceres::Jet.
template <typename T>
struct ScalarTraits {
  static_assert(std::is_floating_point_v<T>, "include slasim/jet.hpp for ceres::Jet scalars");
  static T constant(double x) { return T(x); }
  static double value(const T& x) { return static_cast<double>(x); }
};

// A constant of scalar type T (derivative parts zero).
template <typename T>
T constant(double x) {
  return ScalarTraits<T>::constant(x);
}

// The plain value of a scalar (the `.a` part of a Jet, recursively).
template <typename T>
double value(const T& x) {
  return ScalarTraits<T>::value(x);
}

// Converts a scalar of one type to another, keeping only the value.
template <typename To, typename From>
To valueAs(const From& x) {
  return constant<To>(value(x));
}

}  // namespace slasim
