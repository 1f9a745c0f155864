// slasim compare A.json B.json [--json OUT] [--csv OUT] [--report OUT]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "design_loading.hpp"
#include "summary_printer.hpp"
#include "slasim/io/comparison_writer.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/motion_limits.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/report/html_report.hpp"
#include "slasim/analysis.hpp"
#include "slasim/comparison.hpp"

namespace slasim::cli {

namespace {

struct CompareArgs {
  std::string a, b;
  std::string json, csv, report;
  bool strict = false;
};

// The design analysed over its whole travel, rack and roll, or the error `analyze` would give.
Analysis analyseWhole(const std::string& path, const Design& design) {
  Analysis a = analyze(design);
  io::requireWholeMotions(path, design, a, "analysis.travel");
  return a;
}

// Percentages with two decimals, everything else with four.
std::string number(const std::optional<double>& v, const std::string& unit) { return formatNumber(v, unit == "%" ? 2 : 4); }

void printSection(std::FILE* out, const Comparison& c, ComparisonSection section, const std::string& title, bool only_differing) {
  std::size_t shown = 0, total = 0, width = 24;
  for (const ComparisonRow& r : c.rows)
    if (r.section == section) {
      ++total;
      width = std::max(width, r.label.size() + 2);
    }
  fmt::print(out, "\n{}\n  {:<{}}{:>12}{:>12}{:>12}\n", title, "", width, "A", "B", "B - A");
  for (const ComparisonRow& r : c.rows) {
    if (r.section != section || (only_differing && !r.differs())) continue;
    ++shown;
    fmt::print(out, "  {:<{}}{:>12}{:>12}{:>12} {}{}\n", r.label, width, number(r.a, r.unit), number(r.b, r.unit), number(r.difference(), r.unit),
               r.unit, r.differs() ? "" : "  (same)");
  }
  if (only_differing) fmt::print(out, "  {} of {} coordinates differ{}\n", shown, total, shown == 0 ? "" : " (the others are equal)");
}

int runCompare(const CompareArgs& o) {
  const Design a_design = loadDesign(o.a, o.strict);
  const Design b_design = loadDesign(o.b, o.strict);
  if (a_design.units != b_design.units)
    throw io::InputError(o.b, "units", fmt::format("is {}, but {} is in {}: compare needs both designs in one length unit",
                                                   name(b_design.units), o.a, name(a_design.units)));
  io::checkOutputs(givenOutputs({&o.json, &o.csv, &o.report}), {o.a, o.b});
  const Analysis a = analyseWhole(o.a, a_design);
  const Analysis b = analyseWhole(o.b, b_design);
  const Comparison c = compare(a_design, a, b_design, b);
  const std::string a_label = std::filesystem::path(o.a).filename().string(), b_label = std::filesystem::path(o.b).filename().string();

  io::Outputs outputs;
  const io::ComparedDesigns designs{o.a, o.b, &a_design, &b_design};
  if (!o.json.empty()) outputs.emplace_back(o.json, io::comparisonJson(designs, c));
  if (!o.csv.empty()) outputs.emplace_back(o.csv, io::comparisonCsv(c));
  if (!o.report.empty()) outputs.emplace_back(o.report, report::compareReport(a_design, a, a_label, b_design, b, b_label, c));
  io::writeOutputs(outputs, {o.a, o.b});

  std::FILE* out = io::writesToStdout(outputs) ? stderr : stdout;
  fmt::print(out, "A: {} ({})\nB: {} ({})\n", o.a, a_design.name, o.b, b_design.name);
  fmt::print(out, "lengths in {}, angles in deg (ISO 8855 signs); hard points on A's axes ({}) and side ({})\n", name(a_design.units),
             name(a_design.frame), name(a_design.side));
  printSection(out, c, ComparisonSection::HardPoint, "Hard points", true);
  printSection(out, c, ComparisonSection::Static, "Static values at ride height", false);
  printSection(out, c, ComparisonSection::Summary, "Gains and coefficients (exact derivatives)", false);
  const std::size_t differing = c.differing();
  if (differing == 0) fmt::print(out, "\nNo differences: all {} values are equal (to 1e-9 relative).\n", c.rows.size());
  else fmt::print(out, "\n{} of {} values differ.\n", differing, c.rows.size());
  printWritten(out, outputs);
  return kExitOk;
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
  auto o = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Analyse two designs and set them side by side: the hard points that differ, every static value at ride\n"
      "height and every gain and coefficient, A, B and B - A with units (docs/output-files.md). Both designs\n"
      "must use one length unit; frames and sides may differ.");
  sub->add_option("A", o->a, "the first design file (the reference: grey in the plots)")->required();
  sub->add_option("B", o->b, "the second design file")->required();
  addOutputOption(*sub, "--json", o->json, "write every row of the comparison (full precision) to this file; - for standard output");
  addOutputOption(*sub, "--csv", o->csv, "write the comparison as CSV: section, name, unit, A, B, B - A, differs");
  addOutputOption(*sub, "--report", o->report, "write a self-contained HTML report: the tables and every plot of both designs overlaid");
  addStrictFlag(*sub, o->strict);
  return {sub, [o] { return runCompare(*o); }};
}

}  // namespace slasim::cli
