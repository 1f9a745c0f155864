// The HTTP layer of `slasim serve`: checks every request's Host and Origin (request_checks.hpp),
// routes it to the Api and turns every failure into a JSON error; serves (http_server.hpp) until
// SIGINT or SIGTERM.
#pragma once

#include <functional>
#include <string>

#include "slasim/serve/api.hpp"
#include "slasim/serve/http_request.hpp"
#include "slasim/serve/http_server.hpp"
#include "slasim/serve/request_checks.hpp"

namespace slasim::serve {

struct ServeOptions {
  std::string host = "127.0.0.1";  // where to listen; also a name the server answers to
  bool host_given = false;         // --host given: its value is accepted in Host and Origin too
  int port = 8765;                 // 0: any free port
};

// One complete request to its reply: a foreign Host or Origin is refused (403, and the
// connection closed), anything else routed to the Api; never throws. The server's handler,
// and what the fuzzer drives (fuzz/fuzz_serve_http.cpp).
HttpReply handleRequest(Api& api, const OriginPolicy& policy, const HttpRequest& request);

// The JSON reply to a request the HTTP parser refused (its status, the connection closed).
HttpReply errorReply(const HttpError& error);

// Listens, calls `listening(url)` once connections are accepted ("http://127.0.0.1:PORT/"), and
// serves until SIGINT or SIGTERM, received on any thread; then returns. Throws
// std::runtime_error when it cannot listen.
void serve(Api& api, const ServeOptions& options, const std::function<void(const std::string& url)>& listening);

}  // namespace slasim::serve
