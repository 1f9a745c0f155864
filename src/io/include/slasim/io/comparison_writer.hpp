// A comparison of two designs as files: JSON (every row, full precision) and CSV.
#pragma once

#include <string>

#include "slasim/comparison.hpp"

namespace slasim::io {

// The two designs as the files they were read from (`file`) and their names.
struct ComparedDesigns {
  std::string a_file, b_file;
  const Design* a;
  const Design* b;
};

std::string comparisonJson(const ComparedDesigns& designs, const Comparison& comparison);
std::string comparisonCsv(const Comparison& comparison);

// "hard_point", "static", "summary": as in the JSON and CSV.
std::string_view sectionName(ComparisonSection section);

}  // namespace slasim::io
