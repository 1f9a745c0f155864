// Analysis results as files: JSON (docs/output-files.md, full precision) and CSV (one row per
// position of a motion), and designs in the design-file format.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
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

// The analysis as `analyze --json` holds it, in columns: what the JSON writer writes entry by
// entry and the Python module hands over a column at a time (one array per metric). Every number
// is the JSON's: in the design's frame, unit and side, -0 as 0, NaN where the JSON has null. The
// names are the JSON's keys, in its order.
struct NamedValue {
  std::string_view name;  // static storage (the registry's names, summaryKey's keys)
  double value;
};

// One [x, y, z] per position, or null (an instant centre at infinity).
struct PointColumn {
  std::vector<double> xyz;             // 3 per position
  std::vector<unsigned char> defined;  // 0: null at that position
};

struct MotionColumns {
  std::string_view key;  // "sweep", "steer", "roll"
  std::size_t size = 0;  // positions
  // The variable ("travel", ...), then each metric: `size` numbers each, column after column
  // (column j is values[j * size] to values[(j + 1) * size - 1]).
  std::vector<std::string_view> names;
  std::vector<double> values;
  bool instant_centres = false;  // it writes "fvic" and "svic"
  PointColumn fvic, svic;
  // With points: the moving points' names (the same at every position) and their [x, y, z],
  // position after position (size x point_names.size() x 3).
  bool points = false;
  std::vector<std::string_view> point_names;
  std::vector<double> point_xyz;
};

struct CorneringColumns {
  double travel, roll_angle, lateral, height;  // lateral and height NaN where undefined
};

struct AnalysisColumns {
  std::string name;
  std::string_view units, frame, side;
  std::vector<NamedValue> statics;
  PointColumn static_fvic, static_svic;  // one position
  std::vector<NamedValue> summary;  // the names summaryKey's static storage
  std::vector<MotionColumns> motions;  // in the analysis's order
  std::vector<CorneringColumns> cornering_roll_center;
};

// `points` false leaves every motion's points out (points stays false).
AnalysisColumns analysisColumns(const Design& design, const Analysis& analysis, bool points = true);
nlohmann::ordered_json analysisToJson(const AnalysisColumns& columns);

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
