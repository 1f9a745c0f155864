// Analysis results as files: JSON (SPEC §7, full precision) and CSV (one row per position).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "slasim/analysis.hpp"
#include "slasim/design.hpp"

namespace slasim::io {

// The unit of a metric in a design's length unit: "deg", "in", "mm" or "%".
std::string unitOf(Quantity q, Units units);
// The unit of a statistic of that metric: the metric's, or per length of travel ("deg/in").
std::string unitOf(Quantity q, Statistic s, Units units);

nlohmann::ordered_json analysisToJson(const Design& design, const Analysis& analysis);
std::string analysisJson(const Design& design, const Analysis& analysis);
std::string analysisCsv(const Design& design, const Analysis& analysis);

// The design in the design-file format (SPEC §2), in its own frame and unit.
nlohmann::ordered_json designToJson(const Design& design);
// The same as text laid out like the shipped examples: one line per hard point, full precision.
std::string designFileText(const Design& design);

}  // namespace slasim::io
