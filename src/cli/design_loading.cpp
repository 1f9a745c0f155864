#include "design_loading.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/plausibility.hpp"

namespace slasim::cli {

void addStrictFlag(CLI::App& sub, bool& strict) {
  sub.add_flag("--strict", strict, "treat the design's plausibility warnings (suspicious sizes, a brake bias of 0.65, ...) as errors");
}

Design loadDesign(const std::string& path, bool strict, const std::vector<DesignOverride>& overrides) {
  Design d = io::readDesign(path);
  for (const DesignOverride& o : overrides) o.apply(d);
  for (const Finding& f : checkPlausibility(d)) {
    std::string file = path, field = f.field;
    bool overridden = false;
    for (const DesignOverride& o : overrides)
      if (o.field == f.field) {
        file = o.option;
        field.clear();
        overridden = true;
      }
    // The reader refused the file's own errors; an option's value is checked here.
    if (f.error && overridden) throw io::InputError(file, field, f.message);
    if (f.error) continue;
    if (strict) throw io::InputError(file, field, f.message + " (a warning, an error with --strict)");
    fmt::print(stderr, "warning: {}\n", io::InputError(file, field, f.message).what());
  }
  return d;
}

}  // namespace slasim::cli
