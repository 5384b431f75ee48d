#include <taugait/view/view_server.hpp>

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cctype>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <taugait/view/assets.hpp>

namespace taugait::view {

namespace {

constexpr const char* kRoutes = "/, /app.js, /app.css, /favicon.ico, /robot.urdf, /api/config, /api/replay, /events";

std::string sse(const StreamEvent& e) {
  return "event: " + e.name + "\ndata: " + e.data + "\n\n";
}

// httplib serves each connection on a task of this queue, from accept to close. A fixed pool
// lets a handful of slow or silent clients hold every thread while the page waits behind them;
// this one starts another thread whenever the queued tasks outnumber the idle threads (an idle
// thread already woken for an earlier task does not count twice), up to kMaxThreads, so that a
// new client is served while others hang (until their timeout ends them).
class ElasticTaskQueue : public httplib::TaskQueue {
 public:
  static constexpr std::size_t kMaxThreads = 512;
  ~ElasticTaskQueue() override { shutdown(); }
  void enqueue(std::function<void()> fn) override {
    std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(fn));
    if (tasks_.size() > idle_ && threads_.size() < kMaxThreads) threads_.emplace_back([this] { work(); });
    cv_.notify_one();
  }
  void shutdown() override {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      stopping_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  void work() {
    std::unique_lock lock(mutex_);
    for (;;) {
      ++idle_;
      cv_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
      --idle_;
      if (tasks_.empty()) return;  // stopping, and nothing left to serve
      auto fn = std::move(tasks_.front());
      tasks_.pop_front();
      lock.unlock();
      fn();
      lock.lock();
    }
  }
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  std::size_t idle_ = 0;
  bool stopping_ = false;
};

bool ip_literal(const std::string& name) {
  if (name.size() > 2 && name.front() == '[' && name.back() == ']') {
    in6_addr a6{};
    return ::inet_pton(AF_INET6, name.substr(1, name.size() - 2).c_str(), &a6) == 1;
  }
  in_addr a4{};
  return ::inet_pton(AF_INET, name.c_str(), &a4) == 1;
}

}  // namespace

bool host_allowed(const std::string& host, const ServerOptions& options) {
  if (host.empty()) return true;
  // The name without its port: "[::1]:8080" -> "[::1]", "localhost:8080" -> "localhost".
  std::string name = host;
  if (const auto colon = name.rfind(':'); colon != std::string::npos && name.find(']', colon) == std::string::npos &&
                                          (name.front() == '[' || name.find(':') == colon))
    name = name.substr(0, colon);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (name == "localhost" || ip_literal(name)) return true;
  return std::find(options.allowed_hosts.begin(), options.allowed_hosts.end(), name) != options.allowed_hosts.end();
}

namespace {

// What the server's handlers share (ViewServer::Impl is this).
struct ServerState {
  ViewModel& model;
  PageData page;
  ServerOptions options;
  httplib::Server server;
  std::atomic<bool> listen_returned{false};
  std::atomic<int> open_streams{0};

  ServerState(ViewModel& m, PageData p, ServerOptions o) : model(m), page(std::move(p)), options(std::move(o)) {}
};

// Threads, timeouts, the Host check (DNS rebinding) and the socket options.
void configure_connections(ServerState* impl, ServerCounters* counters) {
  auto& server = impl->server;
  // Each open page holds one thread for its stream: the queue grows, and streams are capped.
  server.new_task_queue = [] { return new ElasticTaskQueue; };
  server.set_keep_alive_max_count(100);
  const auto client_timeout = std::chrono::milliseconds(impl->options.client_timeout_ms);
  server.set_read_timeout(client_timeout);
  server.set_write_timeout(client_timeout);
  server.set_keep_alive_timeout(std::max<time_t>(1, impl->options.client_timeout_ms / 1000));
  server.set_pre_routing_handler([impl, counters](const httplib::Request& req, httplib::Response& res) {
    const std::string host = req.get_header_value("Host");
    if (host_allowed(host, impl->options)) return httplib::Server::HandlerResponse::Unhandled;
    ++counters->hosts_refused;
    res.status = 403;
    res.set_content("taugait view: Host '" + host.substr(0, 100) +
                        "' is not this view's (an IP address, localhost, or a name given with --allow-host)\n",
                    "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  });
  // SO_REUSEADDR only: httplib's default also sets SO_REUSEPORT, which would let a second view
  // share the port silently (the kernel splitting pages between the two) instead of failing.
  server.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
}

// The page, its assets, the robot and the config or replay it shows.
void add_page_routes(ServerState* impl, ServerCounters* counters) {
  auto& server = impl->server;
  // httplib's routes are regular expressions: the paths' dots are escaped so they match only dots.
  auto exactly = [](std::string_view path) {
    std::string re;
    for (char c : path) re += c == '.' ? std::string("\\.") : std::string(1, c);
    return re;
  };
  for (const Asset& asset : page_assets()) {
    server.Get(exactly(asset.path), [asset](const httplib::Request&, httplib::Response& res) {
      res.set_content(asset.bytes.data(), asset.bytes.size(), std::string(asset.content_type).c_str());
      res.set_header("Cache-Control", "no-cache");
    });
  }
  server.Get(exactly("/favicon.ico"), [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  server.Get(exactly("/robot.urdf"), [impl](const httplib::Request&, httplib::Response& res) {
    res.set_content(impl->page.urdf, "application/xml; charset=utf-8");
  });
  server.Get("/api/config", [impl](const httplib::Request&, httplib::Response& res) {
    res.set_content(impl->page.config_json, "application/json");
  });
  server.Get("/api/replay", [impl, counters](const httplib::Request&, httplib::Response& res) {
    if (!impl->page.replay_json) {
      ++counters->refused;
      res.status = 404;
      res.set_content("no replay: this view is live (start it with --replay FILE)\n", "text/plain");
      return;
    }
    res.set_content(*impl->page.replay_json, "application/json");
  });
}

// /events: the model's events as a server-sent event stream, rate-limited, streams capped.
void add_event_stream(ServerState* impl, ServerCounters* counters) {
  impl->server.Get("/events", [impl, counters](const httplib::Request&, httplib::Response& res) {
    if (impl->open_streams.fetch_add(1) >= impl->options.max_streams) {
      --impl->open_streams;
      ++counters->streams_refused;
      res.status = 503;
      res.set_header("Retry-After", "5");
      res.set_content("taugait view: " + std::to_string(impl->options.max_streams) +
                          " event streams are open already (close a page)\n",
                      "text/plain");
      return;
    }
    ++counters->streams_opened;
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    auto cursor = std::make_shared<StreamCursor>();
    auto last_state = std::make_shared<std::chrono::steady_clock::time_point>();
    res.set_chunked_content_provider(
        "text/event-stream",
        [impl, counters, cursor, last_state](std::size_t, httplib::DataSink& sink) {
          // Holds back a state event until 1/max_rate after the previous one; meanwhile newer
          // states replace it in the model, so what goes out is always the newest.
          const auto min_gap = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(1.0 / impl->options.max_rate_hz));
          const auto wait_until = *last_state + min_gap;
          if (const auto now = std::chrono::steady_clock::now(); now < wait_until)
            std::this_thread::sleep_for(wait_until - now);
          auto events = impl->model.next(*cursor, std::chrono::milliseconds(impl->options.keepalive_ms));
          if (impl->model.stopped()) {
            sink.done();
            return false;
          }
          std::string out = events.empty() ? std::string(": idle\n\n") : std::string();
          for (const auto& e : events) {
            out += sse(e);
            if (e.name == "state") *last_state = std::chrono::steady_clock::now();
          }
          // A failed write: the client went away. Ending here frees this stream's thread.
          if (!sink.write(out.data(), out.size())) return false;
          counters->events_sent += events.size();
          return true;
        },
        [impl, counters](bool) {
          --impl->open_streams;
          ++counters->streams_closed;
        });
  });
}

// Every other method refused, unknown routes named, requests counted, exceptions answered 500.
void add_refusals_and_logging(httplib::Server& server, ServerCounters* counters) {
  // Everything else: a clear refusal (no directory listing, no files from disk).
  auto refuse_method = [counters](const httplib::Request& req, httplib::Response& res) {
    ++counters->refused;
    res.status = 405;
    res.set_header("Allow", "GET, HEAD");
    res.set_content("taugait view: " + req.method + " is not served; only GET and HEAD\n", "text/plain");
  };
  server.Post(".*", refuse_method);
  server.Put(".*", refuse_method);
  server.Patch(".*", refuse_method);
  server.Delete(".*", refuse_method);
  server.Options(".*", refuse_method);
  server.set_error_handler([counters](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 404 && res.body.empty()) {  // no route (a route's own 404 says why itself)
      ++counters->refused;
      res.set_content("taugait view: no route " + req.path + " (routes: " + kRoutes + ")\n", "text/plain");
    }
  });
  server.set_logger([counters](const httplib::Request& req, const httplib::Response& res) {
    ++counters->requests;
    spdlog::debug("view: {} {} -> {}", req.method, req.path, res.status);
  });
  server.set_exception_handler([](const httplib::Request& req, httplib::Response& res, const std::exception_ptr& ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    spdlog::error("view: {} {}: {}", req.method, req.path, what);
    res.status = 500;
    res.set_content("taugait view: " + what + "\n", "text/plain");
  });
}

}  // namespace

struct ViewServer::Impl : ServerState {
  using ServerState::ServerState;
};

ViewServer::ViewServer(ViewModel& model, PageData page, ServerOptions options)
    : impl_(std::make_unique<Impl>(model, std::move(page), std::move(options))) {
  auto& server = impl_->server;
  Impl* impl = impl_.get();
  ServerCounters* counters = &counters_;
  configure_connections(impl, counters);
  add_page_routes(impl, counters);
  add_event_stream(impl, counters);
  add_refusals_and_logging(server, counters);

  const auto& o = impl_->options;
  port_ = o.port == 0 ? server.bind_to_any_port(o.bind) : (server.bind_to_port(o.bind, o.port) ? o.port : -1);
  if (port_ < 0)
    throw std::runtime_error("taugait view cannot listen on " + o.bind + ":" + std::to_string(o.port) +
                             " (is the port in use, or the address not this host's?)");
  thread_ = std::thread([impl] {
    impl->server.listen_after_bind();
    impl->listen_returned = true;
  });
  // httplib's stop() does nothing before the listen loop runs: wait for it, so that a server
  // stopped at once (a failing test, an early signal) does not listen on forever.
  while (!impl_->server.is_running() && !impl_->listen_returned)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

ViewServer::~ViewServer() {
  stop();
}

std::string ViewServer::url() const {
  return "http://" + impl_->options.bind + ":" + std::to_string(port_) + "/";
}

void ViewServer::stop() {
  impl_->model.stop();
  impl_->server.stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace taugait::view
