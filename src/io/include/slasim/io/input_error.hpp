// The one error type for bad input: a single line naming the file, the field and the problem.
// Every reader of io throws it, and so does the facade (slasim/api.hpp); it is slasim::InputError,
// also known as slasim::io::InputError inside io and to the code that used that name.
#pragma once

#include <stdexcept>
#include <string>

namespace slasim {

class InputError : public std::runtime_error {
 public:
  // "FILE: FIELD: PROBLEM" (the field part is left out when empty).
  InputError(const std::string& file, const std::string& field, const std::string& problem);
};

namespace io {
using slasim::InputError;
}  // namespace io

}  // namespace slasim
