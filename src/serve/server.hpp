// The HTTP layer of `slasim serve` (cpp-httplib): checks every request (request_checks.hpp),
// routes it to the Api and turns every failure into a JSON error; serves until SIGINT/SIGTERM.
#pragma once

#include <functional>
#include <string>

#include "serve/api.hpp"

namespace slasim::serve {

struct ServeOptions {
  std::string host = "127.0.0.1";  // where to listen; also a name the server answers to
  bool host_given = false;         // --host given: its value is accepted in Host and Origin too
  int port = 8765;                 // 0: any free port
};

// Listens, calls `listening(url)` once connections are accepted ("http://127.0.0.1:PORT/"), and
// serves until SIGINT or SIGTERM. Throws std::runtime_error when it cannot listen.
void serve(Api& api, const ServeOptions& options, const std::function<void(const std::string& url)>& listening);

}  // namespace slasim::serve
