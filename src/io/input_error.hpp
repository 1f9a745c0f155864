// The one error type for bad input: a single line naming the file, the field and the problem.
#pragma once

#include <stdexcept>
#include <string>

namespace slasim::io {

class InputError : public std::runtime_error {
 public:
  // "FILE: FIELD: PROBLEM" (the field part is left out when empty).
  InputError(const std::string& file, const std::string& field, const std::string& problem);
};

}  // namespace slasim::io
