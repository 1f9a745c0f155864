// AxleModel<T>: the model above one corner.
//
// An axle is two corners and the rack between them. The core works on left-hand corner models:
// the right corner enters as a left-hand model too (mirrored in X), the same object as the left
// for a symmetric axle. The car above the axles is vehicle_design.hpp and body_motion.hpp.
#pragma once

#include "slasim/corner.hpp"

namespace slasim {

// A view of an axle's two corner models (they must outlive it).
template <typename T>
struct AxleModel {
  const Corner<T>* left = nullptr;
  const Corner<T>* right = nullptr;  // the right corner as a left-hand model

  AxleModel() = default;
  // A symmetric axle: the right corner is the left one's mirror.
  AxleModel(const Corner<T>& symmetric) : left(&symmetric), right(&symmetric) {}  // NOLINT: implicit on purpose
  AxleModel(const Corner<T>& l, const Corner<T>& r) : left(&l), right(&r) {}

  bool symmetric() const { return left == right; }
};

}  // namespace slasim
