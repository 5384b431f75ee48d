// The one random engine of the evolution core, and the few distributions it needs, written out
// so that a run depends only on the seed and the binary (not on a standard library's
// distribution algorithms). The engine's state is part of every checkpoint.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace taugait::evolution {

using Rng = std::mt19937_64;

// Uniform in [0, 1), 53 random bits.
inline double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
inline double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}
inline bool chance(Rng& rng, double p) {
  return p > 0 && uniform01(rng) < p;
}
// Uniform integer in [0, n), n > 0 (rejection sampling: no modulo bias).
inline std::uint64_t below(Rng& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return x % n;
}
// Standard normal (Marsaglia's polar method; the spare value is discarded to keep no hidden state).
inline double normal(Rng& rng) {
  double u, v, s;
  do {
    u = uniform(rng, -1.0, 1.0);
    v = uniform(rng, -1.0, 1.0);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  return u * std::sqrt(-2.0 * std::log(s) / s);
}

// Text form of the engine state, for checkpoints.
std::string rng_state(const Rng& rng);
// Restores a state written by rng_state(); throws std::invalid_argument if malformed.
void set_rng_state(Rng& rng, const std::string& state);

}  // namespace taugait::evolution
