// Inputs of the studies: statistic lists from the command line, per-point tolerance files.
#pragma once

#include <string>
#include <vector>

#include "slasim/studies.hpp"

namespace slasim::io {

// "camber.gain,toe.max_abs_change" -> statistics; errors name `option` ("--metrics").
std::vector<StatisticRef> parseStatisticList(const std::string& list, const Design& design, const std::string& option);

// Tolerances per coordinate (in the order of allCoordinates()): `all` everywhere, overridden
// per point by a file of the form
// {"upper_outer": 0.005, "tie_rod_inner": [0.001, 0.001, 0.003]} (axes in the design's frame).
// Each tolerance must lie in [0, largest] (a tolerance larger than the wheel is a typo).
std::array<double, kCoordinateCount> readTolerances(double all, const std::string& per_point_path, double largest);

}  // namespace slasim::io
