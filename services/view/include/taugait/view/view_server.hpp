// The HTTP side of `taugait view` (cpp-httplib): the page, the URDF, the page's configuration,
// a replay's timeline, and /events, a server-sent event stream of a ViewModel. Only GET and HEAD
// of these routes are served; anything else is refused (404 for another path, 405 for another
// method) with a one-line reason. A stream sends at most `max_rate_hz` events of each kind per
// second, always the newest, and ends when its client goes away.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <taugait/view/view_model.hpp>

namespace taugait::view {

struct ServerOptions {
  std::string bind = "127.0.0.1";  // loopback only, unless asked otherwise
  int port = 8080;                 // 0: any free port (see ViewServer::port())
  double max_rate_hz = 60;         // state events per second and stream, at most
  int keepalive_ms = 1000;         // a comment line this often on an idle stream
  // A client that stops sending (a half-sent request, an idle keep-alive connection) or reading
  // (a stream it never drains) is dropped after this long, and at most max_streams /events are
  // open at once (more get 503): so the page itself always loads, whatever other clients do.
  int client_timeout_ms = 3000;
  int max_streams = 8;
  // Host names a request may carry besides IP literals and "localhost" (with or without the
  // port). A request naming any other host is refused (403): a page of another site that has
  // rebound its name to this address (DNS rebinding) cannot read the telemetry.
  std::vector<std::string> allowed_hosts;
};

// Whether a request's Host header (empty: none, as from an HTTP/1.0 client) may be served.
bool host_allowed(const std::string& host, const ServerOptions& options);

struct PageData {
  std::string urdf;                        // served as /robot.urdf
  std::string config_json;                 // served as /api/config
  std::optional<std::string> replay_json;  // /api/replay, in replay mode only
};

struct ServerCounters {
  std::atomic<std::uint64_t> requests{0};  // every request, served or not
  std::atomic<std::uint64_t> refused{0};   // 404 and 405 answers
  std::atomic<std::uint64_t> streams_opened{0};
  std::atomic<std::uint64_t> streams_closed{0};   // client gone, or the server stopping
  std::atomic<std::uint64_t> streams_refused{0};  // beyond max_streams
  std::atomic<std::uint64_t> hosts_refused{0};    // a Host header that is not this view's
  std::atomic<std::uint64_t> events_sent{0};
};

class ViewServer {
 public:
  // Binds `bind:port` and starts serving on its own threads. Throws std::runtime_error naming the
  // address when it cannot bind (a port in use, an address not of this host).
  ViewServer(ViewModel& model, PageData page, ServerOptions options);
  // Stops the model's streams and the server.
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const { return port_; }
  std::string url() const;
  const ServerCounters& counters() const { return counters_; }
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  ServerCounters counters_;
  std::thread thread_;
};

}  // namespace taugait::view
