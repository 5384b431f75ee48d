// How coordinated a gait is, measured from its joint signals: the number the seed paper judged
// only by eye ("all signals share the same phase" vs "phase differences ... alternated movement").
//
// Each leg contributes one signal (e.g. its proximal joint's commanded angle). After dropping a
// start-up transient and the mean, every signal is Hann-windowed and its discrete-time Fourier
// transform evaluated on a fine frequency grid; the legs' common dominant frequency f* is the
// peak of their summed power. At f* each leg has an amplitude a_k and a phase phi_k, giving
//   - the lag between legs i and j, |wrap(phi_i - phi_j)| / 2pi, in cycles in [0, 0.5]
//     (0 = in phase, 0.5 = anti-phase, 0.25 = quarter phase);
//   - the synchrony R = |sum_k a_k e^{i phi_k}| / sum_k a_k in [0, 1] (the amplitude-weighted
//     Kuramoto order parameter): 1 when all legs move together, 0 for a balanced gait such as a
//     trot or a four-beat walk; and the phase shift 1 - R.
// Legs whose dominant amplitude is below `min_amplitude` do not move and take no part.
#pragma once

#include <cstddef>
#include <vector>

namespace taugait::experiment {

struct CoordinationParams {
  double min_frequency = 0.2;   // Hz, the search band for the dominant frequency
  double max_frequency = 8.0;   // Hz
  double resolution = 0.005;    // Hz, grid step
  double skip_seconds = 1.0;    // start-up transient left out (the fitness's window starts here too)
  double min_amplitude = 1e-3;  // signal units (rad): below this a leg counts as still
};

struct Coordination {
  bool valid = false;             // at least two legs move and the window holds a cycle
  double frequency = 0;           // Hz, the legs' common dominant frequency
  std::vector<double> amplitude;  // per leg, of the component at `frequency`
  std::vector<double> phase;      // per leg, rad in (-pi, pi], relative to the first moving leg
  std::vector<bool> moving;       // per leg: amplitude >= min_amplitude
  std::vector<double> pair_lag;   // per pair (0,1), (0,2), ..., (n-2,n-1): cycles in [0, 0.5]; NaN if a leg is still
  double synchrony = 0;           // R in [0, 1]
  double phase_shift() const { return 1.0 - synchrony; }
  double mean_pair_lag = 0;  // cycles, over the pairs of moving legs
};

// `legs[k]` is leg k's signal sampled at `sample_rate` Hz (all of the same length).
// Throws std::invalid_argument naming the defect for empty, ragged or non-finite input.
Coordination measure_coordination(const std::vector<std::vector<double>>& legs, double sample_rate,
                                  const CoordinationParams& params = {});

// Index of pair (i, j), i < j, among n legs in the order of Coordination::pair_lag.
std::size_t pair_index(std::size_t i, std::size_t j, std::size_t n);

}  // namespace taugait::experiment
