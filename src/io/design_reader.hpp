// Reads a design file (SPEC §2) into a Design, or throws InputError naming file and field.
#pragma once

#include <string>

#include "slasim/design.hpp"

namespace slasim::io {

Design readDesign(const std::string& path);
Design parseDesign(const std::string& text, const std::string& path);

// Default total travel: the seed's 4 in, in the design's unit.
double defaultTravel(Units units);

}  // namespace slasim::io
