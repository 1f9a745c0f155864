#include "api_error.hpp"

#include <cstdlib>
#include <regex>

#include "slasim/io/analysis_writer.hpp"

namespace slasim::serve {

namespace {

// Whether the head of a reader's message names a field: a design-file path such as
// "hardpoints.upper_outer[1]" or "actuation.rod.inner" (no spaces), or a place in the text
// ("line 3, column 7", for a number too large for a double). Problems are sentences with spaces.
bool isField(const std::string& head) {
  static const std::regex path(R"([A-Za-z_][A-Za-z0-9_.\[\]+-]*)");
  static const std::regex place(R"(line [0-9]+, column [0-9]+)");
  return std::regex_match(head, path) || std::regex_match(head, place);
}

}  // namespace

ApiError fromInputError(const io::InputError& e, const std::string& label, const std::string& prefix) {
  std::string rest = e.what();
  if (rest.compare(0, label.size() + 2, label + ": ") == 0) rest.erase(0, label.size() + 2);
  std::string field;
  const auto colon = rest.find(": ");
  if (colon != std::string::npos && isField(rest.substr(0, colon))) {
    field = rest.substr(0, colon);
    rest.erase(0, colon + 2);
  }
  if (!prefix.empty()) field = field.empty() ? prefix : prefix + "." + field;
  return ApiError(400, field, rest);
}

std::string errorBody(const std::string& error, const std::string& field) {
  nlohmann::ordered_json j = {{"error", error}, {"field", field}};
  static const std::regex place(R"(line ([0-9]+), column ([0-9]+))");
  std::smatch m;
  if (std::regex_search(error, m, place) || std::regex_search(field, m, place)) {
    // Bodies are at most 1 MB, so a line or column always fits; strtol never throws.
    j["line"] = std::strtol(m[1].str().c_str(), nullptr, 10);
    j["column"] = std::strtol(m[2].str().c_str(), nullptr, 10);
  }
  return io::jsonText(j);
}

}  // namespace slasim::serve
