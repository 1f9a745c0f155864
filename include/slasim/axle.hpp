// AxleModel<T> and VehicleModel<T>: the model above one corner.
//
// An axle is two corners and the rack between them. The core works on left-hand corner models:
// the right corner enters as a left-hand model too (mirrored in X), the same object as the left
// for a symmetric axle. A vehicle is a front and a rear axle and the body's pose, the body's own
// generalised coordinates (heave, pitch, roll), which the whole-car motions drive.
#pragma once

#include <optional>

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

// The body's generalised coordinates relative to the ground: heave (length unit, up), pitch
// and roll (deg, ISO 8855 signs), about the ground point under the centre of gravity.
struct BodyPose {
  double heave = 0.0;
  double pitch = 0.0;
  double roll = 0.0;
};

// The car's kinematic model: either axle may be absent while only one is designed.
template <typename T>
struct VehicleModel {
  std::optional<AxleModel<T>> front, rear;
  BodyPose body;
};

}  // namespace slasim
