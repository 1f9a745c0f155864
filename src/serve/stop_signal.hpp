// SIGINT and SIGTERM as a readable file descriptor, whichever thread the kernel hands them to.
//
// A process-directed signal goes to any thread that does not block it. Blocking it in main and
// waiting with sigwait is not enough: libraries start threads of their own before main (OpenBLAS,
// which Ceres loads where it is installed, starts its pool from a constructor), those threads do
// not block the signal, and the default action then ends the process (exit 143) or the signal
// waits unseen. A handler installed for the whole process runs on whichever thread receives the
// signal; it only writes a byte to a pipe (async-signal-safe), and the server polls the pipe.
#pragma once

namespace slasim::serve {

class StopSignal {
 public:
  // Installs the handlers (one StopSignal at a time), except for a signal that is ignored (as
  // in a job a script started in the background); throws std::runtime_error when it cannot.
  StopSignal();
  // Restores the handlers that were installed before.
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  // Readable once SIGINT or SIGTERM has arrived.
  int fd() const;
  // The first signal received, or 0.
  int received() const;
};

}  // namespace slasim::serve
