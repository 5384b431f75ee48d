// The control loops' schedule: on time it keeps an absolute period; jitter of up to `max_lag`
// periods is caught up; a longer stall is skipped, never caught up in a burst.
#include <gtest/gtest.h>

#include <taugait/robot/periodic_clock.hpp>

using taugait::robot::next_wakeup;

namespace {
constexpr std::int64_t kPeriod = 6'250'000;  // 160 Hz
}

TEST(PeriodicClock, OnTimeTheNextWakeupIsOnePeriodAfterTheLast) {
  const auto w = next_wakeup(1'000'000'000, 1'002'000'000, kPeriod);
  EXPECT_EQ(w.at_ns, 1'000'000'000 + kPeriod);
  EXPECT_EQ(w.skipped, 0);
}

TEST(PeriodicClock, UpToMaxLagPeriodsLateItCatchesUpOnTheSchedule) {
  // The wake-up is already due: the loop runs at once and stays on the absolute schedule.
  const std::int64_t last = 1'000'000'000;
  const auto w = next_wakeup(last, last + kPeriod + 8 * kPeriod, kPeriod, 8);
  EXPECT_EQ(w.at_ns, last + kPeriod);
  EXPECT_EQ(w.skipped, 0);
}

TEST(PeriodicClock, AStallLongerThanMaxLagSkipsTheMissedPeriodsAndGoesOnFromNow) {
  const std::int64_t last = 1'000'000'000;
  const std::int64_t now = last + kPeriod + 300'000'000;  // stopped for 0.3 s
  const auto w = next_wakeup(last, now, kPeriod, 8);
  EXPECT_EQ(w.at_ns, now + kPeriod);
  EXPECT_EQ(w.skipped, 300'000'000 / kPeriod);  // 48
}

TEST(PeriodicClock, WithMaxLagOneAnythingPastOnePeriodLateSkips) {
  EXPECT_EQ(next_wakeup(0, 2 * kPeriod, kPeriod, 1).skipped, 0);
  const auto w = next_wakeup(0, 2 * kPeriod + 1, kPeriod, 1);
  EXPECT_EQ(w.at_ns, 3 * kPeriod + 1);
  EXPECT_EQ(w.skipped, 1);
}

TEST(PeriodicClock, TheRealClockCountsAStallAndHandsItOutOnce) {
  taugait::robot::PeriodicClock clock(1000.0, 8);
  timespec stall{0, 30'000'000};  // 30 ms: about 29 periods of 1 ms
  nanosleep(&stall, nullptr);
  const auto skipped = clock.sleep();
  EXPECT_GE(skipped, 25);
  EXPECT_EQ(clock.skipped(), skipped);
  EXPECT_EQ(clock.take_skipped(), skipped);
  EXPECT_EQ(clock.take_skipped(), 0);
}
