#include "serve/server.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <new>
#include <stdexcept>
#include <thread>

#include <malloc.h>
#include <pthread.h>

#include <httplib.h>

#include "io/input_error.hpp"
#include "io/output_file.hpp"
#include "serve/api_error.hpp"
#include "serve/assets.hpp"
#include "serve/request_checks.hpp"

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

void send(httplib::Response& res, const Reply& r) {
  res.status = r.status;
  for (const auto& [key, value] : r.headers) res.set_header(key, value);
  res.set_content(r.body, r.content_type);
}

std::string statusError(int status, const httplib::Request& req) {
  switch (status) {
    case 400: return "malformed HTTP request";
    case 404: return "no such page or endpoint: " + req.method + " " + req.path;
    case 405: return "method not allowed: " + req.method + " " + req.path;
    case 413: return "request body larger than 1 MB";
    case 414: return "request URI too long";
    default: return "HTTP error " + std::to_string(status);
  }
}

// The page: only what it needs may run, from this server alone.
const char* kPagePolicy =
    "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; connect-src 'self'; "
    "object-src 'none'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

}  // namespace

void serve(Api& api, const ServeOptions& options, const std::function<void(const std::string& url)>& listening) {
  // A peer that hangs up mid-reply must not kill the process; the other signals are waited for
  // by one thread, so that the handlers' threads (which inherit this mask) never see them.
  std::signal(SIGPIPE, SIG_IGN);
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  // Every page update allocates and frees a few hundred kB of text (plots, JSON). glibc would
  // hand blocks that size back to the kernel each time (mmap, trimming), and the next update
  // would fault them in again page by page: keep them in the heap for reuse instead.
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);

  httplib::Server svr;
  svr.set_payload_max_length(kMaxBodyBytes);
  svr.set_keep_alive_max_count(1000);  // a drag sends many requests on one connection
  svr.set_keep_alive_timeout(5);
  svr.set_read_timeout(10);
  svr.set_write_timeout(10);
  svr.set_tcp_nodelay(true);  // small replies go out at once, not after Nagle's delay
  svr.set_default_headers({{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"}, {"Referrer-Policy", "no-referrer"}});

  const int port = options.port == 0 ? svr.bind_to_any_port(options.host)
                                     : (svr.bind_to_port(options.host, options.port) ? options.port : -1);
  if (port <= 0)
    throw std::runtime_error("cannot listen on " + urlHost(options.host) + ":" + std::to_string(options.port) +
                             " (in use, or not an address of this machine)");
  const OriginPolicy policy(port, options.host_given ? options.host : "");

  // Before any route: a request for another name (DNS rebinding) or from another site's page.
  svr.set_pre_routing_handler([&policy](const httplib::Request& req, httplib::Response& res) {
    const bool has_origin = req.has_header("Origin");
    const std::string host = req.get_header_value("Host");
    std::string why;
    if (!policy.hostAllowed(host)) why = "this server does not answer to Host \"" + host + "\"";
    else if (!policy.originAllowed(req.get_header_value("Origin"), has_origin))
      why = "requests from \"" + req.get_header_value("Origin") + "\" are not allowed";
    if (why.empty()) {
      // Every body is JSON, whatever its Content-Type says. The library would cap a form-encoded
      // body (curl --data's default type) at 8 kB and parse it as a form; the body is read only
      // after this handler, so forgetting the type here lets the 1 MB limit apply. (The request
      // is not const where the library made it; only its view here is.)
      httplib::Request& request = const_cast<httplib::Request&>(req);
      if (req.get_header_value("Content-Type").rfind("application/x-www-form-urlencoded", 0) == 0) request.headers.erase("Content-Type");
      // Replies are never compressed: the library picks brotli at its slowest setting whenever a
      // browser accepts it, which took 100+ ms for the 120 kB of plots that the loopback carries
      // in well under one.
      request.headers.erase("Accept-Encoding");
      return httplib::Server::HandlerResponse::Unhandled;
    }
    send(res, Reply{403, errorBody(why, has_origin && policy.hostAllowed(host) ? "Origin" : "Host")});
    res.set_header("Connection", "close");  // its body, if any, is never read
    return httplib::Server::HandlerResponse::Handled;
  });
  // Statuses the library sets itself (404, 413, a malformed request) get a JSON body too.
  svr.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    res.set_content(errorBody(statusError(res.status, req), ""), "application/json");
    return httplib::Server::HandlerResponse::Handled;
  }));
  svr.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    send(res, Reply{500, errorBody("internal error", "")});
  });

  auto post = [&svr](const std::string& pattern, std::function<Reply(const httplib::Request&)> handler) {
    svr.Post(pattern, [handler](const httplib::Request& req, httplib::Response& res) {
      send(res, guarded([&] { return handler(req); }));
    });
  };
  svr.Get("/api/session", [&api](const httplib::Request&, httplib::Response& res) { send(res, guarded([&] { return api.session(); })); });
  post("/api/analyze", [&api](const httplib::Request& req) {
    return api.analyze(req.body, req.has_param("plots") && req.get_param_value("plots") != "0");
  });
  post("/api/plots", [&api](const httplib::Request& req) { return api.plots(req.body); });
  post("/api/optimize", [&api](const httplib::Request& req) { return api.startOptimize(req.body); });
  svr.Get(R"(/api/optimize/([0-9]{1,12}))", [&api](const httplib::Request& req, httplib::Response& res) {
    send(res, guarded([&] { return api.optimizeStatus(req.matches[1]); }));
  });
  svr.Delete(R"(/api/optimize/([0-9]{1,12}))", [&api](const httplib::Request& req, httplib::Response& res) {
    send(res, guarded([&] { return api.cancelOptimize(req.matches[1]); }));
  });
  post("/api/sensitivity", [&api](const httplib::Request& req) { return api.sensitivity(req.body); });
  post("/api/scan", [&api](const httplib::Request& req) { return api.scan(req.body); });
  post("/api/design-file", [&api](const httplib::Request& req) { return api.designFile(req.body); });
  post("/api/report", [&api](const httplib::Request& req) { return api.report(req.body); });
  post("/api/csv", [&api](const httplib::Request& req) { return api.csv(req.body); });
  post("/api/save", [&api](const httplib::Request& req) { return api.save(req.body); });
  // The page and its files, from the executable itself.
  svr.Get(R"(/|/[A-Za-z0-9_.-]+)", [](const httplib::Request& req, httplib::Response& res) {
    const std::optional<Asset> asset = findAsset(req.path);
    if (!asset) {
      send(res, Reply{404, errorBody("no such page or endpoint: GET " + req.path, "")});
      return;
    }
    res.set_content(asset->content.data(), asset->content.size(), asset->content_type.c_str());
    if (asset->content_type.rfind("text/html", 0) == 0) res.set_header("Content-Security-Policy", kPagePolicy);
  });

  // The socket listens already: connections made from now on wait in its backlog.
  listening("http://" + urlHost(options.host) + ":" + std::to_string(port) + "/");
  std::atomic<bool> done{false};
  std::thread stopper([&svr, &done, stop_signals] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    // stop() does nothing until the accept loop runs: repeat it until the loop has ended.
    while (!done) {
      svr.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  svr.listen_after_bind();
  done = true;
  pthread_kill(stopper.native_handle(), SIGTERM);  // ends its wait if the loop ended otherwise
  stopper.join();
}

}  // namespace slasim::serve
