#include "slasim/io/output_file.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace slasim::io {

namespace fs = std::filesystem;

namespace {

// The temporaries that exist right now, for a signal handler to remove: fixed slots of
// async-signal-safe state (no allocation, no locks), claimed and released with atomics. A
// command writes a handful of outputs at a time; a temporary that finds no free slot is still
// removed on every other way out, only not on a signal.
struct TemporarySlot {
  std::atomic<int> state{0};  // kFree, kClaimed (its path being filled in), kLive
  char path[4096] = {};       // PATH_MAX (initialised, so that the table is constant-initialised:
                              // zeros in .bss, not a start-up loop touching its 64 pages)
};
constexpr int kFree = 0, kClaimed = 1, kLive = 2;
TemporarySlot g_temporaries[64];

// Records `path`; returns its slot, or -1 when none is free (or the path does not fit).
int registerTemporary(const std::string& path) {
  if (path.size() >= sizeof(TemporarySlot::path)) return -1;
  for (int i = 0; i < static_cast<int>(std::size(g_temporaries)); ++i) {
    int expected = kFree;
    if (!g_temporaries[i].state.compare_exchange_strong(expected, kClaimed)) continue;
    std::memcpy(g_temporaries[i].path, path.c_str(), path.size() + 1);
    g_temporaries[i].state.store(kLive);
    return i;
  }
  return -1;
}

void unregisterTemporary(int slot) {
  if (slot >= 0) g_temporaries[slot].state.store(kFree);
}

extern "C" void removeTemporariesAndReraise(int sig) {
  removeTemporariesNow();
  // Then end as the default action would, so that the parent sees the signal. (It is blocked
  // while this handler runs, and delivered as it returns.)
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw OutputError(path + ": " + why); }

[[noreturn]] void failErrno(const std::string& path, int e) { fail(path, std::string("cannot write: ") + std::strerror(e)); }

// Writes all of `content` to `fd`, retrying after signals and partial writes. Returns 0 or an errno.
int writeAll(int fd, const std::string& content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EIO;  // no progress and no error: give up rather than spin
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

enum class Kind {
  kStdout,   // "-"
  kReplace,  // a regular or new file: temporary beside it, then rename
  kDirect,   // an existing device, FIFO or socket: opened and written in place
};

struct Planned {
  const std::string* path = nullptr;     // as given, for messages
  const std::string* content = nullptr;
  Kind kind = Kind::kReplace;
  fs::path target;  // kReplace: the file renamed over (symlinks resolved); kDirect: the path opened
  fs::path key;     // canonical path, to recognise two outputs naming one file
  mode_t mode = 0644;  // kReplace: new files get 0644; a replaced file keeps its permission bits
  std::string temp;    // kReplace: the temporary, once created (removed unless renamed)
  int slot = -1;       // kReplace: the temporary's entry for the signal handler
  int fd = -1;         // kDirect: the open descriptor
};

// The end of a chain of symlinks that leads nowhere: `path` is a dangling symlink.
fs::path followDanglingLink(const std::string& path) {
  fs::path p = fs::absolute(path);
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit (ELOOP)
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return p;
      failErrno(path, errno);
    }
    if (!S_ISLNK(st.st_mode)) fail(path, "changed while being checked");  // it exists after all
    std::error_code ec;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) fail(path, "cannot write: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  failErrno(path, ELOOP);
}

// Decides how `path` is written and checks that it can be, without writing anything.
Planned plan(const std::string& path, const std::string& content) {
  Planned p;
  p.path = &path;
  p.content = &content;
  if (path == "-") {
    p.kind = Kind::kStdout;
    return p;
  }
  if (path.empty()) throw OutputError("an output path is empty");
  if (path.back() == '/') fail(path, "is a directory");

  std::error_code ec;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {  // exists (a symlink is followed)
    if (S_ISDIR(st.st_mode)) fail(path, "is a directory");
    // Never write over a disk: a stray JSON in its first sectors would destroy the file system.
    if (S_ISBLK(st.st_mode)) fail(path, "is a block device; refusing to write to it");
    if (!S_ISREG(st.st_mode)) {
      p.kind = Kind::kDirect;
      p.target = path;
      p.key = fs::canonical(path, ec);
      if (ec) p.key = fs::absolute(path).lexically_normal();  // e.g. /dev/stdout -> "pipe:[...]"
      return p;
    }
    // A regular file, or a symlink to one: the link's final target is replaced.
    p.target = fs::canonical(path, ec);
    if (ec) fail(path, "cannot write: " + ec.message());
    // rename() would replace a read-only file; honour its owner's protection instead.
    if (::access(p.target.c_str(), W_OK) != 0) failErrno(path, errno);
    p.mode = st.st_mode & 0777;
  } else if (errno == ENOENT) {  // a new file, or a dangling symlink to one
    struct stat lst {};
    const bool dangling = ::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode);
    const fs::path where = dangling ? followDanglingLink(path) : fs::path(path);
    // Its directory must exist: checked on the path as given, as the kernel would resolve it.
    const fs::path dir = where.has_parent_path() ? where.parent_path() : fs::path(".");
    struct stat dst {};
    if (::stat(dir.c_str(), &dst) != 0) fail(path, "cannot write: " + dir.string() + ": " + std::strerror(errno));
    if (!S_ISDIR(dst.st_mode)) fail(path, "cannot write: " + dir.string() + ": " + std::strerror(ENOTDIR));
    // Absolute first: weakly_canonical leaves "a.json" relative when nothing of it exists, but
    // makes "./a.json" absolute, and the two must compare equal.
    p.target = fs::weakly_canonical(fs::absolute(where), ec);
    if (ec) fail(path, "cannot write: " + ec.message());
  } else {
    failErrno(path, errno);
  }
  p.key = p.target;
  return p;
}

// Writes the content to a new temporary file beside the target, complete and closed.
void writeTemporary(Planned& p) {
  std::string base = p.target.filename().string();
  if (base.size() > 200) base.resize(200);  // ".NAME.XXXXXX" must fit in NAME_MAX (255)
  std::string temp = (p.target.parent_path() / ("." + base + ".XXXXXX")).string();
  // The handled signals wait while the temporary has a name on disk but no slot yet, so that
  // one never leaves it behind.
  sigset_t handled, before;
  sigemptyset(&handled);
  sigaddset(&handled, SIGINT);
  sigaddset(&handled, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &handled, &before);
  const int fd = ::mkstemp(temp.data());
  const int e_open = errno;
  if (fd >= 0) p.slot = registerTemporary(temp);
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  if (fd < 0) failErrno(*p.path, e_open);
  p.temp = temp;  // from here on, discard() removes it
  int e = writeAll(fd, *p.content);
  if (e == 0 && ::fchmod(fd, p.mode) != 0) e = errno;  // mkstemp creates 0600
  // On disk before the rename, so that a crash leaves the old file or the new one, not an empty one.
  if (e == 0 && ::fsync(fd) != 0 && errno != EINVAL) e = errno;
  if (::close(fd) != 0 && e == 0) e = errno;
  if (e != 0) failErrno(*p.path, e);
}

// Opens an existing device, FIFO or socket for writing: no O_CREAT, no O_TRUNC. A FIFO waits
// here for its reader, as with `echo > fifo`.
void openDirect(Planned& p) {
  int fd = -1;
  do fd = ::open(p.target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  while (fd < 0 && errno == EINTR);
  if (fd < 0) failErrno(*p.path, errno);
  p.fd = fd;
}

// Removes every temporary not yet renamed and closes every open descriptor.
void discard(std::vector<Planned>& plans) {
  for (Planned& p : plans) {
    if (!p.temp.empty()) ::unlink(p.temp.c_str());
    p.temp.clear();
    unregisterTemporary(p.slot);
    p.slot = -1;
    if (p.fd >= 0) ::close(p.fd);
    p.fd = -1;
  }
}

}  // namespace

void removeTemporariesNow() {
  for (TemporarySlot& slot : g_temporaries)
    if (slot.state.load() == kLive) ::unlink(slot.path);
}

void removeTemporariesOnSignal() {
  struct sigaction action {};
  action.sa_handler = removeTemporariesAndReraise;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) {
    // A signal ignored from the start stays ignored (a background job's SIGINT, nohup).
    struct sigaction before {};
    if (::sigaction(sig, nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &action, nullptr);
  }
}

void refuseToOverwriteInputs(const std::string& path, const std::vector<std::string>& inputs) {
  if (path == "-") return;
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(path, ec);
  for (const std::string& input : inputs) {
    std::error_code ec2;
    const bool same = fs::exists(path, ec2) ? fs::equivalent(path, input, ec2)
                                            : (!ec && out == fs::weakly_canonical(input, ec2));
    if (same) throw OutputError(path + ": is an input file; refusing to overwrite it");
  }
}

bool writesToStdout(const Outputs& outputs) {
  return std::any_of(outputs.begin(), outputs.end(), [](const auto& o) { return o.first == "-"; });
}

namespace {

// Step 1 of writeOutputs: every path checked, nothing created.
std::vector<Planned> planAll(const Outputs& outputs, const std::vector<std::string>& inputs) {
  std::vector<Planned> plans;
  plans.reserve(outputs.size());
  bool to_stdout = false;
  for (const auto& [path, content] : outputs) {
    Planned p = plan(path, content);
    if (p.kind == Kind::kStdout) {
      if (to_stdout) throw OutputError("-: given for two outputs");
      to_stdout = true;
    } else {
      refuseToOverwriteInputs(path, inputs);
      refuseToOverwriteInputs(p.target.string(), inputs);  // a dangling symlink's target
      for (const Planned& q : plans)
        if (q.kind != Kind::kStdout && q.key == p.key)
          fail(path, *q.path == path ? "given for two outputs" : "given for two outputs (also as " + *q.path + ")");
    }
    plans.push_back(std::move(p));
  }
  if (to_stdout) {
    const int flags = ::fcntl(STDOUT_FILENO, F_GETFL);
    if (flags < 0 || (flags & O_ACCMODE) == O_RDONLY)
      fail("-", std::string("cannot write to standard output: ") + std::strerror(flags < 0 ? errno : EBADF));
  }
  return plans;
}

}  // namespace

void checkOutputs(const std::vector<std::string>& paths, const std::vector<std::string>& inputs) {
  Outputs outputs;
  for (const std::string& p : paths) outputs.emplace_back(p, "");
  std::vector<Planned> plans = planAll(outputs, inputs);
  // A directory that exists may still refuse a new file (a read-only mount, /proc): each file
  // to be replaced gets the temporary writeOutputs would make, empty, removed at once.
  try {
    for (Planned& p : plans)
      if (p.kind == Kind::kReplace) writeTemporary(p);
  } catch (...) {
    discard(plans);
    throw;
  }
  discard(plans);
}

void writeOutputs(const Outputs& outputs, const std::vector<std::string>& inputs) {
  // 1. Check every path; nothing is created yet.
  std::vector<Planned> plans = planAll(outputs, inputs);

  // 2. Write every temporary in full and open every device; on any failure undo all of it.
  try {
    for (Planned& p : plans) {
      if (p.kind == Kind::kReplace) writeTemporary(p);
      if (p.kind == Kind::kDirect) openDirect(p);
    }
  } catch (...) {
    discard(plans);
    throw;
  }

  // 3. Rename the temporaries into place, then write the devices, then standard output.
  for (Planned& p : plans) {
    if (p.kind != Kind::kReplace) continue;
    if (::rename(p.temp.c_str(), p.target.c_str()) != 0) {
      const int e = errno;
      discard(plans);
      failErrno(*p.path, e);
    }
    p.temp.clear();
    unregisterTemporary(p.slot);
    p.slot = -1;
  }
  for (Planned& p : plans) {
    if (p.kind != Kind::kDirect) continue;
    int e = writeAll(p.fd, *p.content);
    if (::close(p.fd) != 0 && e == 0 && errno != EINTR) e = errno;  // Linux closes even on EINTR
    p.fd = -1;
    if (e != 0) {
      discard(plans);
      failErrno(*p.path, e);
    }
  }
  for (const Planned& p : plans) {
    if (p.kind != Kind::kStdout) continue;
    std::fflush(stdout);  // anything printed before comes first
    if (const int e = writeAll(STDOUT_FILENO, *p.content); e != 0)
      fail("-", std::string("cannot write to standard output: ") + std::strerror(e));
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) { writeOutputs({{path, content}}, {}); }

}  // namespace slasim::io
