// Writing result files safely: whole or not at all, and never over an input file.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace slasim::io {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws OutputError when `path` names one of `inputs` (or the same file under another name).
void refuseToOverwriteInputs(const std::string& path, const std::vector<std::string>& inputs);

// A command's outputs: (path, content) pairs rendered in full before anything is written.
using Outputs = std::vector<std::pair<std::string, std::string>>;

// Checks that no two outputs share a path and none names an input, then writes each
// atomically. Throws OutputError before writing anything when a check fails.
void writeOutputs(const Outputs& outputs, const std::vector<std::string>& inputs);

// Writes `content` to a temporary file beside `path`, then renames it over `path`, so that a
// reader never sees a half-written file. Throws OutputError naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace slasim::io
