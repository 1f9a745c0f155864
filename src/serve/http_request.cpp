#include "slasim/serve/http_request.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace slasim::serve {

namespace {

// RFC 9110 token characters: what a method or a header name may be made of.
bool isTokenChar(unsigned char c) {
  if (std::isalnum(c)) return true;
  switch (c) {
    case '!': case '#': case '$': case '%': case '&': case '\'': case '*': case '+': case '-': case '.':
    case '^': case '_': case '`': case '|': case '~': return true;
    default: return false;
  }
}

bool isToken(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return isTokenChar(static_cast<unsigned char>(c)); });
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The end of the head (the index just past its empty line) in `b`, or npos, looking at the line
// feeds from `from` on. Lines end in CRLF; a bare LF is accepted as well, as RFC 9112 allows a
// recipient to.
std::size_t headEnd(std::string_view b, std::size_t from) {
  for (std::size_t i = b.find('\n', from); i != std::string_view::npos; i = b.find('\n', i + 1)) {
    const std::size_t next = i + 1;
    if (next < b.size() && b[next] == '\n') return next + 1;
    if (next + 1 < b.size() && b[next] == '\r' && b[next + 1] == '\n') return next + 2;
  }
  return std::string_view::npos;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percentDecoded(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && hexValue(s[i + 1]) >= 0 && hexValue(s[i + 2]) >= 0) {
      out += static_cast<char>(hexValue(s[i + 1]) * 16 + hexValue(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// A header value as printed in an error message: short, and only printable ASCII.
std::string shown(std::string_view v) {
  std::string out;
  for (char c : v.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return v.size() > 40 ? out + "..." : out;
}

}  // namespace

std::optional<std::string_view> HttpRequest::header(std::string_view name) const {
  for (const auto& [key, value] : headers)
    if (key == name) return std::string_view(value);
  return std::nullopt;
}

std::optional<std::string> HttpRequest::queryParameter(std::string_view name) const {
  std::string_view rest = query;
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    const std::size_t eq = pair.find('=');
    if (percentDecoded(pair.substr(0, eq)) == name)
      return eq == std::string_view::npos ? std::string() : percentDecoded(pair.substr(eq + 1));
  }
  return std::nullopt;
}

bool HttpRequest::keepAlive() const {
  if (minor_version == 0) return false;
  const auto c = header("connection");
  return !c || lower(*c).find("close") == std::string::npos;
}

RequestParser::State RequestParser::fail(int status, std::string message) {
  error_ = HttpError{status, std::move(message)};
  buffer_.clear();  // nothing after a refused request is ever parsed
  wants_continue_ = false;
  return state_ = State::Failed;
}

RequestParser::State RequestParser::feed(std::string_view bytes) {
  if (state_ == State::Failed) return state_;
  buffer_.append(bytes);
  return state_ == State::Complete ? state_ : parse();
}

RequestParser::State RequestParser::parse() {
  if (!head_done_) {
    // Empty lines before a request are allowed (RFC 9112 2.2): a client may send a CRLF after a body.
    std::size_t blank = 0;
    while (blank < buffer_.size() && (buffer_[blank] == '\r' || buffer_[blank] == '\n')) ++blank;
    if (blank > 0) {
      buffer_.erase(0, blank);
      scanned_ = 0;
    }
    const std::string_view b = buffer_;
    // Only the bytes that arrived since the last look are searched (a head sent a byte at a
    // time must not be scanned again from its start each time): the request line's end, then
    // the empty line, which may begin up to two bytes before the new ones.
    if (!line_seen_) {
      const std::size_t line_end = b.find('\n', scanned_);
      line_seen_ = line_end != std::string_view::npos;
      if ((line_seen_ ? line_end : b.size()) > limits_.max_request_line)
        return fail(414, fmt::format("request line longer than {} bytes", limits_.max_request_line));
    }
    const std::size_t end = headEnd(b, scanned_ > 2 ? scanned_ - 2 : 0);
    if (end == std::string_view::npos) {
      if (b.size() > limits_.max_head) return fail(431, fmt::format("request head larger than {} bytes", limits_.max_head));
      scanned_ = b.size();
      return state_ = State::Incomplete;
    }
    if (end > limits_.max_head) return fail(431, fmt::format("request head larger than {} bytes", limits_.max_head));
    request_ = HttpRequest{};
    if (parseHead(b.substr(0, end)) == State::Failed) return state_;
    head_size_ = end;
    head_done_ = true;
    wants_continue_ = false;
    // HTTP/1.0 has no 100 Continue: its expectation is ignored (RFC 9110 10.1.1).
    if (body_size_ > 0 && buffer_.size() < head_size_ + body_size_ && request_.minor_version == 1) {
      const auto expect = request_.header("expect");
      if (expect && lower(*expect) == "100-continue") wants_continue_ = true;
    }
  }
  if (buffer_.size() < head_size_ + body_size_) return state_ = State::Incomplete;
  wants_continue_ = false;
  if (buffer_.size() == head_size_ + body_size_) {
    // The usual case, nothing pipelined behind: the body takes the buffer over, no copy of a MB.
    buffer_.erase(0, head_size_);
    request_.body = std::move(buffer_);
    buffer_ = std::string();
    head_size_ = body_size_ = 0;
  } else {
    request_.body.assign(buffer_, head_size_, body_size_);
  }
  return state_ = State::Complete;
}

RequestParser::State RequestParser::parseHead(std::string_view head) {
  auto nextLine = [&head]() {
    const std::size_t nl = head.find('\n');
    std::string_view line = head.substr(0, nl);
    head.remove_prefix(nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  };
  // The request line: METHOD SP TARGET SP HTTP/1.x, single spaces.
  const std::string_view line = nextLine();
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos)
    return fail(400, "malformed request line (expected METHOD /path HTTP/1.1)");
  const std::string_view method = line.substr(0, sp1), target = line.substr(sp1 + 1, sp2 - sp1 - 1),
                         version = line.substr(sp2 + 1);
  if (!isToken(method)) return fail(400, "malformed request line: the method is not a token");
  if (version != "HTTP/1.1" && version != "HTTP/1.0") {
    if (version.rfind("HTTP/", 0) == 0) return fail(505, "only HTTP/1.0 and HTTP/1.1 are served, not " + shown(version));
    return fail(400, "malformed request line (expected METHOD /path HTTP/1.1)");
  }
  // Origin form only: an absolute URL or "*" would name a host other than the Host header.
  if (target.empty() || target.front() != '/') return fail(400, "the request target must be a path starting with '/'");
  for (char c : target)
    if (static_cast<unsigned char>(c) <= 0x20 || static_cast<unsigned char>(c) >= 0x7f)
      return fail(400, "the request target has a control, space or non-ASCII byte");
  request_.method = std::string(method);
  const std::size_t q = target.find('?');
  request_.path = std::string(target.substr(0, q));
  if (q != std::string_view::npos) request_.query = std::string(target.substr(q + 1));
  request_.minor_version = version.back() - '0';

  // Header fields up to the empty line.
  std::optional<std::size_t> content_length;
  while (true) {
    const std::string_view h = nextLine();
    if (h.empty()) break;
    if (request_.headers.size() == limits_.max_headers)
      return fail(431, fmt::format("more than {} header fields", limits_.max_headers));
    if (h.front() == ' ' || h.front() == '\t') return fail(400, "a folded header line (obsolete line folding is not accepted)");
    const std::size_t colon = h.find(':');
    if (colon == std::string_view::npos || !isToken(h.substr(0, colon)))
      return fail(400, "malformed header line (expected Name: value)");
    const std::string name = lower(h.substr(0, colon));
    const std::string_view value = trim(h.substr(colon + 1));
    for (char c : value)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
        return fail(400, "header " + name + " has a control character");
    if (name == "content-length") {
      if (value.empty() || value.size() > 18 || !std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return fail(400, "Content-Length must be a whole number of bytes, not \"" + shown(value) + "\"");
      const std::size_t n = std::stoull(std::string(value));
      if (content_length && *content_length != n) return fail(400, "Content-Length given twice with different values");
      content_length = n;
    } else if (name == "host" && request_.header("host")) {
      return fail(400, "Host given twice");
    }
    request_.headers.emplace_back(name, std::string(value));
  }

  if (request_.minor_version == 1 && !request_.header("host")) return fail(400, "an HTTP/1.1 request without a Host header");
  // A body the server would have to read without knowing its size up front is refused before
  // any of it is read: that is what keeps the size cap a cap.
  if (request_.header("transfer-encoding"))
    return fail(411, "a request body must come with a Content-Length (Transfer-Encoding, e.g. chunked, is not accepted)");
  if (const auto encoding = request_.header("content-encoding"); encoding && lower(*encoding) != "identity")
    return fail(415, "a request body must not be compressed (Content-Encoding " + shown(*encoding) + " is not accepted)");
  const bool may_have_body = request_.method != "GET" && request_.method != "HEAD" && request_.method != "DELETE" &&
                             request_.method != "OPTIONS";
  if (!content_length && may_have_body) return fail(411, "a " + request_.method + " request needs a Content-Length");
  body_size_ = content_length.value_or(0);
  if (body_size_ > limits_.max_body)
    return fail(413, fmt::format("request body larger than {} ({} bytes)",
                                 limits_.max_body % (1 << 20) == 0 ? fmt::format("{} MB", limits_.max_body >> 20)
                                                                   : fmt::format("{} bytes", limits_.max_body),
                                 body_size_));
  return State::Incomplete;
}

HttpRequest RequestParser::take() {
  HttpRequest r = std::move(request_);
  buffer_.erase(0, head_size_ + body_size_);
  if (buffer_.empty()) buffer_ = std::string();  // an idle connection keeps no megabyte of capacity
  request_ = HttpRequest{};
  head_size_ = body_size_ = scanned_ = 0;
  head_done_ = line_seen_ = false;
  wants_continue_ = false;
  state_ = State::Incomplete;
  if (!buffer_.empty()) parse();
  return r;
}

const char* reasonPhrase(int status) {
  switch (status) {
    case 100: return "Continue";
    case 200: return "OK";
    case 202: return "Accepted";
    case 400: return "Bad Request";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 409: return "Conflict";
    case 411: return "Length Required";
    case 413: return "Content Too Large";
    case 414: return "URI Too Long";
    case 415: return "Unsupported Media Type";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 503: return "Service Unavailable";
    case 505: return "HTTP Version Not Supported";
    default: return status < 300 ? "OK" : status < 500 ? "Bad Request" : "Internal Server Error";
  }
}

}  // namespace slasim::serve
