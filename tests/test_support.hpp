// Shared helpers of the tests: the shipped examples, analysed.
#pragma once

#include <string>

#include "io/design_reader.hpp"
#include "slasim/analysis.hpp"

namespace slasim::test {

inline std::string examplePath(const std::string& name) {
  return std::string(SLASIM_SOURCE_DIR) + "/examples/" + name + ".json";
}

inline Design example(const std::string& name) { return io::readDesign(examplePath(name)); }

inline Analysis analyzeDesign(const Design& d) { return analyze(d); }

// The sweep position at `travel` (the sweeps of the examples hit it exactly).
inline const SweepPosition& at(const Analysis& a, double travel) {
  for (const SweepPosition& p : a.heave.sweep.positions)
    if (std::abs(p.at - travel) < 1e-9) return p;
  throw std::runtime_error("no sweep position at that travel");
}

}  // namespace slasim::test
