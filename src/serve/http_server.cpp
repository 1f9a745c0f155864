#include "slasim/serve/http_server.hpp"

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>

namespace slasim::serve {

namespace {

using Clock = std::chrono::steady_clock;

std::string withoutLineBreaks(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != '\r' && c != '\n') out += c;
  return out;
}

void setNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

// A pipe whose write end wakes the poll loop (a worker has a reply ready).
struct WakePipe {
  int read_fd = -1, write_fd = -1;
  WakePipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    read_fd = fds[0];
    write_fd = fds[1];
  }
  ~WakePipe() {
    ::close(read_fd);
    ::close(write_fd);
  }
  void wake() const {
    const char b = 1;
    [[maybe_unused]] const ssize_t n = ::write(write_fd, &b, 1);  // a full pipe wakes the loop already
  }
  void drain() const {
    char buf[256];
    while (::read(read_fd, buf, sizeof buf) > 0) {
    }
  }
};

}  // namespace

std::string serializeReply(const HttpReply& reply, bool close, const std::vector<std::pair<std::string, std::string>>& default_headers,
                           bool head_only) {
  std::string out = fmt::format("HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nConnection: {}\r\n", reply.status,
                                reasonPhrase(reply.status), withoutLineBreaks(reply.content_type), reply.body.size(),
                                close ? "close" : "keep-alive");
  auto add = [&out](const std::pair<std::string, std::string>& h) {
    out += withoutLineBreaks(h.first);
    out += ": ";
    out += withoutLineBreaks(h.second);
    out += "\r\n";
  };
  for (const auto& h : default_headers) add(h);
  for (const auto& h : reply.headers) add(h);
  out += "\r\n";
  if (!head_only) out += reply.body;  // a reply to HEAD says the length of the body it does not send
  return out;
}

struct HttpServer::Impl {
  enum class Phase { Reading, Handling, Writing, Draining };
  struct Connection {
    int fd = -1;
    RequestParser parser;
    Phase phase = Phase::Reading;
    std::string out;
    std::size_t sent = 0;
    bool close_after = false;
    Clock::time_point deadline;
    Clock::time_point last_active;  // the last byte read or written
    bool request_started = false;   // bytes of the next request have arrived (its deadline runs)
  };
  struct Job {
    long id;
    int fd;  // the connection's socket: open while its request is handled (nothing else closes it then)
    HttpRequest request;
  };
  struct Done {
    long id;
    std::string bytes;
    std::size_t sent;  // how much of it the worker wrote itself
    bool close;
  };
  Clock::time_point accept_paused_until;  // out of descriptors: the listening socket waits

  HttpServerOptions options;
  int listen_fd = -1;
  int bound_port = 0;
  std::unordered_map<long, Connection> connections;
  long next_id = 1;
  WakePipe wake;

  // Shared with the workers.
  std::mutex mutex;
  std::condition_variable work_ready;
  std::deque<Job> jobs;
  std::vector<Done> done;
  bool stopping = false;

  const Handler* handler = nullptr;
  const ErrorReply* error_reply = nullptr;

  void close(long id) {
    ::close(connections.at(id).fd);
    connections.erase(id);
  }

  // Queues `reply` for writing; a refusal closes the connection after it.
  void respond(long id, const HttpReply& reply, bool close) {
    Connection& c = connections.at(id);
    c.out = serializeReply(reply, close, options.default_headers);
    c.sent = 0;
    c.close_after = close;
    c.phase = Phase::Writing;
    c.deadline = Clock::now() + options.write_deadline;
    write(id);
  }

  void refuse(long id, const HttpError& e) {
    HttpReply r = (*error_reply)(e);
    r.status = e.status;
    respond(id, r, true);
  }

  // What the parser has after new bytes (or after a reply, for pipelined requests).
  void afterParse(long id) {
    Connection& c = connections.at(id);
    switch (c.parser.state()) {
      case RequestParser::State::Complete: {
        std::lock_guard<std::mutex> lock(mutex);
        if (jobs.size() >= options.max_queued) break;
        jobs.push_back({id, c.fd, c.parser.take()});
        c.phase = Phase::Handling;
        c.request_started = false;
        work_ready.notify_one();
        return;
      }
      case RequestParser::State::Failed: refuse(id, c.parser.error()); return;
      case RequestParser::State::Incomplete:
        if (c.parser.wantsContinue()) {
          // A client waiting for leave to send its body (curl with a large one) gets it at once.
          static const char kContinue[] = "HTTP/1.1 100 Continue\r\n\r\n";
          [[maybe_unused]] const ssize_t n = ::send(c.fd, kContinue, sizeof kContinue - 1, MSG_NOSIGNAL);
          c.parser.continueSent();
        }
        return;
    }
    refuse(id, HttpError{503, "the server is busy: too many requests waiting"});
  }

  void read(long id) {
    char buf[64 * 1024];
    for (int rounds = 0; rounds < 16; ++rounds) {  // others get their turn after 1 MB
      Connection& c = connections.at(id);
      if (c.phase != Phase::Reading && c.phase != Phase::Draining) return;
      const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        close(id);  // the client hung up (or the socket failed): nothing to answer
        return;
      }
      if (n < 0) {
        if (errno == EINTR) continue;
        return;
      }
      c.last_active = Clock::now();
      if (c.phase == Phase::Draining) continue;  // discarded
      // The deadline runs from a request's first byte, blank lines before it included: a
      // client sending only line ends does not keep its connection for ever.
      if (!c.request_started) {
        c.request_started = true;
        c.deadline = c.last_active + options.request_deadline;
      }
      c.parser.feed(std::string_view(buf, static_cast<std::size_t>(n)));
      afterParse(id);
      if (!connections.count(id)) return;
    }
  }

  void write(long id) {
    Connection& c = connections.at(id);
    while (c.sent < c.out.size()) {
      const ssize_t n = ::send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;  // poll says when it can go on
      if (n < 0) {
        close(id);
        return;
      }
      c.sent += static_cast<std::size_t>(n);
      c.last_active = Clock::now();  // progress: a reader this slow is not the one to evict
    }
    c.out.clear();
    c.out.shrink_to_fit();
    c.last_active = Clock::now();
    if (c.close_after) {
      ::shutdown(c.fd, SHUT_WR);
      c.phase = Phase::Draining;
      c.deadline = c.last_active + options.linger;
      return;
    }
    c.phase = Phase::Reading;
    c.request_started = !c.parser.idle();
    c.deadline = c.last_active + (c.request_started ? options.request_deadline : options.idle_timeout);
    afterParse(id);  // a pipelined request may be complete already
  }

  void timeOut(long id) {
    Connection& c = connections.at(id);
    if (c.phase == Phase::Reading && c.request_started && !c.parser.idle()) {
      refuse(id, HttpError{408, fmt::format("the request did not arrive within {} s", options.request_deadline.count() / 1000.0)});
      if (!connections.count(id)) return;
      Connection& again = connections.at(id);
      if (again.phase == Phase::Writing || again.phase == Phase::Draining) {
        // The refusal could not all go out at once: it gets a short time of its own.
        again.deadline = std::min(again.deadline, Clock::now() + options.linger);
      }
      return;
    }
    close(id);
  }

  // Room for one more connection: an idle one goes first, then the one that read or wrote
  // nothing for longest (a client that sends or reads slowly); never one a worker is answering.
  bool makeRoom() {
    if (connections.size() < options.max_connections) return true;
    std::optional<long> oldest;
    auto rank = [&](const Connection& c) {
      const bool idle = c.phase == Phase::Reading && c.parser.idle();
      return std::make_pair(!idle, c.last_active);
    };
    for (const auto& [id, c] : connections)
      if (c.phase != Phase::Handling && (!oldest || rank(c) < rank(connections.at(*oldest)))) oldest = id;
    if (!oldest) return false;
    close(*oldest);
    return true;
  }

  void accept() {
    while (true) {
      const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EINTR || errno == ECONNABORTED) continue;
        // Out of descriptors, the listening socket stays readable: poll it again only later,
        // not in a busy loop. (EAGAIN: the backlog is empty.)
        if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM)
          accept_paused_until = Clock::now() + std::chrono::milliseconds(100);
        return;
      }
      if (!makeRoom()) {
        // Every connection has a request being answered: say so rather than hang up.
        static const std::string busy =
            serializeReply(HttpReply{503, "{\"error\": \"the server is busy: too many connections\", \"field\": \"\"}\n"}, true, {});
        [[maybe_unused]] const ssize_t n = ::send(fd, busy.data(), busy.size(), MSG_NOSIGNAL);
        ::close(fd);
        continue;
      }
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // small replies go out at once
      Connection c;
      c.fd = fd;
      c.parser = RequestParser(options.limits);
      c.last_active = Clock::now();
      c.deadline = c.last_active + options.idle_timeout;
      connections.emplace(next_id++, std::move(c));
    }
  }

  void worker() {
    while (true) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex);
        work_ready.wait(lock, [&] { return stopping || !jobs.empty(); });
        if (stopping) return;
        job = std::move(jobs.front());
        jobs.pop_front();
      }
      HttpReply reply;
      try {
        reply = (*handler)(job.request);
      } catch (const std::exception& e) {
        reply = (*error_reply)(HttpError{500, std::string("internal error: ") + e.what()});
        reply.status = 500;
      } catch (...) {
        reply = (*error_reply)(HttpError{500, "internal error"});
        reply.status = 500;
      }
      const bool close = reply.close || !job.request.keepAlive();
      std::string bytes;
      try {
        bytes = serializeReply(reply, close, options.default_headers, job.request.method == "HEAD");
      } catch (const std::bad_alloc&) {
        bytes = serializeReply(HttpReply{500, "{\"error\": \"out of memory\", \"field\": \"\"}\n"}, true, {});
      }
      // The reply goes out from here, as far as the socket takes it at once (all of it, for a
      // client that reads): handing it to the poll thread first would add a thread's wake-up to
      // every request, which is milliseconds on a loaded machine. The poll thread writes the rest.
      std::size_t sent = 0;
      while (sent < bytes.size()) {
        const ssize_t n = ::send(job.fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // full (EAGAIN) or failed: the poll thread sees which
        sent += static_cast<std::size_t>(n);
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        done.push_back({job.id, std::move(bytes), sent, close});
      }
      wake.wake();
    }
  }

  void takeReplies() {
    wake.drain();
    std::vector<Done> ready;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready.swap(done);
    }
    for (Done& d : ready) {
      Connection& c = connections.at(d.id);
      c.out = std::move(d.bytes);
      c.sent = d.sent;
      if (d.sent > 0) c.last_active = Clock::now();
      c.close_after = d.close;
      c.phase = Phase::Writing;
      c.deadline = Clock::now() + options.write_deadline;
      write(d.id);
    }
  }

  void loop(int stop_fd) {
    std::vector<pollfd> fds;
    std::vector<long> ids;
    while (true) {
      fds.clear();
      ids.clear();
      fds.push_back({stop_fd, POLLIN, 0});
      fds.push_back({wake.read_fd, POLLIN, 0});
      // (fd -1: poll skips it while accepting is paused)
      fds.push_back({Clock::now() < accept_paused_until ? -1 : listen_fd, POLLIN, 0});
      Clock::time_point next = Clock::now() + std::chrono::seconds(60);
      if (accept_paused_until > Clock::now()) next = accept_paused_until;
      for (const auto& [id, c] : connections) {
        if (c.phase == Phase::Handling) continue;
        fds.push_back({c.fd, static_cast<short>(c.phase == Phase::Writing ? POLLOUT : POLLIN), 0});
        ids.push_back(id);
        next = std::min(next, c.deadline);
      }
      const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count();
      const int n = ::poll(fds.data(), fds.size(), static_cast<int>(std::clamp<long long>(wait + 1, 0, 60000)));
      if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
      if (n > 0 && fds[0].revents) return;
      if (n > 0 && fds[1].revents) takeReplies();
      for (std::size_t i = 3; n > 0 && i < fds.size(); ++i) {
        if (!fds[i].revents || !connections.count(ids[i - 3])) continue;
        Connection& c = connections.at(ids[i - 3]);
        if (c.phase == Phase::Writing) {
          if (fds[i].revents & (POLLERR | POLLHUP | POLLNVAL) && !(fds[i].revents & POLLOUT)) close(ids[i - 3]);
          else write(ids[i - 3]);
        } else if (c.phase == Phase::Reading || c.phase == Phase::Draining) {
          read(ids[i - 3]);
        }
      }
      if (n > 0 && fds[2].revents) accept();
      const Clock::time_point now = Clock::now();
      std::vector<long> late;
      for (const auto& [id, c] : connections)
        if (c.phase != Phase::Handling && c.deadline <= now) late.push_back(id);
      for (long id : late)
        if (connections.count(id)) timeOut(id);
    }
  }
};

HttpServer::HttpServer(const std::string& host, int port, HttpServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  const std::string where = fmt::format("{}:{}", host.find(':') != std::string::npos ? "[" + host + "]" : host, port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (host.empty() || ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found) != 0)
    throw std::runtime_error("cannot listen on " + where + " (not an address or name of this machine)");
  std::string why = "no address";
  for (addrinfo* a = found; a && impl_->listen_fd < 0; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 && ::listen(fd, 128) == 0) {
      impl_->listen_fd = fd;
    } else {
      why = std::strerror(errno);
      ::close(fd);
    }
  }
  ::freeaddrinfo(found);
  if (impl_->listen_fd < 0) throw std::runtime_error("cannot listen on " + where + " (" + why + ")");
  setNonBlocking(impl_->listen_fd);
  sockaddr_storage bound{};
  socklen_t size = sizeof bound;
  ::getsockname(impl_->listen_fd, reinterpret_cast<sockaddr*>(&bound), &size);
  impl_->bound_port = bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port)
                                                  : ntohs(reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
}

HttpServer::~HttpServer() {
  for (auto& [id, c] : impl_->connections) ::close(c.fd);
  if (impl_->listen_fd >= 0) ::close(impl_->listen_fd);
}

int HttpServer::port() const { return impl_->bound_port; }

void HttpServer::run(const Handler& handler, const ErrorReply& error_reply, int stop_fd) {
  Impl& s = *impl_;
  s.handler = &handler;
  s.error_reply = &error_reply;
  std::vector<std::thread> workers;
  auto stopWorkers = [&] {
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      s.stopping = true;
    }
    s.work_ready.notify_all();
    for (std::thread& t : workers) t.join();
  };
  try {
    for (int i = 0; i < std::max(1, s.options.workers); ++i) workers.emplace_back([&s] { s.worker(); });
    s.loop(stop_fd);
  } catch (...) {
    stopWorkers();
    throw;
  }
  stopWorkers();
}

}  // namespace slasim::serve
