#include "slasim/io/input_error.hpp"

namespace slasim::io {

namespace {

// Control characters from the input (a newline inside a string value, say) are shown escaped,
// so that every error stays one line.
std::string visible(const std::string& text) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
    else out += ch;
  }
  return out;
}

std::string compose(const std::string& file, const std::string& field, const std::string& problem) {
  std::string s = file;
  if (!field.empty()) s += ": " + field;
  return visible(s + ": " + problem);
}

}  // namespace

}  // namespace slasim::io

namespace slasim {

InputError::InputError(const std::string& file, const std::string& field, const std::string& problem)
    : std::runtime_error(io::compose(file, field, problem)) {}

}  // namespace slasim
