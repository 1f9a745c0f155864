#include "slasim/api.hpp"

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/loads_reader.hpp"
#include "slasim/io/motion_limits.hpp"

namespace slasim::api {

namespace {

// The reader has refused every finding that is an error; what is left are the warnings.
CheckedDesign withWarnings(Design design) {
  std::vector<Finding> warnings;
  for (Finding& f : checkPlausibility(design))
    if (!f.error) warnings.push_back(std::move(f));
  return {std::move(design), std::move(warnings)};
}

}  // namespace

CheckedDesign readDesign(const std::string& path) { return withWarnings(io::readDesign(path)); }

CheckedDesign parseDesign(std::string_view text, const std::string& label) {
  return withWarnings(io::parseDesign(std::string(text), label));
}

CheckedDesign checkDesign(const Design& design, const std::string& label) {
  return withWarnings(io::designFromJson(io::designToJson(design), label));
}

Analysis analyze(const Design& design, const AnalyzeOptions& options) { return slasim::analyze(design, options); }

void requireWholeMotions(const std::string& label, const Design& design, const Analysis& analysis, const std::string& heave_range) {
  io::requireWholeMotions(label, design, analysis, heave_range);
}

std::string analysisJson(const Design& design, const Analysis& analysis) { return io::analysisJson(design, analysis); }

void readLoadsFile(const std::string& path, Design& design) { io::readLoadsFile(path, design); }

void parseLoadsFile(std::string_view text, const std::string& label, Design& design) {
  io::parseLoadsFile(std::string(text), label, design);
}

MemberLoadsResult loads(const Design& design, const std::string& label, const std::string& cases_label) {
  if (design.loads.empty())
    throw InputError(label, "loads", "the design has no load cases: give a loads block (docs/loads.md) or --loads FILE");
  AnalyzeOptions options;
  options.motions = kHeave;
  MemberLoadsResult r;
  r.analysis = api::analyze(design, options);
  requireWholeMotions(label, design, r.analysis);
  r.loads = io::loadsOf(cases_label, design, r.analysis);
  return r;
}

}  // namespace slasim::api
