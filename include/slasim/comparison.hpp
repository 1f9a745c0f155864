// Two analysed designs side by side: every hard-point coordinate, static value and summary
// number of each, and which differ. `slasim compare` prints, writes and plots this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/design.hpp"

namespace slasim {

enum class ComparisonSection { HardPoint, Static, Summary };

struct ComparisonRow {
  ComparisonSection section;
  std::string name;   // "upper_outer.y", "camber", "camber_gain": as in the JSON outputs
  std::string label;  // for people
  std::string unit;
  std::optional<double> a, b;  // empty: the design has no such value (null)

  // Equal to 1e-9 relative to 1 + |a|, or both absent: what "no difference" means.
  bool differs() const;
  std::optional<double> difference() const;  // b - a, when both exist
};

struct Comparison {
  std::vector<ComparisonRow> rows;
  std::size_t differing() const;
};

// Hard points on A's axes and A's side (so a mirrored corner compares equal; both designs must
// share the unit), the heave metrics at ride height, and every summary number of either design.
Comparison compare(const Design& a_design, const Analysis& a, const Design& b_design, const Analysis& b);

}  // namespace slasim
