// Waiting in tests: for a child to end, or for a condition to hold.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "process.hpp"

namespace taugait::test {

// The child's exit status (128 + signal if killed); a test failure and -1 if it has not ended.
inline int finish(Process& p, std::chrono::seconds timeout = std::chrono::seconds(300)) {
  const auto st = p.wait(timeout);
  EXPECT_TRUE(st.has_value()) << p.err();
  return st.value_or(-1);
}

// Polls `ready` every 20 ms; false if it still does not hold after `timeout`.
inline bool wait_for(const std::function<bool()>& ready, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace taugait::test
