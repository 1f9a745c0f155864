#include "slasim/api.hpp"

#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/loads_reader.hpp"
#include "slasim/io/motion_limits.hpp"
#include "slasim/io/vehicle_reader.hpp"
#include "slasim/io/vehicle_writer.hpp"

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
  options.motions = kHeave;  // and the sweeps the cases name
  for (const LoadCase& c : design.loads) options.motions |= bitOf(c.motion);
  MemberLoadsResult r;
  r.analysis = api::analyze(design, options);
  requireWholeMotions(label, design, r.analysis);
  r.loads = io::loadsOf(cases_label, design, r.analysis);
  return r;
}

bool isVehicleFile(const std::string& path) { return io::isVehicleFile(path); }

CheckedVehicle readVehicle(const std::string& path) {
  CheckedVehicle out{io::readVehicle(path), {}};
  for (Axle axle : {Axle::Front, Axle::Rear}) {
    const AxleSource& source = out.vehicle.source(axle);
    for (Finding& f : checkPlausibility(out.vehicle.axle(axle)))
      if (!f.error) out.warnings.push_back({source.file, source.prefix + f.field, std::move(f.message)});
  }
  return out;
}

VehicleAnalysis analyzeVehicle(const VehicleDesign& vehicle) { return slasim::analyzeVehicle(vehicle); }

std::vector<VehicleFinding> vehicleWarnings(const VehicleDesign& vehicle, const VehicleAnalysis& analysis) {
  if (!analysis.values) return {};
  return checkVehiclePlausibility(vehicle, *analysis.values);
}

void requireWholeBodyMotions(const VehicleDesign& vehicle, const VehicleAnalysis& analysis) {
  io::requireWholeBodyMotions(vehicle, analysis);
}

std::string vehicleJson(const VehicleDesign& vehicle, const VehicleAnalysis& analysis) { return io::vehicleJson(vehicle, analysis); }

}  // namespace slasim::api
