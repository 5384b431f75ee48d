#include <gtest/gtest.h>

#include <taugait/topic/rate_meter.hpp>

using taugait::topic::RateMeter;
using namespace std::chrono;

TEST(RateMeter, EmptyAndSingleSampleGiveZeros) {
  RateMeter m;
  EXPECT_EQ(m.stats().samples, 0u);
  m.add(steady_clock::time_point{});
  EXPECT_EQ(m.stats().samples, 1u);
  EXPECT_EQ(m.stats().rate_hz, 0.0);
}

TEST(RateMeter, RegularArrivalsHaveNoJitter) {
  RateMeter m;
  steady_clock::time_point t{};
  for (int i = 0; i < 161; ++i) m.add(t + microseconds(6250) * i);
  const auto s = m.stats();
  EXPECT_NEAR(s.rate_hz, 160.0, 1e-9);
  EXPECT_NEAR(s.min_period_s, 0.00625, 1e-12);
  EXPECT_NEAR(s.max_period_s, 0.00625, 1e-12);
  EXPECT_NEAR(s.jitter_s, 0.0, 1e-9);
}

TEST(RateMeter, AlternatingPeriodsGiveTheirStandardDeviation) {
  RateMeter m;
  steady_clock::time_point t{};
  m.add(t);
  for (int i = 0; i < 100; ++i) {
    t += milliseconds(i % 2 ? 4 : 6);
    m.add(t);
  }
  const auto s = m.stats();
  EXPECT_NEAR(s.mean_period_s, 0.005, 1e-12);
  EXPECT_NEAR(s.jitter_s, 0.001, 1e-9);
  EXPECT_NEAR(s.min_period_s, 0.004, 1e-12);
  EXPECT_NEAR(s.max_period_s, 0.006, 1e-12);
  EXPECT_NEAR(s.rate_hz, 200.0, 1e-6);
}

TEST(RateMeter, WindowForgetsOldArrivals) {
  RateMeter m(10);
  steady_clock::time_point t{};
  for (int i = 0; i < 50; ++i) m.add(t + seconds(i));                            // 1 Hz
  for (int i = 1; i <= 20; ++i) m.add(t + seconds(49) + milliseconds(100) * i);  // then 10 Hz
  EXPECT_EQ(m.stats().samples, 10u);
  EXPECT_NEAR(m.stats().rate_hz, 10.0, 1e-9);
}
