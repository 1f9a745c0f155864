#include "progress.hpp"

#include <cstdio>

#include <unistd.h>

namespace slasim::cli {

Progress::Progress() : terminal_(isatty(fileno(stderr)) != 0), last_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::show(const std::string& line, bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double interval = terminal_ ? 0.1 : 1.0;
  if (!force && std::chrono::duration<double>(now - last_).count() < interval) return;
  last_ = now;
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (open_) std::fprintf(stderr, "\n");
  open_ = false;
}

}  // namespace slasim::cli
