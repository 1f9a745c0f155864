// Analysis results as files: JSON (docs/output-files.md, full precision) and CSV (one row per
// position of a motion), and designs in the design-file format.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slasim/analysis.hpp"
#include "slasim/design.hpp"

namespace slasim::io {

// Writes core (slasim frame, left corner) points as [x, y, z] in a design's own frame and side.
class PointWriter {
 public:
  explicit PointWriter(const Design& d) : frame_(d.frame), side_(d.side) {}
  nlohmann::ordered_json operator()(const Vec3<double>& slasim_point) const;

 private:
  Frame frame_;
  Side side_;
};

// A number for a JSON document: NaN and infinities (a metric undefined there) as null, -0 as 0.
nlohmann::ordered_json jsonNumber(double x);
// ... and an absent value (undefined, or a design without it) as null too.
nlohmann::ordered_json jsonNumber(const std::optional<double>& x);

// JSON text of a document: two-space indented, any invalid UTF-8 in strings replaced.
std::string jsonText(const nlohmann::ordered_json& j);

nlohmann::ordered_json analysisToJson(const Design& design, const Analysis& analysis);
std::string analysisJson(const Design& design, const Analysis& analysis);
// The heave sweep as CSV; motionCsv() for any motion (steer, roll): its variable and every
// metric it has, with units in the header.
std::string analysisCsv(const Design& design, const Analysis& analysis);
std::string motionCsv(const Design& design, const MotionResult& motion);
// The metrics a motion's entries list for a design (the JSON keys and CSV columns of its sweep).
std::vector<Metric> motionColumns(Motion motion, const Design& design);

// The registry as JSON for the page (GET /api/metadata): every quantity with its unit in each
// design unit, every motion, metric and summary value with its words, unit kind and units, in
// the registry's order (docs/serve-api.md).
nlohmann::ordered_json metadataToJson();

// The design in the design-file format, in its own frame, unit and side.
nlohmann::ordered_json designToJson(const Design& design);
// The same as text laid out like the shipped examples: one line per hard point, full precision.
std::string designFileText(const Design& design);

}  // namespace slasim::io
