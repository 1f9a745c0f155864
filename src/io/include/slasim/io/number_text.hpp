// Numbers written for people (console tables, reports): a fixed number of decimals, more for a
// small value, so that a millimetre design's gains read as well as an inch design's.
#pragma once

#include <string>

namespace slasim::io {

// `v` with at least `min_decimals` decimals, and as many more (up to 8) as a value below 0.1 in
// size needs to keep three significant digits: -0.0276 deg/mm (not -0.028), -0.00160 deg/mm (not
// -0.002); 1.2213 with 3 decimals stays 1.221. A value smaller than 1e-9 in size is round-off
// and prints as zero, and zero never prints as "-0.000". Not finite: "n/a".
std::string fixedText(double v, int min_decimals);

}  // namespace slasim::io
