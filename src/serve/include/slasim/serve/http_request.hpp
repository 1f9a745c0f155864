// HTTP/1.1 requests as `slasim serve` reads them: an incremental parser with every limit checked
// while the bytes arrive, so that no request can make the server hold more than its limits,
// whatever it claims about itself. It does no I/O: the server feeds it what the socket gave,
// and the fuzzer (fuzz/fuzz_serve_http.cpp) feeds it anything.
//
// What it accepts, deliberately narrow (the page and scripts send nothing else):
//  - HTTP/1.0 and HTTP/1.1, a request target in origin form ("/path?query");
//  - a body only with a Content-Length (at most Limits::max_body bytes). A body sent chunked or
//    with no length is refused with 411 before any of it is read: a length known up front is
//    what lets the cap hold while reading. A compressed body (Content-Encoding) is refused with
//    415, so that nothing is ever inflated;
//  - pipelined requests: the bytes after one request are the start of the next.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace slasim::serve {

struct HttpRequest {
  std::string method;  // "GET", "POST", ...
  std::string path;    // the target before '?', as sent (never decoded: routes are literal)
  std::string query;   // after '?', without it
  int minor_version = 1;  // HTTP/1.0 or HTTP/1.1
  std::vector<std::pair<std::string, std::string>> headers;  // names in lower case, values trimmed
  std::string body;

  // The first header of that (lower-case) name.
  std::optional<std::string_view> header(std::string_view name) const;
  // The value of a query parameter ("plots=1" -> "1"; "plots" alone -> ""), percent-decoded.
  std::optional<std::string> queryParameter(std::string_view name) const;
  // HTTP/1.1 keeps the connection unless it says "Connection: close"; HTTP/1.0 never does here.
  bool keepAlive() const;
};

// A request that cannot be served: the status to answer with and why, in one line.
struct HttpError {
  int status = 400;
  std::string message;
};

class RequestParser {
 public:
  struct Limits {
    std::size_t max_request_line = 8 * 1024;  // method, target and version (414 beyond)
    std::size_t max_head = 16 * 1024;         // the request line and every header (431 beyond)
    std::size_t max_headers = 100;            // header lines (431 beyond)
    std::size_t max_body = std::size_t{1} << 20;  // Content-Length (413 beyond)
  };

  enum class State {
    Incomplete,  // more bytes are needed
    Complete,    // request() is ready
    Failed,      // error() says why; nothing more is parsed on this connection
  };

  RequestParser() = default;
  explicit RequestParser(Limits limits) : limits_(limits) {}

  // Appends bytes as they arrived and parses what it can. Once Complete, further bytes are kept
  // for the next request (pipelining) until take() is called.
  State feed(std::string_view bytes);
  State state() const { return state_; }

  // The complete request; parsing then goes on with the bytes after it.
  HttpRequest take();
  const HttpError& error() const { return error_; }

  // True once the head of a request with "Expect: 100-continue" is read and its body is still
  // to come: the server should send "100 Continue" once (then call continueSent()).
  bool wantsContinue() const { return wants_continue_; }
  void continueSent() { wants_continue_ = false; }

  // No byte of a next request has arrived (the connection is idle between requests).
  bool idle() const { return state_ == State::Incomplete && buffer_.empty(); }

 private:
  State fail(int status, std::string message);
  State parse();
  State parseHead(std::string_view head);

  Limits limits_;
  State state_ = State::Incomplete;
  std::string buffer_;        // bytes not yet consumed by a taken request
  std::size_t head_size_ = 0;  // bytes of the current request's head, once it is parsed
  std::size_t body_size_ = 0;  // its Content-Length
  std::size_t scanned_ = 0;    // bytes of buffer_ already searched for the head's end
  bool line_seen_ = false;     // the request line's end has been found
  bool head_done_ = false;
  bool wants_continue_ = false;
  HttpRequest request_;
  HttpError error_;
};

// The reason phrase of a status code ("Not Found").
const char* reasonPhrase(int status);

}  // namespace slasim::serve
