// Console presentation of results: readable tables with units.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/design.hpp"

namespace slasim::cli {

// The static values, gains, ranges, roll and steering summaries and a short sweep table.
void printAnalysisSummary(std::FILE* out, const Design& design, const Analysis& analysis, double rack = 0.0);

// A value for a console table: at least `decimals` decimals, three significant digits for a
// small one (io::fixedText); "n/a" when absent, and no "-0.000".
std::string formatNumber(const std::optional<double>& v, int decimals);

// "wrote PATH" for each output, after a blank line (nothing when there are none).
void printWritten(std::FILE* out, const std::vector<std::pair<std::string, std::string>>& outputs);

}  // namespace slasim::cli
