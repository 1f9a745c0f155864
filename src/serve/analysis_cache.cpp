#include "slasim/serve/analysis_cache.hpp"

#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>

#include "slasim/api.hpp"

namespace slasim::serve {

namespace {

// Every value of a Design, in a fixed order, handed to `f` one at a time: f(a.x) to hash one
// design, f(a.x, b.x) to compare two. A member added to Design (or to the structs it holds)
// must be added here too: tests/serve_cache_test.cpp changes every value of the design-file
// form of the examples (and of the forms they do not use) and fails when one is missed. A few
// values follow from others (the wheel's form and the spring linkage's kind from the points
// given); they are here all the same, so that no one has to know which.
template <typename F, typename... D>
void eachValue(F&& f, const D&... d) {
  f(d.name...);
  f(d.description...);
  f(d.units...);
  f(d.frame...);
  f(d.side...);
  f(d.layout.suspension...);
  for (int i = 0; i < kHardPointCount; ++i) {
    const HardPoint p = static_cast<HardPoint>(i);
    f(d.points.has(p)...);
    for (int axis = 0; axis < 3; ++axis) f(d.hardpoints[p][axis]...);
  }
  f(d.layout.wheel.form...);
  f(d.layout.wheel.static_camber...);
  f(d.layout.wheel.static_toe...);
  f(d.layout.actuation.kind...);
  f(d.layout.actuation.body...);
  f(d.layout.actuation.bar...);
  f(d.layout.actuation.rate...);
  f(d.layout.actuation.preload...);
  f(d.layout.actuation.bar_rate...);
  f(d.vehicle.axle...);
  f(d.vehicle.wheelbase...);
  f(d.vehicle.cg_height...);
  f(d.vehicle.brake_bias_front...);
  f(d.vehicle.brakes...);
  f(d.vehicle.drive...);
  f(d.vehicle.rim_radius...);
  f(d.analysis.travel...);
  f(d.analysis.steps...);
  f(d.analysis.roll...);
  f(d.analysis.roll_steps...);
  f(d.steering.has_value()...);
  if ((d.steering.has_value() && ...)) {
    f(d.steering->rack_travel...);
    f(d.steering->steps...);
    f(d.steering->c_factor...);
  }
  const std::size_t cases[] = {d.loads.size()...};
  bool same_count = true;
  for (std::size_t n : cases) same_count = same_count && n == cases[0];
  f(static_cast<int>(d.loads.size())...);
  if (same_count)
    for (std::size_t i = 0; i < cases[0]; ++i) {
      f(d.loads[i].name...);
      for (int axis = 0; axis < 3; ++axis) {
        f(d.loads[i].force[axis]...);
        f(d.loads[i].moment[axis]...);
      }
    }
  for (int m = -1; m < kMemberCount; ++m) {
    const auto tube = [m](const Design& x) -> const std::optional<Tube>& { return m < 0 ? x.tubes.fallback : x.tubes.own[m]; };
    f(tube(d).has_value()...);
    if ((tube(d).has_value() && ...)) {
      f(tube(d)->od...);
      f(tube(d)->wall...);
      f(tube(d)->modulus...);
      f(tube(d)->yield...);
    }
  }
}

struct Equal {
  bool same = true;
  template <typename T>
  void operator()(const T& a, const T& b) {
    same = same && a == b;  // doubles: -0 == 0, as the hash has it
  }
};

// FNV-1a over the values' bits.
struct Hash {
  std::uint64_t h = 14695981039346656037ull;
  void mix(std::uint64_t v) {
    for (int i = 0; i < 8; ++i, v >>= 8) h = (h ^ (v & 0xff)) * 1099511628211ull;
  }
  void operator()(double x) {
    if (x == 0.0) x = 0.0;  // -0 hashes as 0
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    mix(bits);
  }
  void operator()(const std::string& s) { mix(std::hash<std::string>{}(s)); }
  void operator()(bool b) { mix(b ? 1 : 0); }
  void operator()(int i) { mix(static_cast<std::uint64_t>(static_cast<std::int64_t>(i))); }
  template <typename E, typename = std::enable_if_t<std::is_enum_v<E>>>
  void operator()(E e) {
    mix(static_cast<std::uint64_t>(e));
  }
  void operator()(const std::optional<double>& x) {
    mix(x.has_value());
    if (x) (*this)(*x);
  }
};

}  // namespace

bool sameDesign(const Design& a, const Design& b) {
  Equal equal;
  eachValue(equal, a, b);
  return equal.same;
}

std::size_t designHash(const Design& d) {
  Hash hash;
  eachValue(hash, d);
  return static_cast<std::size_t>(hash.h);
}

AnalysisCache::AnalysisCache(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

std::shared_ptr<const Analysed> AnalysisCache::find(const Design& design, std::size_t hash) const {
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->hash != hash || !sameDesign(it->value->design, design)) continue;
    entries_.splice(entries_.begin(), entries_, it);  // now the most recently used
    return entries_.front().value;
  }
  return nullptr;
}

std::shared_ptr<const Analysed> AnalysisCache::analysisOf(const Design& design) const {
  const std::size_t hash = designHash(design);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto kept = find(design, hash)) {
      ++hits_;
      return kept;
    }
  }
  auto made = std::make_shared<const Analysed>(Analysed{design, api::analyze(design)});
  std::lock_guard<std::mutex> lock(mutex_);
  ++misses_;
  if (auto kept = find(design, hash)) return kept;  // another request analysed it meanwhile
  entries_.push_front({hash, made});
  if (entries_.size() > capacity_) entries_.pop_back();
  return made;
}

std::size_t AnalysisCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

std::size_t AnalysisCache::misses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return misses_;
}

}  // namespace slasim::serve
