#include "io/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace slasim::io {

namespace fs = std::filesystem;

void refuseToOverwriteInputs(const std::string& path, const std::vector<std::string>& inputs) {
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(path, ec);
  for (const std::string& input : inputs) {
    std::error_code ec2;
    const bool same = fs::exists(path, ec2) ? fs::equivalent(path, input, ec2)
                                            : (!ec && out == fs::weakly_canonical(input, ec2));
    if (same) throw OutputError(path + ": is an input file; refusing to overwrite it");
  }
}

void writeOutputs(const Outputs& outputs, const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k)
      if (outputs[i].first == outputs[k].first) throw OutputError(outputs[i].first + ": given for two outputs");
    refuseToOverwriteInputs(outputs[i].first, inputs);
  }
  for (const auto& [path, content] : outputs) writeFileAtomically(path, content);
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  if (fs::is_directory(target)) throw OutputError(path + ": is a directory");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string temp_name = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp_name.data());
  if (fd < 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
  bool ok = true;
  const char* data = content.data();
  std::size_t left = content.size();
  while (ok && left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) {
      data += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  const int write_errno = errno;
  ok = (::close(fd) == 0) && ok;
  if (ok) ::chmod(temp_name.c_str(), 0644);
  if (!ok || std::rename(temp_name.c_str(), path.c_str()) != 0) {
    const int e = ok ? errno : write_errno;
    std::remove(temp_name.c_str());
    throw OutputError(path + ": cannot write: " + std::strerror(e));
  }
}

}  // namespace slasim::io
