// Arrival-rate statistics over a sliding window of sample arrival times, as `taugait topic hz`
// prints them.
#pragma once

#include <chrono>
#include <cstddef>
#include <deque>

namespace taugait::topic {

struct RateStats {
  std::size_t samples = 0;  // arrivals in the window
  double rate_hz = 0;       // (samples - 1) / (last - first)
  double min_period_s = 0;
  double max_period_s = 0;
  double mean_period_s = 0;
  double jitter_s = 0;  // standard deviation of the periods
};

class RateMeter {
 public:
  explicit RateMeter(std::size_t window = 1000) : window_(window < 2 ? 2 : window) {}
  void add(std::chrono::steady_clock::time_point arrival);
  // Statistics over the window; all zero with fewer than two arrivals.
  RateStats stats() const;

 private:
  std::size_t window_;
  std::deque<std::chrono::steady_clock::time_point> arrivals_;
};

}  // namespace taugait::topic
