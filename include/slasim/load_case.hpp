// Load cases and member tubes as a design holds them (plain values; the equilibrium solve is in
// loads.hpp, the reading of the design file's `loads` and `tubes` blocks in src/io).
//
// A load case is the force (and optionally the moment) on the tyre from the ground at the
// contact point, in chassis axes: it turns with nothing while the wheel moves. It is applied at
// every position of one motion's sweep: heave (the default), steer or roll. Like the hard
// points it is held in the slasim frame for the left corner (a right corner's case is mirrored
// in on reading: a force like a point, a moment as the pseudo-vector it is).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "slasim/metric_info.hpp"
#include "slasim/vec3.hpp"

namespace slasim {

// The pin-jointed members of a double wishbone corner and its spring linkage: every one runs
// between two ball joints or rod ends and carries only an axial force.
enum class Member {
  UpperFront,  // upper_front_inner -> upper_outer
  UpperRear,   // upper_rear_inner -> upper_outer
  LowerFront,  // lower_front_inner -> lower_outer
  LowerRear,   // lower_rear_inner -> lower_outer
  TieRod,      // tie_rod_inner -> tie_rod_outer
  Rod,         // pushrod or pullrod: rod.outer -> rod.inner
  Spring,      // spring/damper: its moving end -> spring.chassis
  DropLink,    // anti-roll bar drop link: anti_roll_bar.rocker -> anti_roll_bar.arm_end
};
inline constexpr int kMemberCount = 8;
inline constexpr std::array<std::string_view, kMemberCount> kMemberNames = {
    "upper_front", "upper_rear", "lower_front", "lower_rear", "tie_rod", "rod", "spring", "drop_link"};
constexpr std::string_view name(Member m) { return kMemberNames[static_cast<int>(m)]; }
std::optional<Member> memberFromName(std::string_view s);

struct LoadCase {
  std::string name;
  Vec3<double> force{0.0, 0.0, 0.0};   // on the tyre from the ground, force unit (lbf | N)
  Vec3<double> moment{0.0, 0.0, 0.0};  // about the contact point, force x length unit
  Motion motion = Motion::Heave;       // the sweep it is applied over (the design's own corner)
};

// A round tube: outside diameter and wall (length unit), Young's modulus and yield strength
// (force per length squared: psi for in, N/mm^2 for mm).
struct Tube {
  double od = 0.0;
  double wall = 0.0;
  double modulus = 0.0;
  std::optional<double> yield;

  double inner() const { return od - 2.0 * wall; }
  double area() const;     // pi (od^2 - id^2) / 4
  double inertia() const;  // pi (od^4 - id^4) / 64, the second moment of area
  bool operator==(const Tube& o) const { return od == o.od && wall == o.wall && modulus == o.modulus && yield == o.yield; }
};

// The design's `tubes` block: a default and each member's own (which replaces the default whole).
struct Tubes {
  std::optional<Tube> fallback;                         // "default"
  std::array<std::optional<Tube>, kMemberCount> own{};  // by Member

  bool empty() const {
    if (fallback) return false;
    for (const auto& t : own)
      if (t) return false;
    return true;
  }
  // The tube of member m, or null.
  const Tube* of(Member m) const {
    const auto& t = own[static_cast<int>(m)];
    return t ? &*t : fallback ? &*fallback : nullptr;
  }
};

}  // namespace slasim
