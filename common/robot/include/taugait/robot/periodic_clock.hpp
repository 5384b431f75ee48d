// A control loop's clock: an absolute schedule on CLOCK_MONOTONIC (clock_nanosleep with
// TIMER_ABSTIME), so the period does not drift with the time each tick's work takes.
//
// A loop that falls behind catches up scheduling jitter (a few periods, run back to back) but
// not a stall: once it is more than `max_lag` periods late (the process was stopped or starved),
// it skips the missed periods and goes on one period from now, as ROS's Rate does. A burst
// through a long stall would squeeze it into a few milliseconds: a real-time simulator would step
// its world through it holding one command, a controller would fire its ticks at the robot back
// to back; a skip is the stall the process already had, and nothing worse.
#pragma once

#include <cstdint>
#include <ctime>

namespace taugait::robot {

struct Wakeup {
  std::int64_t at_ns = 0;    // when to wake next (CLOCK_MONOTONIC)
  std::int64_t skipped = 0;  // whole periods skipped to get there (0 on schedule)
};

// The next wake-up after `last_ns`, given that it is now `now_ns`: `last_ns + period_ns`, unless
// that is more than `max_lag` periods ago; then `now_ns + period_ns`, the periods in between
// skipped.
constexpr Wakeup next_wakeup(std::int64_t last_ns, std::int64_t now_ns, std::int64_t period_ns,
                             std::int64_t max_lag = 1) {
  const std::int64_t due = last_ns + period_ns;
  if (now_ns - due <= max_lag * period_ns) return {due, 0};
  return {now_ns + period_ns, (now_ns - due) / period_ns};
}

class PeriodicClock {
 public:
  // `max_lag`: the periods a late loop may still catch up (8 at 160 Hz: 50 ms of jitter).
  explicit PeriodicClock(double rate_hz, std::int64_t max_lag = 8)
      : period_ns_(static_cast<std::int64_t>(1e9 / rate_hz)), max_lag_(max_lag), next_ns_(now_ns()) {}

  // Sleeps until the start of the next period; returns the periods skipped to get there (0 when
  // the loop is on schedule).
  std::int64_t sleep() {
    const Wakeup w = next_wakeup(next_ns_, now_ns(), period_ns_, max_lag_);
    next_ns_ = w.at_ns;
    skipped_ += w.skipped;
    timespec at{static_cast<std::time_t>(next_ns_ / 1000000000), static_cast<long>(next_ns_ % 1000000000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr);
    return w.skipped;
  }
  // Periods skipped since the start.
  std::int64_t skipped() const { return skipped_; }
  // Periods skipped since the last call (for a loop's once-a-second warning).
  std::int64_t take_skipped() {
    const std::int64_t n = skipped_ - reported_;
    reported_ = skipped_;
    return n;
  }
  double period_seconds() const { return static_cast<double>(period_ns_) * 1e-9; }

 private:
  static std::int64_t now_ns() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
  }
  std::int64_t period_ns_;
  std::int64_t max_lag_;
  std::int64_t next_ns_;
  std::int64_t skipped_ = 0;
  std::int64_t reported_ = 0;
};

}  // namespace taugait::robot
