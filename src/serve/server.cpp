#include "slasim/serve/server.hpp"

#include <csignal>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include <malloc.h>

#include "slasim/io/input_error.hpp"
#include "slasim/io/output_file.hpp"
#include "api_error.hpp"
#include "slasim/serve/assets.hpp"
#include "slasim/serve/request_checks.hpp"
#include "stop_signal.hpp"

namespace slasim::serve {

namespace {

// Every failure of a handler as a reply: the API's own errors with their status and field,
// anything else as a 500 that names it; nothing escapes to take the server down.
template <typename F>
Reply guarded(F&& f) {
  try {
    return f();
  } catch (const ApiError& e) {
    return Reply{e.status(), errorBody(e.what(), e.field())};
  } catch (const io::InputError& e) {
    return Reply{400, errorBody(e.what(), "")};
  } catch (const io::OutputError& e) {
    return Reply{500, errorBody(e.what(), "")};
  } catch (const std::bad_alloc&) {
    return Reply{500, errorBody("out of memory", "")};
  } catch (const std::exception& e) {
    return Reply{500, errorBody(std::string("internal error: ") + e.what(), "")};
  }
}

// The page: only what it needs may run, from this server alone.
const char* kPagePolicy =
    "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; connect-src 'self'; "
    "object-src 'none'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

bool isJobPath(const std::string& path) {
  static const std::string prefix = "/api/optimize/";
  if (path.rfind(prefix, 0) != 0) return false;
  const std::string id = path.substr(prefix.size());
  return !id.empty() && id.size() <= 12 && id.find_first_not_of("0123456789") == std::string::npos;
}

bool isAssetPath(const std::string& path) {
  if (path == "/") return true;
  return path.size() > 1 && path.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-", 1) == std::string::npos;
}

// The endpoints that take a body, each a function of the request.
struct PostEndpoint {
  const char* path;
  Reply (*handle)(Api& api, const HttpRequest& req);
};
const PostEndpoint kPostEndpoints[] = {
    {"/api/analyze",
     [](Api& a, const HttpRequest& r) {
       const auto plots = r.queryParameter("plots");
       return a.analyze(r.body, plots && *plots != "0");
     }},
    {"/api/plots", [](Api& a, const HttpRequest& r) { return a.plots(r.body); }},
    {"/api/optimize", [](Api& a, const HttpRequest& r) { return a.startOptimize(r.body); }},
    {"/api/sensitivity", [](Api& a, const HttpRequest& r) { return a.sensitivity(r.body); }},
    {"/api/scan", [](Api& a, const HttpRequest& r) { return a.scan(r.body); }},
    {"/api/design-file", [](Api& a, const HttpRequest& r) { return a.designFile(r.body); }},
    {"/api/report", [](Api& a, const HttpRequest& r) { return a.report(r.body); }},
    {"/api/csv", [](Api& a, const HttpRequest& r) { return a.csv(r.body); }},
    {"/api/loads", [](Api& a, const HttpRequest& r) { return a.loads(r.body); }},
    {"/api/save", [](Api& a, const HttpRequest& r) { return a.save(r.body); }},
    {"/api/vehicle", [](Api& a, const HttpRequest& r) { return a.vehicle(r.body); }},
};

const PostEndpoint* postEndpoint(const std::string& path) {
  for (const PostEndpoint& e : kPostEndpoints)
    if (path == e.path) return &e;
  return nullptr;
}

Reply route(Api& api, const HttpRequest& req) {
  // HEAD is GET without the body (the HTTP layer leaves it out).
  const std::string m = req.method == "HEAD" ? "GET" : req.method;
  const std::string& p = req.path;
  const PostEndpoint* post = postEndpoint(p);
  if (m == "POST" && post) return post->handle(api, req);
  if (m == "GET" && p == "/api/session") return api.session();
  if (m == "GET" && p == "/api/metadata") return api.metadata();
  if (m == "GET" && isJobPath(p)) return api.optimizeStatus(p.substr(p.rfind('/') + 1));
  if (m == "DELETE" && isJobPath(p)) return api.cancelOptimize(p.substr(p.rfind('/') + 1));
  if (m == "GET" && isAssetPath(p)) {
    if (const std::optional<Asset> asset = findAsset(p)) {
      Reply r{200, std::string(asset->content), asset->content_type};
      if (asset->content_type.rfind("text/html", 0) == 0) r.headers.emplace_back("Content-Security-Policy", kPagePolicy);
      return r;
    }
  }
  if (post || p == "/api/session" || p == "/api/metadata" || isJobPath(p)) return Reply{405, errorBody("method not allowed: " + m + " " + p, "")};
  return Reply{404, errorBody("no such page or endpoint: " + m + " " + p, "")};
}

}  // namespace

HttpReply errorReply(const HttpError& e) {
  HttpReply r{e.status, errorBody(e.message, "")};
  r.close = true;
  return r;
}

HttpReply handleRequest(Api& api, const OriginPolicy& policy, const HttpRequest& req) {
  // Before any route: a request for another name (DNS rebinding) or from another site's page.
  // Its body has been read whole already; the connection is closed after the refusal, so
  // nothing that follows on it is ever taken for a request.
  const std::optional<std::string_view> host = req.header("host");
  const std::optional<std::string_view> origin = req.header("origin");
  std::string why, field;
  if (!host || !policy.hostAllowed(std::string(*host))) {
    why = "this server does not answer to Host \"" + std::string(host.value_or("")) + "\"";
    field = "Host";
  } else if (!policy.originAllowed(std::string(origin.value_or("")), origin.has_value())) {
    why = "requests from \"" + std::string(*origin) + "\" are not allowed";
    field = "Origin";
  }
  if (!why.empty()) {
    HttpReply r{403, errorBody(why, field)};
    r.close = true;
    return r;
  }
  return guarded([&] { return route(api, req); });
}

void serve(Api& api, const ServeOptions& options, const std::function<void(const std::string& url)>& listening) {
  // Installed first: a signal that arrives once the URL is printed stops the server cleanly.
  const StopSignal stop;
  std::signal(SIGPIPE, SIG_IGN);  // sockets are written with MSG_NOSIGNAL; this covers any other write

  // Every page update allocates and frees a few hundred kB of text (plots, JSON). glibc would
  // hand blocks that size back to the kernel each time (mmap, trimming), and the next update
  // would fault them in again page by page: keep them in the heap for reuse instead.
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);

  HttpServerOptions http;
  http.limits.max_body = kMaxBodyBytes;
  http.default_headers = {{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"}, {"Referrer-Policy", "no-referrer"}};
  HttpServer server(options.host, options.port, http);
  const OriginPolicy policy(server.port(), options.host_given ? options.host : "");

  // The socket listens already: connections made from now on wait in its backlog.
  listening("http://" + urlHost(options.host) + ":" + std::to_string(server.port()) + "/");
  server.run([&](const HttpRequest& req) { return handleRequest(api, policy, req); }, errorReply, stop.fd());
}

}  // namespace slasim::serve
