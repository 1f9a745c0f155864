#include "slasim/comparison.hpp"

#include <cmath>

#include "slasim/frame.hpp"
#include "slasim/geometry.hpp"
#include "slasim/metric_info.hpp"

namespace slasim {

namespace {

// A hard point of `d` as A's design file would write it: on A's axes and on A's side. The core
// holds every design as its left corner, so a corner and its mirror image (the same corner
// given as a right-hand one) have the same points here, and compare equal.
Vec3<double> asA(const Design& a, const Design& d, HardPoint p) {
  const Vec3<double> core = d.hardpoints[p];
  return fromSlasim(a.frame, a.side == Side::Right ? mirrored(core) : core);
}

// Whether the design has the point: given in its file, or its contact patch derived.
bool hasPoint(const Design& d, HardPoint p) { return d.points.has(p) || p == HardPoint::ContactPatch; }

}  // namespace

bool ComparisonRow::differs() const {
  if (a.has_value() != b.has_value()) return true;
  if (!a) return false;
  return !(std::abs(*b - *a) <= 1e-9 * (1.0 + std::abs(*a)));
}

std::optional<double> ComparisonRow::difference() const {
  if (!a || !b) return std::nullopt;
  return *b - *a;
}

std::size_t Comparison::differing() const {
  std::size_t n = 0;
  for (const ComparisonRow& r : rows) n += r.differs();
  return n;
}

Comparison compare(const Design& da, const Analysis& a, const Design& db, const Analysis& b) {
  Comparison c;
  const std::string length(name(da.units));
  static const char* kAxes = "xyz";
  for (int i = 0; i < kHardPointCount; ++i) {
    const HardPoint p = static_cast<HardPoint>(i);
    const bool in_a = hasPoint(da, p), in_b = hasPoint(db, p);
    if (!in_a && !in_b) continue;
    const Vec3<double> pa = asA(da, da, p), pb = asA(da, db, p);
    for (int axis = 0; axis < 3; ++axis) {
      const std::string coordinate = std::string(kHardPointNames[i]) + "." + kAxes[axis];
      c.rows.push_back({ComparisonSection::HardPoint, coordinate, coordinate, length,
                        in_a ? std::optional<double>(pa[axis]) : std::nullopt,
                        in_b ? std::optional<double>(pb[axis]) : std::nullopt});
    }
  }
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric m = static_cast<Metric>(i);
    const bool in_a = applies(m, Motion::Heave, da), in_b = applies(m, Motion::Heave, db);
    if (!in_a && !in_b) continue;
    auto value = [m](bool applies_to, const Analysis& x) {
      return applies_to && x.ride().has(m) ? std::optional<double>(x.ride()[m]) : std::nullopt;
    };
    c.rows.push_back({ComparisonSection::Static, std::string(info(m).name), std::string(info(m).label),
                      unitName(info(m).quantity, da.units), value(in_a, a), value(in_b, b)});
  }
  // Summary numbers: A's in its order, then those only B has.
  const std::vector<SummaryItem> sa = summaryItems(da, a), sb = summaryItems(db, b);
  auto find = [](const std::vector<SummaryItem>& items, const std::string& key) -> const SummaryItem* {
    for (const SummaryItem& s : items)
      if (s.name == key) return &s;
    return nullptr;
  };
  for (const SummaryItem& s : sa) {
    const SummaryItem* other = find(sb, s.name);
    c.rows.push_back({ComparisonSection::Summary, s.name, s.label, s.unit, s.value, other ? other->value : std::nullopt});
  }
  for (const SummaryItem& s : sb)
    if (!find(sa, s.name)) c.rows.push_back({ComparisonSection::Summary, s.name, s.label, s.unit, std::nullopt, s.value});
  return c;
}

}  // namespace slasim
