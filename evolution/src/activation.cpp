#include <taugait/evolution/activation.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace taugait::evolution {

double activate(Activation f, double x) {
  switch (f) {
    case Activation::sigmoid: return 2.0 / (1.0 + std::exp(-4.9 * x)) - 1.0;
    case Activation::gaussian: return 2.0 * std::exp(-5.0 * x * x) - 1.0;
    case Activation::sine: return std::sin(std::numbers::pi * x);
    case Activation::cosine: return std::cos(std::numbers::pi * x);
    case Activation::identity: return std::clamp(x, -1.0, 1.0);
    case Activation::abs: return std::min(std::fabs(x), 1.0);
    case Activation::tanh: return std::tanh(x);
    case Activation::step: return x > 0 ? 1.0 : -1.0;
  }
  return 0;
}

std::string_view activation_name(Activation f) {
  switch (f) {
    case Activation::sigmoid: return "sigmoid";
    case Activation::gaussian: return "gaussian";
    case Activation::sine: return "sine";
    case Activation::cosine: return "cosine";
    case Activation::identity: return "identity";
    case Activation::abs: return "abs";
    case Activation::tanh: return "tanh";
    case Activation::step: return "step";
  }
  return "?";
}

std::optional<Activation> activation_from_name(std::string_view name) {
  for (Activation f : kAllActivations) {
    if (activation_name(f) == name) return f;
  }
  return std::nullopt;
}

}  // namespace taugait::evolution
