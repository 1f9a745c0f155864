// The ten hard points of a short-long-arm corner (the seed's Table 2), named once.
//
// Coordinates in the core are always in the "slasim" frame (X to the vehicle's left = outboard
// for the left corner, Y up, Z forward, origin on the ground at the centreline) and in the
// design's length unit. Only the left corner is described; the right one is its mirror in X.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "slasim/vec3.hpp"

namespace slasim {

enum class HardPoint {
  UpperFrontInner,
  UpperRearInner,
  UpperOuter,
  LowerFrontInner,
  LowerRearInner,
  LowerOuter,
  WheelCenter,
  ContactPatch,
  TieRodInner,
  TieRodOuter,
};

inline constexpr int kHardPointCount = 10;

// Names as they appear in design files, in enum order.
inline constexpr std::array<std::string_view, kHardPointCount> kHardPointNames = {
    "upper_front_inner", "upper_rear_inner", "upper_outer",   "lower_front_inner",
    "lower_rear_inner",  "lower_outer",      "wheel_center",  "contact_patch",
    "tie_rod_inner",     "tie_rod_outer"};

constexpr std::string_view name(HardPoint p) { return kHardPointNames[static_cast<int>(p)]; }

std::optional<HardPoint> hardPointFromName(std::string_view name);

// The ten points indexed by HardPoint.
template <typename T>
struct HardPoints {
  std::array<Vec3<T>, kHardPointCount> points;

  Vec3<T>& operator[](HardPoint p) { return points[static_cast<int>(p)]; }
  const Vec3<T>& operator[](HardPoint p) const { return points[static_cast<int>(p)]; }

  // Coordinate `axis` (0 = x, 1 = y, 2 = z) of point `p`.
  T& coordinate(HardPoint p, int axis) { return (*this)[p][axis]; }

  template <typename U>
  HardPoints<U> valuesAs() const {
    HardPoints<U> out;
    for (int i = 0; i < kHardPointCount; ++i) out.points[i] = points[i].template valuesAs<U>();
    return out;
  }
};

// Index of a coordinate in the flat 30-vector (point-major: upper_front_inner.x, .y, .z, ...).
constexpr int coordinateIndex(HardPoint p, int axis) { return 3 * static_cast<int>(p) + axis; }

}  // namespace slasim
