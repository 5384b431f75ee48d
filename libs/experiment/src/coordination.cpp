#include <taugait/experiment/coordination.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace taugait::experiment {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

double wrap(double a) {  // to (-pi, pi]
  a = std::remainder(a, kTwoPi);
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

// The windowed signal's DTFT at f (cycles per second).
std::complex<double> dtft(const std::vector<double>& x, double f, double rate) {
  const double w = kTwoPi * f / rate;
  // Rotate a phasor instead of calling sin/cos per sample; renormalise it now and then.
  const std::complex<double> step = std::polar(1.0, -w);
  std::complex<double> phasor = 1.0, sum = 0.0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    sum += x[n] * phasor;
    phasor *= step;
    if ((n & 255) == 255) phasor /= std::abs(phasor);
  }
  return sum;
}

}  // namespace

std::size_t pair_index(std::size_t i, std::size_t j, std::size_t n) {
  // Pairs before row i: (n-1) + (n-2) + ... + (n-i).
  return i * (2 * n - i - 1) / 2 + (j - i - 1);
}

Coordination measure_coordination(const std::vector<std::vector<double>>& legs, double rate,
                                  const CoordinationParams& p) {
  if (legs.empty()) throw std::invalid_argument("coordination: no leg signals");
  if (!(rate > 0)) throw std::invalid_argument("coordination: sample rate must be positive");
  const std::size_t length = legs[0].size();
  for (std::size_t k = 0; k < legs.size(); ++k) {
    if (legs[k].size() != length) {
      throw std::invalid_argument("coordination: leg " + std::to_string(k) + " has " + std::to_string(legs[k].size()) +
                                  " samples, leg 0 has " + std::to_string(length));
    }
    for (double v : legs[k])
      if (!std::isfinite(v)) throw std::invalid_argument("coordination: leg " + std::to_string(k) + " is not finite");
  }
  Coordination c;
  const std::size_t n_legs = legs.size();
  c.amplitude.assign(n_legs, 0);
  c.phase.assign(n_legs, 0);
  c.moving.assign(n_legs, false);
  c.pair_lag.assign(n_legs * (n_legs - 1) / 2, std::nan(""));
  const std::size_t skip = static_cast<std::size_t>(std::lround(p.skip_seconds * rate));
  if (length <= skip + 2) return c;
  const std::size_t n = length - skip;
  // Less than one cycle of the lowest frequency in the window says nothing about its phase.
  const double window_seconds = static_cast<double>(n) / rate;
  const double f_low = std::max(p.min_frequency, 1.0 / window_seconds);
  const double f_high = std::min(p.max_frequency, rate / 2);
  if (f_low >= f_high) return c;

  std::vector<double> hann(n);
  double hann_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    hann[i] = 0.5 - 0.5 * std::cos(kTwoPi * static_cast<double>(i) / static_cast<double>(n - 1));
    hann_sum += hann[i];
  }
  std::vector<std::vector<double>> windowed(n_legs, std::vector<double>(n));
  for (std::size_t k = 0; k < n_legs; ++k) {
    double mean = 0;
    for (std::size_t i = 0; i < n; ++i) mean += legs[k][skip + i];
    mean /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) windowed[k][i] = (legs[k][skip + i] - mean) * hann[i];
  }
  double best_power = -1;
  for (double f = f_low; f <= f_high + 1e-12; f += p.resolution) {
    double power = 0;
    for (const auto& x : windowed) power += std::norm(dtft(x, f, rate));
    if (power > best_power) {
      best_power = power;
      c.frequency = f;
    }
  }
  std::vector<std::complex<double>> component(n_legs);
  for (std::size_t k = 0; k < n_legs; ++k) {
    component[k] = dtft(windowed[k], c.frequency, rate);
    c.amplitude[k] = 2 * std::abs(component[k]) / hann_sum;
    c.moving[k] = c.amplitude[k] >= p.min_amplitude;
  }
  std::size_t reference = n_legs;
  for (std::size_t k = 0; k < n_legs && reference == n_legs; ++k)
    if (c.moving[k]) reference = k;
  std::size_t moving = 0;
  std::complex<double> order = 0;
  double amplitude_sum = 0;
  for (std::size_t k = 0; k < n_legs; ++k) {
    if (!c.moving[k]) continue;
    ++moving;
    c.phase[k] = wrap(std::arg(component[k]) - std::arg(component[reference]));
    order += std::polar(c.amplitude[k], c.phase[k]);
    amplitude_sum += c.amplitude[k];
  }
  if (moving < 2) return c;
  double lag_sum = 0;
  for (std::size_t i = 0; i < n_legs; ++i) {
    for (std::size_t j = i + 1; j < n_legs; ++j) {
      if (!c.moving[i] || !c.moving[j]) continue;
      const double lag = std::abs(wrap(c.phase[i] - c.phase[j])) / kTwoPi;
      c.pair_lag[pair_index(i, j, n_legs)] = lag;
      lag_sum += lag;
    }
  }
  const auto pairs = moving * (moving - 1) / 2;  // exact: one of two consecutive numbers is even
  c.mean_pair_lag = lag_sum / static_cast<double>(pairs);
  c.synchrony = std::abs(order) / amplitude_sum;
  c.valid = true;
  return c;
}

}  // namespace taugait::experiment
