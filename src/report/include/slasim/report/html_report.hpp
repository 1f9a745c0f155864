// Self-contained HTML reports: inline SVG and CSS, no scripts, no network, printable. The
// documents are well-formed XHTML.
#pragma once

#include <string>

#include "slasim/analysis.hpp"
#include "slasim/comparison.hpp"
#include "slasim/optimize.hpp"
#include "slasim/studies.hpp"

namespace slasim {
struct LoadsAnalysis;  // loads_analysis.hpp
struct VehicleDesign;  // vehicle_design.hpp
struct VehicleAnalysis;  // vehicle_analysis.hpp
}  // namespace slasim

namespace slasim::report {

std::string analysisReport(const Design& design, const Analysis& analysis);

std::string optimizeReport(const Problem& problem, const OptimizeResult& result, const Analysis& start, const Analysis& end);

// Two designs side by side: the comparison's tables (differences marked), both front views, and
// every plot with A grey and dashed under B. `a_label` and `b_label` name them in legends.
std::string compareReport(const Design& a_design, const Analysis& a, const std::string& a_label, const Design& b_design,
                          const Analysis& b, const std::string& b_label, const Comparison& comparison);

std::string paretoReport(const Problem& problem, const ParetoFront& front);

// The loads in the members (slasim loads): each member's peak force per case, its force against
// wheel travel with one curve per case, and per case the corner in the front view at the position
// of its largest member force, each member coloured by tension (red) or compression (blue).
std::string loadsReport(const Design& design, const Analysis& analysis, const LoadsAnalysis& loads);

// The whole car: its values at ride height, both axles' heave curves overlaid, and each wheel's
// travel, camber and toe through the body's heave, pitch and roll.
std::string vehicleReport(const VehicleDesign& vehicle, const VehicleAnalysis& analysis);

std::string sensitivityReport(const Design& design, const Sensitivity& sensitivity);

// One plot per statistic against the scanned coordinate, the design's value marked; rows that
// cannot be evaluated are gaps in the curves and listed with their reason.
std::string scanReport(const Design& design, const std::vector<StatisticRef>& statistics, const std::string& coordinate,
                       double design_value, const std::vector<ScanRow>& rows);

std::string toleranceReport(const Design& design, const std::vector<StatisticRef>& statistics, const ToleranceSpec& spec,
                            double tolerance, const ToleranceResult& result);

}  // namespace slasim::report
