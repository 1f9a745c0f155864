// The one error type of the serve API: an HTTP status and the {"error", "field"} body that every
// refused request gets, so that a page can mark the offending row or field.
#pragma once

#include <stdexcept>
#include <string>

#include "slasim/io/input_error.hpp"

namespace slasim::serve {

class ApiError : public std::runtime_error {
 public:
  ApiError(int status, const std::string& field, const std::string& error)
      : std::runtime_error(error), status_(status), field_(field) {}
  int status() const { return status_; }
  const std::string& field() const { return field_; }

 private:
  int status_;
  std::string field_;
};

// A reader's InputError ("LABEL: FIELD: PROBLEM", the field part optional) as a 400 ApiError:
// the label is dropped, and the field is put under `prefix` ("design" + "hardpoints.upper_outer"
// = "design.hardpoints.upper_outer"; an empty prefix keeps the field as the file names it).
ApiError fromInputError(const io::InputError& e, const std::string& label, const std::string& prefix);

// The JSON body of an error: {"error": ..., "field": ...}, plus "line" and "column" when the
// message names a place in the request body ("... at line 3, column 5: ...").
std::string errorBody(const std::string& error, const std::string& field);

}  // namespace slasim::serve
