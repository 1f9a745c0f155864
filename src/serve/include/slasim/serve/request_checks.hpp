// What every request must pass before a handler sees it: it is addressed to this server (the
// Host and Origin headers, against DNS rebinding and other sites' pages), its body is small,
// and the body is well-formed JSON.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace slasim::serve {

// Design and targets files are a few kB; a megabyte is far more than any real request.
inline constexpr std::size_t kMaxBodyBytes = std::size_t{1} << 20;

// The names this server answers to: 127.0.0.1:PORT, localhost:PORT and, when given, the
// --host value with the port.
class OriginPolicy {
 public:
  OriginPolicy(int port, const std::string& extra_host);
  // A missing Host is refused (HTTP/1.1 requires it; a browser always sends it).
  bool hostAllowed(const std::string& host) const;
  // A missing Origin is allowed (scripts, same-origin navigation); "null" or another site is not.
  bool originAllowed(const std::string& origin, bool present) const;

 private:
  std::vector<std::string> hosts_;  // "127.0.0.1:8765", lower case
};

// "127.0.0.1" -> "127.0.0.1", "::1" -> "[::1]": a host as it appears in a URL or Host header.
std::string urlHost(const std::string& host);

// The body as a JSON object, or ApiError 400 (malformed JSON named by line and column, a key
// given twice, not an object) or 413 (too large).
nlohmann::json parseBody(const std::string& body);

}  // namespace slasim::serve
