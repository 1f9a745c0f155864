// Progress on stderr for long runs: one line rewritten in place on a terminal, a line now
// and then otherwise (logs, CI).
#pragma once

#include <chrono>
#include <string>

namespace slasim::cli {

class Progress {
 public:
  Progress();
  ~Progress();
  // Shows `line`, at most every 0.1 s unless `force`.
  void show(const std::string& line, bool force = false);
  // Ends the progress line so that normal output follows cleanly.
  void finish();

 private:
  bool terminal_;
  bool open_ = false;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace slasim::cli
