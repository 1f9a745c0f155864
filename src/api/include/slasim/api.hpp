// The facade: the few calls through which the command line, `slasim serve` and (next) a Python
// module read a design and analyse it, so that none of them puts the readers, the checks and the
// writers together itself. It adds no logic of its own: each call is io's reader or writer and
// the core's analysis. Bad input is a slasim::InputError: one line naming the file (or the
// label given), the field path and what is wrong, e.g.
//   "design.json: hardpoints.upper_outer: must be an array of 3 numbers, not a string".
//
// Its target is slasim::api (a layer above io, beside report: docs/architecture.md). Call it
// qualified, slasim::api::analyze(d): the core's slasim::analyze has the same signature.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/design.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/loads_analysis.hpp"
#include "slasim/plausibility.hpp"
#include "slasim/vehicle_analysis.hpp"

namespace slasim::api {

// A design that passed every check a design file must pass (docs/design-file.md), with the
// plausibility warnings it raises: values that are possible but look like a mistake (a 260 in
// wheel, a brake bias of 0.65 %), each a Finding with error == false, its field path and its
// message. Warnings never change a number; the command line prints them, --strict refuses them.
struct CheckedDesign {
  Design design;
  std::vector<Finding> warnings;
};

// A design file by its path; errors name the path.
CheckedDesign readDesign(const std::string& path);

// A design file's content as JSON text; errors name `label` as the file.
CheckedDesign parseDesign(std::string_view text, const std::string& label = "design");

// A Design already parsed, or built in code: its design-file form read back by the same strict
// reader, so that it meets every rule a file does (geometry, ranges, steps); errors name `label`
// as the file. The design returned is the one read back: for a design that came from a reader,
// the same values.
CheckedDesign checkDesign(const Design& design, const std::string& label = "design");

// The core's analysis of a checked design (slasim::analyze): every motion it has, each of which
// may stop short where the linkage binds (MotionResult::complete()).
Analysis analyze(const Design& design, const AnalyzeOptions& options = {});

// Refuses an analysis a motion of which does not reach its whole range, as `slasim analyze`
// does: InputError(label, FIELD, why), FIELD being `heave_range` when the heave sweep binds on
// its travel ("analysis.travel", or the option that set it) or the spring linkage's part to blame.
void requireWholeMotions(const std::string& label, const Design& design, const Analysis& analysis,
                         const std::string& heave_range = "analysis.travel");

// The analysis as `slasim analyze --json` writes it (docs/output-files.md): every number at full
// precision, in the design's own frame, unit and side.
std::string analysisJson(const Design& design, const Analysis& analysis);

// A loads file (`slasim loads --loads FILE`, docs/loads.md) by its path, or its content as JSON
// text labelled `label`: its load cases replace the design's, and its tubes (when it has them)
// the design's. Errors name the path or the label.
void readLoadsFile(const std::string& path, Design& design);
void parseLoadsFile(std::string_view text, const std::string& label, Design& design);

// The member loads of a checked design, as `slasim loads` computes them: the sweeps its cases name (refused
// as `analyze` refuses one that binds) and each load case's equilibrium at each of its positions.
// A design without load cases, or one that binds, is an InputError of `label`; a case whose
// equilibrium fails, of `cases_label` (the file the cases came from) naming the case.
struct MemberLoadsResult {
  Analysis analysis;   // the heave sweep, and the steer and roll sweeps the cases name
  LoadsAnalysis loads;
};
MemberLoadsResult loads(const Design& design, const std::string& label, const std::string& cases_label);

// ---- the whole car ----------------------------------------------------------------------

// Whether a file is a vehicle file (it has `front` or `rear`) rather than a design file.
bool isVehicleFile(const std::string& path);

// A vehicle file that passed every check, with its axles' plausibility warnings (each naming the
// file its field is in).
struct CheckedVehicle {
  VehicleDesign vehicle;
  std::vector<VehicleFinding> warnings;
};
CheckedVehicle readVehicle(const std::string& path);

// Each axle's analysis, the vehicle values and the body motions (slasim::analyzeVehicle).
VehicleAnalysis analyzeVehicle(const VehicleDesign& vehicle);

// The car's own warnings, which need its values (a ride frequency or roll gradient that looks
// like a unit mistake).
std::vector<VehicleFinding> vehicleWarnings(const VehicleDesign& vehicle, const VehicleAnalysis& analysis);

// Refuses a car any motion of which binds, or whose values are undefined (io::requireWholeBodyMotions).
void requireWholeBodyMotions(const VehicleDesign& vehicle, const VehicleAnalysis& analysis);

// The analysis as `slasim analyze CAR.json --json` writes it.
std::string vehicleJson(const VehicleDesign& vehicle, const VehicleAnalysis& analysis);

}  // namespace slasim::api
