#include <taugait/dds/shutdown.hpp>

#include <spdlog/spdlog.h>

#include <unistd.h>
#include <atomic>
#include <condition_variable>
#include <csignal>
#include <map>
#include <mutex>
#include <thread>

namespace taugait::dds {

struct Shutdown::State {
  std::mutex mutex;
  std::condition_variable cv;
  std::atomic<bool> requested{false};
  std::atomic<int> signal{0};
  int next_handle = 1;
  std::map<int, std::function<void()>> callbacks;
};

namespace {
std::atomic<Shutdown*> g_instance{nullptr};
}

Shutdown::Shutdown() : state_(new State) {}

Shutdown& Shutdown::install() {
  static Shutdown* instance = [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    auto* s = new Shutdown();  // lives for the whole process: the signal thread uses it
    std::thread([s, set] {
      std::chrono::steady_clock::time_point first;
      for (;;) {
        int sig = 0;
        if (sigwait(&set, &sig) != 0) continue;
        if (s->requested()) {
          // A second signal within kRepeatedSignal of the first is the same request sent twice
          // (a scheduler signals every process of a job, and the job's script its own child).
          if (std::chrono::steady_clock::now() - first < kRepeatedSignal) {
            spdlog::debug("a second {} at once: taken for the first", sig == SIGINT ? "SIGINT" : "SIGTERM");
            continue;
          }
          // Later: the user insists. Leave now, with the conventional status.
          _exit(128 + sig);
        }
        first = std::chrono::steady_clock::now();
        s->state_->signal = sig;
        spdlog::info("{} received, shutting down (send it again to quit at once)",
                     sig == SIGINT ? "SIGINT" : "SIGTERM");
        // A signal always ends the process: work that never looks at the request (a read, a
        // library call) is cut off after the grace period that a clean stop needs at most.
        std::thread([sig] {
          std::this_thread::sleep_for(kShutdownGrace);
          spdlog::error("still running {} s after the signal: leaving now",
                        std::chrono::duration_cast<std::chrono::seconds>(kShutdownGrace).count());
          _exit(128 + sig);
        }).detach();
        s->request();
      }
    }).detach();
    g_instance = s;
    return s;
  }();
  return *instance;
}

Shutdown* Shutdown::instance() {
  return g_instance.load();
}

bool Shutdown::requested() const {
  return state_->requested.load();
}
int Shutdown::signal_number() const {
  return state_->signal.load();
}

void Shutdown::request() {
  std::map<int, std::function<void()>> callbacks;
  {
    std::lock_guard lock(state_->mutex);
    if (state_->requested.exchange(true)) return;
    callbacks.swap(state_->callbacks);
  }
  state_->cv.notify_all();
  for (auto& [handle, cb] : callbacks) cb();
}

int Shutdown::on_request(std::function<void()> callback) {
  {
    std::lock_guard lock(state_->mutex);
    if (!state_->requested) {
      const int h = state_->next_handle++;
      state_->callbacks.emplace(h, std::move(callback));
      return h;
    }
  }
  callback();
  return 0;
}

void Shutdown::remove(int handle) {
  std::lock_guard lock(state_->mutex);
  state_->callbacks.erase(handle);
}

bool Shutdown::wait_for(std::chrono::milliseconds timeout) {
  std::unique_lock lock(state_->mutex);
  return state_->cv.wait_for(lock, timeout, [this] { return state_->requested.load(); });
}

}  // namespace taugait::dds
