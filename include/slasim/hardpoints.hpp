// The hard points of a corner, named once: the seed's ten (its Table 2), the optional spindle
// point, and the points of the optional spring, damper and anti-roll bar linkage.
//
// Coordinates in the core are always in the "slasim" frame (X to the vehicle's left = outboard
// for the left corner, Y up, Z forward, origin on the ground at the centreline) and in the
// design's length unit. Only the left corner is described; the right one is its mirror in X.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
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
  Spindle,        // a second point on the spin axis, inboard of the wheel centre (optional)
  StrutTop,       // MacPherson strut: the top mount's pivot centre (chassis)
  StrutLower,     // ... and a point of the strut axis fixed to the knuckle, below it
  RodOuter,       // pushrod or pullrod: the end on the arm or upright
  RodInner,       // ... and the end on the rocker
  RockerAxisA,    // the rocker's pivot axis, from A to B
  RockerAxisB,
  SpringRocker,   // spring/damper: the end on the rocker
  SpringOuter,    // ... or, direct acting, the end on the arm or upright
  SpringChassis,  // ... and the end on the chassis
  BarRocker,      // anti-roll bar drop link: the end on the rocker
  BarArmEnd,      // ... and the end on the bar's arm
  BarAxisA,       // the bar's axis, from A to B
  BarAxisB,
};

inline constexpr int kHardPointCount = 24;
inline constexpr int kCornerPointCount = 10;  // the seed's ten: a double wishbone's, always present

// Names as they appear in files, messages and variable labels, in enum order. The points up to
// strut_lower go in the design file's `hardpoints`; the actuation points are named by their
// place in its `actuation` block.
inline constexpr std::array<std::string_view, kHardPointCount> kHardPointNames = {
    "upper_front_inner",     "upper_rear_inner",     "upper_outer",    "lower_front_inner", "lower_rear_inner",
    "lower_outer",           "wheel_center",         "contact_patch",  "tie_rod_inner",     "tie_rod_outer",
    "spindle",               "strut_top",            "strut_lower",    "rod.outer",            "rod.inner",      "rocker.axis[0]",    "rocker.axis[1]",
    "spring.rocker",         "spring.outer",         "spring.chassis", "anti_roll_bar.rocker",
    "anti_roll_bar.arm_end", "anti_roll_bar.axis[0]", "anti_roll_bar.axis[1]"};

constexpr std::string_view name(HardPoint p) { return kHardPointNames[static_cast<int>(p)]; }

// Whether a point goes in the design file's `hardpoints` block (else in `actuation`).
constexpr bool inHardpointsBlock(HardPoint p) { return static_cast<int>(p) <= static_cast<int>(HardPoint::StrutLower); }

// The linkage that holds the knuckle: the design file's "suspension".
enum class Suspension { DoubleWishbone, MacPherson };
inline constexpr std::array<std::string_view, 2> kSuspensionNames = {"double_wishbone", "macpherson"};
constexpr std::string_view name(Suspension s) { return kSuspensionNames[static_cast<int>(s)]; }

std::optional<HardPoint> hardPointFromName(std::string_view name);

// The names of the hard points from `first` to `last` in enum order, comma-separated: every one
// by default, for messages that say what a name could have been.
std::string hardPointList(HardPoint first = HardPoint::UpperFrontInner, HardPoint last = HardPoint::BarAxisB);

// A set of hard points (which ones a design gives).
class PointSet {
 public:
  PointSet() = default;
  static PointSet corner() {
    PointSet s;
    for (int i = 0; i < kCornerPointCount; ++i) s.add(static_cast<HardPoint>(i));
    return s;
  }
  // The points a linkage's corner always has: a double wishbone's ten; a strut's nine (the lower
  // arm, the strut's two points, the wheel and the tie rod; no upper arm).
  static PointSet corner(Suspension suspension) {
    PointSet s = corner();
    if (suspension == Suspension::MacPherson) {
      for (HardPoint p : {HardPoint::UpperFrontInner, HardPoint::UpperRearInner, HardPoint::UpperOuter}) s.remove(p);
      s.add(HardPoint::StrutTop);
      s.add(HardPoint::StrutLower);
    }
    return s;
  }
  void add(HardPoint p) { bits_ |= bit(p); }
  void remove(HardPoint p) { bits_ &= ~bit(p); }
  bool has(HardPoint p) const { return (bits_ & bit(p)) != 0; }
  bool operator==(const PointSet& o) const { return bits_ == o.bits_; }

 private:
  static std::uint32_t bit(HardPoint p) { return std::uint32_t(1) << static_cast<int>(p); }
  std::uint32_t bits_ = 0;
};

// Every hard point, indexed by HardPoint (points a design does not give stay at zero).
template <typename T>
struct HardPoints {
  std::array<Vec3<T>, kHardPointCount> points{};  // points a design does not give are zero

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

  // The same points as a wider scalar U (a Jet over T), derivative parts zero.
  template <typename U>
  HardPoints<U> cast() const {
    HardPoints<U> out;
    for (int i = 0; i < kHardPointCount; ++i) out.points[i] = {U(points[i].x), U(points[i].y), U(points[i].z)};
    return out;
  }
};

// Index of a coordinate in the flat vector of every point's coordinates (point-major:
// upper_front_inner.x, .y, .z, upper_rear_inner.x, ...).
constexpr int coordinateIndex(HardPoint p, int axis) { return 3 * static_cast<int>(p) + axis; }
inline constexpr int kCoordinateCount = 3 * kHardPointCount;

}  // namespace slasim
