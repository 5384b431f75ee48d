// The reference code's actuation: the network ticks at the control rate (160 Hz), the motors get
// the mean of the last `n` ticks once every n ticks (n = 4: 40 Hz) and hold it in between; before
// the first mean they hold the zero pose. n = 1 passes every tick through (the paper's text).
#pragma once

#include <taugait/robot/robot.hpp>

namespace taugait::sim {

class CommandAverager {
 public:
  explicit CommandAverager(int n) : n_(n < 1 ? 1 : n) {}
  // One controller tick in; the command in force for this tick out.
  const robot::JointArray& push(const robot::JointArray& tick) {
    if (n_ == 1) return held_ = tick;
    if (held_.size() != tick.size()) sum_ = held_ = robot::JointArray(tick.size());  // the zero pose
    for (std::size_t j = 0; j < tick.size(); ++j) sum_[j] += tick[j];
    if (++count_ == n_) {
      for (std::size_t j = 0; j < tick.size(); ++j) held_[j] = sum_[j] / n_;
      sum_.fill(0);
      count_ = 0;
    }
    return held_;
  }

 private:
  int n_;
  int count_ = 0;
  robot::JointArray sum_{}, held_{};
};

}  // namespace taugait::sim
