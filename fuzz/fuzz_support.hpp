// Shared by the libFuzzer targets: what counts as an expected failure, and how a finding is
// reported (a message on stderr, then abort(), which libFuzzer records as a crash with its input).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <typeinfo>

#include "slasim/io/input_error.hpp"
#include "slasim/io/output_file.hpp"

namespace slasim::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "\n==slasim-fuzz== FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Runs `body`; bad input (InputError, OutputError) is the expected way to fail, any other
// exception escaping is a finding. An InputError must be what the README promises: one line,
// starting with the name of the file read (`file`).
template <typename F>
void expectOnlyInputErrors(const std::string& file, F&& body) {
  try {
    body();
  } catch (const io::InputError& e) {
    const std::string m = e.what();
    if (m.find('\n') != std::string::npos || m.find('\r') != std::string::npos)
      finding("an InputError message of more than one line: " + m);
    if (m.rfind(file + ": ", 0) != 0) finding("an InputError message that does not start with \"" + file + ": \": " + m);
  } catch (const io::OutputError&) {
  } catch (const std::exception& e) {
    finding(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    finding("unexpected exception of a non-std type");
  }
}

inline void requireFinite(double v, const std::string& where) {
  if (!std::isfinite(v)) finding("non-finite value (" + std::to_string(v) + ") in " + where);
}

// "nan" or "inf" (any case) in a JSON text outside its string literals: a number written as
// text that no JSON reader can read back.
inline void requireNoNonFiniteJsonText(const std::string& text, const std::string& what) {
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      continue;
    }
    const auto lower = [&](std::size_t k) { return k < text.size() ? static_cast<char>(text[k] | 0x20) : '\0'; };
    if ((lower(i) == 'n' && lower(i + 1) == 'a' && lower(i + 2) == 'n') ||
        (lower(i) == 'i' && lower(i + 1) == 'n' && lower(i + 2) == 'f'))
      finding(what + ": non-finite number in the output near \"" + text.substr(i > 40 ? i - 40 : 0, 80) + "\"");
  }
}

// The same for CSV: every cell after the header line must be empty or a finite number.
inline void requireNoNonFiniteCsvText(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the header: names and units
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      if (cell.empty()) continue;
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end != cell.c_str() + cell.size() || !std::isfinite(v))
        finding(what + ": cell \"" + cell + "\" is not a finite number, in the line \"" + line + "\"");
    }
  }
}

inline std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) finding("cannot read " + path + " (the fuzzers run from a checkout; SLASIM_SOURCE_DIR)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string sourcePath(const std::string& relative) {
  const char* env = std::getenv("SLASIM_SOURCE_DIR");
  return std::string(env && *env ? env : SLASIM_SOURCE_DIR) + "/" + relative;
}

}  // namespace slasim::fuzz
