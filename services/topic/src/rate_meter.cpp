#include <taugait/topic/rate_meter.hpp>

#include <algorithm>
#include <cmath>

namespace taugait::topic {

void RateMeter::add(std::chrono::steady_clock::time_point arrival) {
  arrivals_.push_back(arrival);
  while (arrivals_.size() > window_) arrivals_.pop_front();
}

RateStats RateMeter::stats() const {
  RateStats s;
  s.samples = arrivals_.size();
  if (arrivals_.size() < 2) return s;
  const std::size_t n = arrivals_.size() - 1;
  double sum = 0, sum_sq = 0;
  s.min_period_s = INFINITY;
  for (std::size_t i = 1; i < arrivals_.size(); ++i) {
    const double p = std::chrono::duration<double>(arrivals_[i] - arrivals_[i - 1]).count();
    sum += p;
    sum_sq += p * p;
    s.min_period_s = std::min(s.min_period_s, p);
    s.max_period_s = std::max(s.max_period_s, p);
  }
  s.mean_period_s = sum / static_cast<double>(n);
  s.rate_hz = sum > 0 ? static_cast<double>(n) / sum : 0;
  const double var = sum_sq / static_cast<double>(n) - s.mean_period_s * s.mean_period_s;
  s.jitter_s = var > 0 ? std::sqrt(var) : 0;
  return s;
}

}  // namespace taugait::topic
