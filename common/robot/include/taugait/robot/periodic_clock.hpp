// A control loop's clock: an absolute schedule on CLOCK_MONOTONIC (clock_nanosleep with
// TIMER_ABSTIME), so the period does not drift with the time each tick's work takes.
#pragma once

#include <ctime>

namespace taugait::robot {

class PeriodicClock {
 public:
  explicit PeriodicClock(double rate_hz) : period_ns_(static_cast<long>(1e9 / rate_hz)) {
    clock_gettime(CLOCK_MONOTONIC, &next_);
  }
  // Sleeps until the start of the next period.
  void sleep() {
    next_.tv_nsec += period_ns_;
    while (next_.tv_nsec >= 1000000000L) {
      next_.tv_nsec -= 1000000000L;
      ++next_.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr);
  }

 private:
  long period_ns_;
  timespec next_{};
};

}  // namespace taugait::robot
