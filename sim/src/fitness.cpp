#include <taugait/sim/fitness.hpp>

#include <algorithm>
#include <cmath>

namespace taugait::sim {

double distance_fitness(double d, const TrialParams& p) {
  if (d > p.target_distance) return p.distance_cap ? 10.0 : 10.0 * d / p.target_distance;
  const double z = (d - p.target_distance) / p.distance_sigma;
  return 10.0 * std::exp(-0.5 * z * z);
}

double frequency_score(double phi, const TrialParams& p) {
  const double z = (phi - p.target_frequency) / p.frequency_sigma;
  const double f = 10.0 * std::exp(-0.5 * z * z);
  return f > p.frequency_saturation ? 10.0 : f;
}

double frequency_fitness(const std::vector<double>& legs, const TrialParams& p) {
  if (legs.empty()) return 0;
  double sum = 0;
  for (double phi : legs) sum += frequency_score(phi, p);
  return sum / static_cast<double>(legs.size());
}

void ReversalCounter::add(double x) {
  if (!started_) {
    started_ = true;
    lo_ = hi_ = x;
    return;
  }
  switch (direction_) {
    case 0:  // the first move by more than h sets the direction; it is not a reversal
      lo_ = std::min(lo_, x);
      hi_ = std::max(hi_, x);
      if (x - lo_ > h_) {
        direction_ = 1;
        extreme_ = x;
      } else if (hi_ - x > h_) {
        direction_ = -1;
        extreme_ = x;
      }
      break;
    case 1:
      if (x > extreme_) {
        extreme_ = x;
      } else if (extreme_ - x > h_) {
        ++reversals_;
        direction_ = -1;
        extreme_ = x;
      }
      break;
    default:
      if (x < extreme_) {
        extreme_ = x;
      } else if (x - extreme_ > h_) {
        ++reversals_;
        direction_ = 1;
        extreme_ = x;
      }
  }
}

}  // namespace taugait::sim
