// The optimizer's result as a JSON file.
#pragma once

#include <string>

#include "slasim/optimize.hpp"

namespace slasim::io {

std::string optimizeResultJson(const Problem& problem, const OptimizeResult& result, const std::string& mode,
                               unsigned seed);

// A Pareto front: {"pareto": {"a", "b", "a_min", "a_max", "points": [{"a", "b", "met", "design"}]}, "stages"}.
std::string paretoJson(const Problem& problem, const ParetoFront& front);
// One row per point: A, B, met, then every variable.
std::string paretoCsv(const Problem& problem, const ParetoFront& front);

}  // namespace slasim::io
