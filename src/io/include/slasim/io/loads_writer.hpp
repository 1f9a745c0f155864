// The loads of a design as files (docs/loads.md): JSON (per case, per position, every member,
// joint and reaction; the worst of each member) and CSV (one row per case and position), in the
// design's own frame, units and side.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "slasim/design.hpp"
#include "slasim/loads_analysis.hpp"

namespace slasim::io {

// The unit of a force, a moment and a stress in a design's unit system: lbf, lbf·in, psi or N,
// N·mm, N/mm².
std::string forceUnit(Units u);
std::string momentUnit(Units u);
std::string stressUnit(Units u);

// The names of the joints on the knuckle and of the rigid arm's pivots, as the files write them.
// A rod or direct spring on the upright adds "rod_outer" or "spring_outer".
std::string uprightJointName(const Design& d);
std::string pivotName(const LoadsAnalysis& a, const MemberLoads<double>& l, bool front);

nlohmann::ordered_json loadsToJson(const Design& design, const LoadsAnalysis& loads);
std::string loadsJson(const Design& design, const LoadsAnalysis& loads);
std::string loadsCsv(const Design& design, const LoadsAnalysis& loads);

}  // namespace slasim::io
