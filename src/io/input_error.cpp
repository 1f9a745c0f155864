#include "io/input_error.hpp"

namespace slasim::io {

namespace {
std::string compose(const std::string& file, const std::string& field, const std::string& problem) {
  std::string s = file;
  if (!field.empty()) s += ": " + field;
  return s + ": " + problem;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& field, const std::string& problem)
    : std::runtime_error(compose(file, field, problem)) {}

}  // namespace slasim::io
