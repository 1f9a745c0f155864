// The analyses `slasim serve` has made lately, kept by the design's values: the page sends the
// same reference with every edit, and the same design again when only its targets change or a
// report follows the plots, and each is analysed once while it is kept.
#pragma once

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>

#include "slasim/analysis.hpp"
#include "slasim/design.hpp"

namespace slasim::serve {

// Whether two designs hold the same values: every member of a Design (name, units, frame, side,
// every hard point and which points it gives, the wheel and spring layout, the vehicle, the
// analysis and steering settings), numbers compared exactly as doubles (-0 equal to 0).
bool sameDesign(const Design& a, const Design& b);
// A hash of those values: equal for designs that sameDesign() finds the same.
std::size_t designHash(const Design& d);

struct Analysed {
  Design design;
  Analysis analysis;
};

class AnalysisCache {
 public:
  explicit AnalysisCache(std::size_t capacity = 4);

  // The analysis of `design` (slasim::api::analyze, default options): the kept one when a design
  // with the same values was analysed lately, else a new one, which is kept in place of the one
  // used least recently. Safe to call from several threads; an analysis runs outside the lock.
  std::shared_ptr<const Analysed> analysisOf(const Design& design) const;

  std::size_t hits() const;    // analyses answered from the cache
  std::size_t misses() const;  // analyses made

 private:
  struct Entry {
    std::size_t hash;
    std::shared_ptr<const Analysed> value;
  };
  std::shared_ptr<const Analysed> find(const Design& design, std::size_t hash) const;  // under the lock

  std::size_t capacity_;
  mutable std::mutex mutex_;
  mutable std::list<Entry> entries_;  // the most recently used first
  mutable std::size_t hits_ = 0, misses_ = 0;
};

}  // namespace slasim::serve
