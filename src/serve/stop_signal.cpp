#include "stop_signal.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace slasim::serve {

namespace {

// The handler may touch only these: lock-free atomics, and a pipe made once and never closed (a
// handler already running on another thread when a StopSignal ends could otherwise write into
// a closed descriptor, or one reused by a file since).
int g_write_fd = -1;
int g_read_fd = -1;
std::atomic<int> g_received{0};
std::atomic<bool> g_installed{false};
struct sigaction g_previous_int, g_previous_term;

extern "C" void onStopSignal(int signal) {
  const int saved = errno;  // the interrupted code may be about to read errno
  int expected = 0;
  g_received.compare_exchange_strong(expected, signal);
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = ::write(g_write_fd, &byte, 1);  // a full pipe is readable already
  errno = saved;
}

}  // namespace

StopSignal::StopSignal() {
  if (g_installed.exchange(true)) throw std::runtime_error("StopSignal: one at a time");
  if (g_write_fd < 0) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) {
      g_installed = false;
      throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    }
    g_read_fd = fds[0];
    g_write_fd = fds[1];
  }
  char stale[64];
  while (::read(g_read_fd, stale, sizeof stale) > 0) {
  }  // a signal that reached the last StopSignal is not this one's
  g_received = 0;
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // other threads' reads and writes go on; poll wakes with EINTR
  // A signal ignored from the start stays ignored (SIGINT of a job a script sent to the
  // background), as the command line's own handlers leave it.
  for (auto [sig, previous] : {std::pair{SIGINT, &g_previous_int}, std::pair{SIGTERM, &g_previous_term}}) {
    sigaction(sig, nullptr, previous);
    if (previous->sa_handler != SIG_IGN) sigaction(sig, &action, nullptr);
  }
  // Undo a mask that blocks them on this thread (threads started from here inherit it).
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_UNBLOCK, &stop, nullptr);
}

StopSignal::~StopSignal() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
  g_installed = false;
}

int StopSignal::fd() const { return g_read_fd; }

int StopSignal::received() const { return g_received.load(); }

}  // namespace slasim::serve
