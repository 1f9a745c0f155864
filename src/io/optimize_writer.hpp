// The optimizer's result as a JSON file.
#pragma once

#include <string>

#include "slasim/optimize.hpp"

namespace slasim::io {

std::string optimizeResultJson(const Problem& problem, const OptimizeResult& result, const std::string& mode,
                               unsigned seed);

}  // namespace slasim::io
