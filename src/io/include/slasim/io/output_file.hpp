// Writing result files safely: whole or not at all, and never over an input file.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace slasim::io {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws OutputError when `path` names one of `inputs` (or the same file under another name).
// The path "-" (standard output) never names an input.
void refuseToOverwriteInputs(const std::string& path, const std::vector<std::string>& inputs);

// A command's outputs: (path, content) pairs rendered in full before anything is written.
using Outputs = std::vector<std::pair<std::string, std::string>>;

// Writes a command's outputs as one set: all of them or none.
//
// First every path is checked: not a directory, its directory exists, not an input, and no two
// outputs name the same file (compared as canonical paths, symlinks followed, so a.json,
// ./a.json and dir/../a.json are one file). At most one output may be "-".
// Then each output is written according to what its path names:
//  - a regular file, a new file, or a symlink (followed, also when dangling) to either: the
//    content goes to a temporary file beside the final target, and only when every temporary is
//    complete are they all renamed into place. A symlink stays a symlink; the file it points to
//    is replaced. New files get mode 0644; a replaced file keeps its permission bits.
//  - an existing non-regular file (character device such as /dev/null, FIFO, socket): written
//    directly, after the renames (it cannot be replaced, and is never renamed over).
//  - "-": standard output, last of all.
// Any failure before the renames removes every temporary and throws OutputError naming the
// path and the reason; nothing has been written then. (A failing rename, which needs the
// directory to change under us, leaves the outputs renamed before it in place.)
void writeOutputs(const Outputs& outputs, const std::vector<std::string>& inputs);

// The checks of writeOutputs alone, before a long computation: throws OutputError as it would.
// Beyond the path checks, a file to be replaced has an empty temporary made and removed beside
// it, so that a directory that refuses new files is found before the work, not after.
void checkOutputs(const std::vector<std::string>& paths, const std::vector<std::string>& inputs);

// True when one of `outputs` is "-", so that a command sends its console summary to stderr.
bool writesToStdout(const Outputs& outputs);

// Writes one output by the rules of writeOutputs (no input check): a regular or new file is
// replaced atomically via a temporary file beside it, so a reader never sees a half-written
// file. Throws OutputError naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

// Removes every temporary file that an output is being written through at this moment (the
// ".NAME.XXXXXX" beside it). Async-signal-safe: for a SIGINT or SIGTERM handler, before the
// process ends.
void removeTemporariesNow();

// Installs SIGINT and SIGTERM handlers that call removeTemporariesNow and then end the process
// by the signal, as its default action would. The command line installs them before any
// command runs; a handler installed later (`slasim serve` has its own) replaces them, and
// should call removeTemporariesNow itself if it ends the process while outputs are written.
void removeTemporariesOnSignal();

}  // namespace slasim::io
