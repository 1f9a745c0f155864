// Reads a design file (docs/design-file.md) into a Design, or throws InputError naming the file
// and the field.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "slasim/design.hpp"

namespace slasim::io {

Design readDesign(const std::string& path);
Design parseDesign(const std::string& text, const std::string& path);
// A design already parsed (a member of a request body that was read whole, duplicate keys and
// nesting checked): errors name `label` as the file.
Design designFromJson(const nlohmann::json& j, const std::string& label);

// What a vehicle file gives its axles (its `vehicle` block): an axle may leave them out, and one
// that repeats one with another value is refused, naming both places.
struct CarValues {
  double wheelbase = 0.0;
  double cg_height = 0.0;
  std::optional<double> brake_bias_front;
  std::string file;  // the vehicle file, named in those errors
};

// An axle of a vehicle file: `j` read from `file`, its fields under `root_path` ("front" for an
// inline axle; "" for an axle file of its own).
Design axleDesignFrom(const nlohmann::json& j, const std::string& file, const std::string& root_path, const CarValues& car);

// Default total travel: the seed's 4 in, in the design's unit.
double defaultTravel(Units units);

// Where a hard point sits in the design file: "hardpoints.upper_outer", "actuation.rod.outer".
std::string designField(HardPoint p);

}  // namespace slasim::io
