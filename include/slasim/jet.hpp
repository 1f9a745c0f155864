// ceres::Jet support for the templated core (any depth of nesting: Jet<Jet<double, N>, 1>).
#pragma once

#include <ceres/jet.h>

#include "slasim/scalar.hpp"

namespace slasim {

template <typename U, int N>
struct ScalarTraits<ceres::Jet<U, N>> {
  static ceres::Jet<U, N> constant(double x) { return ceres::Jet<U, N>(ScalarTraits<U>::constant(x)); }
  static double value(const ceres::Jet<U, N>& x) { return ScalarTraits<U>::value(x.a); }
};

}  // namespace slasim
