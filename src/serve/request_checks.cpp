#include "slasim/serve/request_checks.hpp"

#include <algorithm>
#include <cctype>

#include "slasim/io/json_reader.hpp"
#include "api_error.hpp"

namespace slasim::serve {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::string urlHost(const std::string& host) {
  return host.find(':') != std::string::npos && host.front() != '[' ? "[" + host + "]" : host;
}

OriginPolicy::OriginPolicy(int port, const std::string& extra_host) {
  const std::string p = ":" + std::to_string(port);
  hosts_ = {"127.0.0.1" + p, "localhost" + p};
  if (!extra_host.empty()) hosts_.push_back(lower(urlHost(extra_host)) + p);
}

bool OriginPolicy::hostAllowed(const std::string& host) const {
  const std::string h = lower(host);
  return std::find(hosts_.begin(), hosts_.end(), h) != hosts_.end();
}

bool OriginPolicy::originAllowed(const std::string& origin, bool present) const {
  if (!present) return true;
  const std::string o = lower(origin);
  for (const std::string& h : hosts_)
    if (o == "http://" + h) return true;
  return false;
}

nlohmann::json parseBody(const std::string& body) {
  if (body.size() > kMaxBodyBytes) throw ApiError(413, "", "request body larger than 1 MB");
  static const std::string label = "request";
  nlohmann::json j;
  try {
    j = io::parseJsonText(body, label);
  } catch (const io::InputError& e) {
    throw fromInputError(e, label, "");
  }
  if (!j.is_object()) throw ApiError(400, "", "the request body must be a JSON object, not " + io::typeName(j));
  return j;
}

}  // namespace slasim::serve
