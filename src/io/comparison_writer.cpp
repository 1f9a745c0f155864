#include "slasim/io/comparison_writer.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"

namespace slasim::io {

using json = nlohmann::ordered_json;

namespace {

// A number for the CSV, full precision; empty where the design has no such value. Names and
// units never hold a comma, so no field needs quoting.
std::string csvNumber(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

}  // namespace

std::string_view sectionName(ComparisonSection section) {
  switch (section) {
    case ComparisonSection::HardPoint: return "hard_point";
    case ComparisonSection::Static: return "static";
    case ComparisonSection::Summary: break;
  }
  return "summary";
}

std::string comparisonJson(const ComparedDesigns& d, const Comparison& c) {
  json rows = json::array();
  for (const ComparisonRow& r : c.rows)
    rows.push_back({{"section", std::string(sectionName(r.section))},
                    {"name", r.name},
                    {"label", r.label},
                    {"unit", r.unit},
                    {"a", jsonNumber(r.a)},
                    {"b", jsonNumber(r.b)},
                    {"difference", jsonNumber(r.difference())},
                    {"differs", r.differs()}});
  const json out = {{"a", {{"file", d.a_file}, {"name", d.a->name}}},
                    {"b", {{"file", d.b_file}, {"name", d.b->name}}},
                    {"units", std::string(name(d.a->units))},
                    {"frame", std::string(name(d.a->frame))},
                    {"differing", c.differing()},
                    {"rows", rows}};
  return jsonText(out);
}

std::string comparisonCsv(const Comparison& c) {
  std::string out = "section,name,unit,a,b,difference,differs\n";
  for (const ComparisonRow& r : c.rows)
    out += fmt::format("{},{},{},{},{},{},{}\n", sectionName(r.section), r.name, r.unit, csvNumber(r.a), csvNumber(r.b),
                       csvNumber(r.difference()), r.differs() ? "yes" : "no");
  return out;
}

}  // namespace slasim::io
