// Reads a design file (docs/design-file.md) into a Design, or throws InputError naming the file
// and the field.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "slasim/design.hpp"

namespace slasim::io {

Design readDesign(const std::string& path);
Design parseDesign(const std::string& text, const std::string& path);
// A design already parsed (a member of a request body that was read whole, duplicate keys and
// nesting checked): errors name `label` as the file.
Design designFromJson(const nlohmann::json& j, const std::string& label);

// Default total travel: the seed's 4 in, in the design's unit.
double defaultTravel(Units units);

// Where a hard point sits in the design file: "hardpoints.upper_outer", "actuation.rod.outer".
std::string designField(HardPoint p);

}  // namespace slasim::io
