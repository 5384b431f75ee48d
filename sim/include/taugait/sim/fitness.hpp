// The seed paper's fitness, equations (1)-(3):
//   F_d = 10 exp(-(d - 1)^2 / (2 * 0.4^2)) for d <= 1 m, else 10
//   F(f_i) = 10 exp(-(phi_i - 1.32)^2 / (2 * 0.7^2)), counted as 10 when above 6.5
//   F_m = mean of F(f_i) over the N_l = 5 legs (four legs and the midline joint)
//   F = min(F_d, F_m)
// (trial options beyond the paper: F_d = 10 d past the target, uncapped, and F = F_d F_m / 10)
// and how phi_i is measured: reversals of direction of each joint's signal (with a hysteresis
// so that quantisation noise is not counted), phi = reversals / 2 / seconds (cycles per second),
// per leg the mean of its joints. The paper's code counts direction changes per second (its / 2
// averages a leg's two joints) against 2.64: TrialParams::frequency_unit = reversals.
#pragma once

#include <cstddef>
#include <vector>

#include <taugait/sim/sim_config.hpp>

namespace taugait::sim {

double distance_fitness(double distance, const TrialParams& p);
double frequency_score(double phi, const TrialParams& p);
double frequency_fitness(const std::vector<double>& leg_frequencies, const TrialParams& p);

// Counts reversals of a signal: a reversal is a move back by more than `hysteresis` from the
// last extreme.
class ReversalCounter {
 public:
  explicit ReversalCounter(double hysteresis) : h_(hysteresis) {}
  void add(double x);
  std::size_t reversals() const { return reversals_; }

 private:
  double h_;
  bool started_ = false;
  int direction_ = 0;       // +1 rising, -1 falling, 0 not yet moved by more than h
  double extreme_ = 0;      // highest value while rising, lowest while falling
  double lo_ = 0, hi_ = 0;  // range seen while the direction is unknown
  std::size_t reversals_ = 0;
};

}  // namespace taugait::sim
