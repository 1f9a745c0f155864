// libFuzzer target: slasim serve from the bytes on a connection to the reply, without a socket.
// The input is split into pieces as a socket might deliver them (the first byte picks the piece
// size), fed to the HTTP request parser, and every complete request is handled by the server's
// own handler (Host and Origin checks, routing, every endpoint) on the built-in seed design.
// The Api has no design file, so /api/save can write nothing; an optimize job that starts is
// cancelled at once, so that the search does not run beside the next inputs.
//
// Findings: a crash, sanitizer report, leak or timeout; a reply whose status is not an HTTP
// status; a JSON reply that does not parse or holds a non-finite number; an error reply without
// its {"error", "field"} body; a refusal (403, or a parser error) that does not close the connection.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/serve/api.hpp"
#include "slasim/serve/assets.hpp"
#include "slasim/serve/http_request.hpp"
#include "slasim/serve/server.hpp"

namespace slasim::fuzz {
namespace {

constexpr int kPort = 8765;  // the port the seeds' Host headers name

serve::Api& api() {
  static serve::Api* a = [] {
    serve::Session s;
    s.design = io::parseDesign(std::string(serve::seedDesignText()), "fsae_baseline.json (built in)");
    return new serve::Api(std::move(s));  // lives for the process: its job thread must never outlive it mid-input
  }();
  return *a;
}

void checkReply(const serve::HttpReply& r, const std::string& what) {
  if (r.status < 100 || r.status > 599) finding(what + ": status " + std::to_string(r.status));
  if (r.content_type != "application/json") return;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(r.body);
  } catch (const std::exception& e) {
    finding(what + ": a JSON reply that does not parse: " + e.what());
  }
  requireNoNonFiniteJsonText(r.body, what);
  if (r.status >= 400 && !(j.is_object() && j.contains("error") && j.contains("field") && j["error"].is_string()))
    finding(what + ": an error reply without {\"error\", \"field\"}: " + r.body.substr(0, 200));
}

// Returns whether the connection is closed after the reply (nothing after it is parsed then).
bool handle(const serve::HttpRequest& request) {
  static const serve::OriginPolicy policy(kPort, "");
  const std::string what = request.method + " " + request.path;
  const serve::HttpReply r = serve::handleRequest(api(), policy, request);
  checkReply(r, what);
  if (r.status == 403 && !r.close) finding(what + ": a 403 that keeps the connection open");
  if (request.method == "POST" && request.path == "/api/optimize" && r.status == 202) {
    const std::string id = nlohmann::json::parse(r.body).at("job").get<std::string>();
    serve::HttpRequest cancel;
    cancel.method = "DELETE";
    cancel.path = "/api/optimize/" + id;
    cancel.headers = {{"host", "127.0.0.1:" + std::to_string(kPort)}};
    checkReply(serve::handleRequest(api(), policy, cancel), "DELETE " + cancel.path);
  }
  return r.close || !request.keepAlive();
}

}  // namespace
}  // namespace slasim::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using slasim::serve::RequestParser;
  if (size == 0) return 0;
  // The first byte: how the connection delivers the rest (0: all at once).
  const std::size_t piece = data[0] == 0 ? size : data[0];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  RequestParser parser;
  bool closed = false;  // as the server does: after a refusal or "Connection: close", nothing more
  for (std::size_t at = 0; at < bytes.size() && !closed; at += piece) {
    parser.feed(bytes.substr(at, piece));
    while (!closed && parser.state() == RequestParser::State::Complete) closed = slasim::fuzz::handle(parser.take());
    if (parser.state() == RequestParser::State::Failed) {
      const slasim::serve::HttpReply r = slasim::serve::errorReply(parser.error());
      slasim::fuzz::checkReply(r, "refused request");
      if (r.status != parser.error().status || !r.close) slasim::fuzz::finding("a parser refusal that keeps the connection open");
      if (parser.error().message.find('\n') != std::string::npos) slasim::fuzz::finding("a refusal message of more than one line");
      break;
    }
  }
  return 0;
}
