// A page in Debian's Chromium, driven through js/page_driver.mjs (playwright-core): one JSON
// command per line in, one JSON reply per line out.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <fstream>
#include <string>

#include "process.hpp"

namespace taugait::test {

class PageDriver {
 public:
  explicit PageDriver(const std::string& url, const std::string& size = "800x450")
      : process_(Process::WithStdin{},
                 {"/bin/sh", "-c", "exec node " + js_dir() + "/page_driver.mjs " + url + " " + size}) {
    std::signal(SIGPIPE, SIG_IGN);  // a driver that died is a failed write, not a dead test
  }

  static std::string js_dir() { return std::string(TAUGAIT_SOURCE_DIR) + "/tests/view/js"; }
  static bool installed() {
    return std::ifstream(js_dir() + "/node_modules/playwright-core/package.json").good() &&
           std::ifstream("/usr/bin/chromium").good();
  }

  // The reply to `command`; {"ok": false, "error": ...} when none comes within `timeout`.
  nlohmann::json call(const nlohmann::json& command, std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
    if (!process_.write_stdin(command.dump() + "\n"))
      return {{"ok", false}, {"error", "the driver is gone: " + process_.err()}};
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const std::string& out = process_.out();
      if (const auto nl = out.find('\n', consumed_); nl != std::string::npos) {
        const std::string line = out.substr(consumed_, nl - consumed_);
        consumed_ = nl + 1;
        return nlohmann::json::parse(line);
      }
      if (std::chrono::steady_clock::now() > end || process_.wait(std::chrono::milliseconds(20)))
        return {{"ok", false}, {"error", "no reply to " + command.dump() + "; driver stderr: " + process_.err()}};
    }
  }

  // The value of a page expression; a test failure (and null) when it throws.
  nlohmann::json eval(const std::string& expression) {
    const auto r = call({{"eval", expression}});
    EXPECT_TRUE(r.value("ok", false)) << expression << ": " << r.dump();
    return r.value("value", nlohmann::json());
  }

  bool wait(const std::string& expression, int timeout_ms) {
    const auto r = call({{"wait", expression}, {"timeout", timeout_ms}},
                        std::chrono::milliseconds(timeout_ms) + std::chrono::seconds(30));
    if (!r.value("ok", false)) ADD_FAILURE() << "waiting for " << expression << ": " << r.dump();
    return r.value("ok", false);
  }

  bool screenshot(const std::string& path, const std::string& selector = "body") {
    const auto r = call({{"screenshot", path}, {"selector", selector}});
    EXPECT_TRUE(r.value("ok", false)) << r.dump();
    return r.value("ok", false);
  }

  const std::string& log() { return process_.err(); }

 private:
  Process process_;
  std::size_t consumed_ = 0;
};

}  // namespace taugait::test
