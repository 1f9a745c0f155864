// The HTTP/1.1 server under `slasim serve`: one thread reads every connection and writes every
// reply (non-blocking sockets and poll), a few worker threads run the handler on complete
// requests only. So a client that sends slowly, or reads slowly, holds a socket and a buffer
// but never a worker, and the page's own requests are answered whatever other connections do.
//
// What bounds each connection (HttpServerOptions):
//  - a request must arrive whole within `request_deadline` of its first byte (else 408, closed);
//  - the parser's limits on the head and the body (http_request.hpp), checked while reading;
//  - an idle keep-alive connection is closed after `idle_timeout`;
//  - a reply must be taken by the client within `write_deadline`;
//  - at most `max_connections` are open: a new one evicts an idle connection, else the one that
//    read or wrote nothing for longest (never one whose request a worker is answering).
// Every refusal (a parser error, a reply the handler marks `close`) closes the connection after
// its reply: the bytes after a refused request are never parsed as another request. Before it
// closes, the server stops writing and reads and discards what the client still sends for up
// to `linger`, so that the client reads the refusal instead of a connection reset.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "slasim/serve/http_request.hpp"

namespace slasim::serve {

// A reply: what the API's endpoints return (serve/api.hpp calls it Reply) and the server writes.
struct HttpReply {
  HttpReply(int status_code = 200, std::string content = {}, std::string type = "application/json")
      : status(status_code), body(std::move(content)), content_type(std::move(type)) {}
  int status;
  std::string body;
  std::string content_type;
  std::vector<std::pair<std::string, std::string>> headers;  // Server-Timing, Content-Disposition, ...
  bool close = false;  // close the connection after this reply (refusals)
};

struct HttpServerOptions {
  int workers = 4;
  std::size_t max_connections = 64;  // the page uses a few; each may hold a request of 1 MB
  std::size_t max_queued = 64;  // complete requests waiting for a worker; beyond, 503
  std::chrono::milliseconds request_deadline{10000};
  std::chrono::milliseconds idle_timeout{30000};
  std::chrono::milliseconds write_deadline{10000};
  std::chrono::milliseconds linger{2000};
  RequestParser::Limits limits;
  std::vector<std::pair<std::string, std::string>> default_headers;  // on every reply
};

// The bytes of a reply on the wire: status line, Content-Type, Content-Length, Connection, the
// default and the reply's own headers (CR and LF removed from every value), then the body
// (not for a reply to HEAD).
std::string serializeReply(const HttpReply& reply, bool close,
                           const std::vector<std::pair<std::string, std::string>>& default_headers, bool head_only = false);

class HttpServer {
 public:
  // A complete request to its reply; runs on a worker thread. An exception becomes a 500.
  using Handler = std::function<HttpReply(const HttpRequest&)>;
  // The reply to a request the parser refused (or one that timed out, 408).
  using ErrorReply = std::function<HttpReply(const HttpError&)>;

  // Binds `host`:`port` (port 0: any free one) and listens. Throws std::runtime_error naming the
  // address when it cannot.
  HttpServer(const std::string& host, int port, HttpServerOptions options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  int port() const;

  // Serves until `stop_fd` becomes readable; then stops accepting, lets the workers finish the
  // requests they run and returns.
  void run(const Handler& handler, const ErrorReply& error_reply, int stop_fd);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slasim::serve
