// libFuzzer target: the per-point tolerance reader (io::readTolerances). It reads from a path
// only, so each input is written to a private temporary file first.
//
// Findings: any exception other than io::InputError, an InputError message of more than one line
// or not naming the file, a sanitizer report, a leak, a timeout; an accepted tolerance that is
// not finite or outside [0, largest].
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

#include "fuzz_support.hpp"
#include "json_mutator.hpp"
#include "slasim/io/study_inputs.hpp"

namespace slasim::fuzz {
namespace {

class TempFile {
 public:
  TempFile() {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/slasim-fuzz-tolerances-XXXXXX";
    fd_ = ::mkstemp(path_.data());
    if (fd_ < 0) finding("cannot create a temporary file in " + path_);
  }
  ~TempFile() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) finding("cannot truncate " + path_);
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      if (n <= 0) finding("cannot write " + path_);
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace
}  // namespace slasim::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static slasim::fuzz::TempFile file;  // removed at exit
  const std::string& path = file.write(data, size);
  slasim::fuzz::expectOnlyInputErrors(path, [&] {
    // `largest` as the CLI passes it: the wheel's loaded radius (about 10 in on the examples).
    constexpr double kLargest = 10.0;
    const auto t = slasim::io::readTolerances(0.001, path, kLargest);
    for (std::size_t i = 0; i < t.size(); ++i) {
      slasim::fuzz::requireFinite(t[i], "tolerance " + std::to_string(i));
      if (t[i] < 0.0 || t[i] > kLargest)
        slasim::fuzz::finding("tolerance " + std::to_string(t[i]) + " outside [0, largest] accepted at coordinate " + std::to_string(i));
    }
  });
  return 0;
}
