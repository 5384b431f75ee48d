// CPPN activation functions. Bipolar where a range applies, so every output is in [-1, 1].
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace taugait::evolution {

enum class Activation : unsigned char {
  sigmoid,   // 2 / (1 + e^(-4.9 x)) - 1, the steepened bipolar sigmoid of NEAT and the paper's code
  gaussian,  // 2 e^(-5 x^2) - 1 (the paper's code uses 1.9947 e^(-5 x^2) - 1, range [-1, 0.995])
  sine,      // sin(pi x)
  cosine,    // cos(pi x)
  identity,  // x clamped to [-1, 1] (the paper's code maps x < -1 to +1, a bug not reproduced)
  abs,       // |x| clamped to [0, 1]
  tanh,      // tanh(x)
  step,      // +1 for x > 0, else -1
};

inline constexpr Activation kAllActivations[] = {Activation::sigmoid, Activation::gaussian, Activation::sine,
                                                 Activation::cosine,  Activation::identity, Activation::abs,
                                                 Activation::tanh,    Activation::step};

double activate(Activation f, double x);
std::string_view activation_name(Activation f);
std::optional<Activation> activation_from_name(std::string_view name);

}  // namespace taugait::evolution
