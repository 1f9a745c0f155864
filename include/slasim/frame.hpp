// Input frames and length units (docs/conventions.md).
#pragma once

#include <optional>
#include <string_view>

#include "slasim/vec3.hpp"

namespace slasim {

enum class Frame { Slasim, Iso8855 };
enum class Units { Inch, Millimetre };

std::string_view name(Frame f);
std::string_view name(Units u);  // "in" | "mm"
std::optional<Frame> frameFromName(std::string_view s);
std::optional<Units> unitsFromName(std::string_view s);

// Millimetres per unit.
inline double millimetresPer(Units u) { return u == Units::Inch ? 25.4 : 1.0; }

// slasim (x, y, z) = iso (y, z, x): slasim X left, Y up, Z forward; ISO X forward, Y left, Z up.
template <typename T>
Vec3<T> toSlasim(Frame from, const Vec3<T>& v) {
  return from == Frame::Slasim ? v : Vec3<T>{v.y, v.z, v.x};
}

template <typename T>
Vec3<T> fromSlasim(Frame to, const Vec3<T>& v) {
  return to == Frame::Slasim ? v : Vec3<T>{v.z, v.x, v.y};
}

// Axis index in the slasim frame of axis `axis` (0 = x, 1 = y, 2 = z) of frame `f`.
inline int slasimAxis(Frame f, int axis) {
  if (f == Frame::Slasim) return axis;
  constexpr int kIsoToSlasim[3] = {2, 0, 1};  // iso x = slasim z, iso y = slasim x, iso z = slasim y
  return kIsoToSlasim[axis];
}

}  // namespace slasim
