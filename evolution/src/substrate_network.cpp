#include <taugait/evolution/substrate_network.hpp>

#include <algorithm>
#include <string>

#include <taugait/evolution/activation.hpp>
#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

SubstrateNetwork::Links SubstrateNetwork::pack(const std::vector<SubstrateLink>& links, std::uint32_t targets) {
  std::vector<SubstrateLink> sorted = links;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.target < b.target; });
  Links l;
  l.begin.assign(targets + 1, 0);
  for (const auto& s : sorted) ++l.begin[s.target + 1];
  for (std::uint32_t t = 0; t < targets; ++t) l.begin[t + 1] += l.begin[t];
  for (const auto& s : sorted) {
    l.source.push_back(s.source);
    l.weight.push_back(s.weight);
    l.delay.push_back(s.delay);
  }
  return l;
}

SubstrateNetwork::SubstrateNetwork(const SubstrateSpec& spec, bool squash_inputs)
    : num_inputs_(spec.num_inputs),
      num_hidden_(spec.num_hidden),
      num_outputs_(spec.num_outputs),
      depth_(spec.max_delay + 1),
      squash_inputs_(squash_inputs),
      leak_(spec.leak) {
  if (!(leak_ > 0 && leak_ <= 1)) throw InvalidInput("substrate leak " + std::to_string(leak_) + " is not in (0, 1]");
  for (const auto* layer : {&spec.input_hidden, &spec.hidden_output}) {
    for (const auto& l : *layer) {
      if (l.delay > spec.max_delay) {
        throw InvalidInput("substrate link delay " + std::to_string(l.delay) + " exceeds the maximum " +
                           std::to_string(spec.max_delay));
      }
    }
  }
  for (const auto& l : spec.input_hidden) {
    if (l.source >= num_inputs_ || l.target >= num_hidden_)
      throw InvalidInput("substrate input->hidden link out of range");
  }
  for (const auto& l : spec.hidden_output) {
    if (l.source >= num_hidden_ || l.target >= num_outputs_)
      throw InvalidInput("substrate hidden->output link out of range");
  }
  ih_ = pack(spec.input_hidden, spec.num_hidden);
  ho_ = pack(spec.hidden_output, spec.num_outputs);
  input_history_.assign(static_cast<std::size_t>(depth_) * num_inputs_, 0.0);
  hidden_history_.assign(static_cast<std::size_t>(depth_) * num_hidden_, 0.0);
  output_state_.assign(num_outputs_, 0.0);
}

void SubstrateNetwork::reset() {
  std::fill(input_history_.begin(), input_history_.end(), 0.0);
  std::fill(hidden_history_.begin(), hidden_history_.end(), 0.0);
  std::fill(output_state_.begin(), output_state_.end(), 0.0);
  head_ = 0;
}

void SubstrateNetwork::step(std::span<const double> inputs, std::span<double> outputs) {
  if (inputs.size() != num_inputs_ || outputs.size() != num_outputs_) {
    throw InvalidInput("substrate step with " + std::to_string(inputs.size()) + " inputs / " +
                       std::to_string(outputs.size()) + " outputs; it has " + std::to_string(num_inputs_) + " / " +
                       std::to_string(num_outputs_));
  }
  head_ = head_ + 1 == depth_ ? 0 : head_ + 1;
  double* in_now = &input_history_[static_cast<std::size_t>(head_) * num_inputs_];
  for (std::size_t i = 0; i < num_inputs_; ++i) {
    in_now[i] = squash_inputs_ ? activate(Activation::sigmoid, inputs[i]) : inputs[i];
  }
  // Slot of `delay` ticks ago.
  auto slot = [this](std::uint32_t delay) { return head_ >= delay ? head_ - delay : head_ + depth_ - delay; };
  double* hid_now = &hidden_history_[static_cast<std::size_t>(head_) * num_hidden_];
  // A node's value one tick ago (its leak's memory): read before this tick's slot is written.
  const double* hid_before = &hidden_history_[static_cast<std::size_t>(slot(1)) * num_hidden_];
  for (std::size_t h = 0; h < num_hidden_; ++h) {
    double sum = 0;
    for (std::uint32_t l = ih_.begin[h]; l < ih_.begin[h + 1]; ++l) {
      sum += ih_.weight[l] * input_history_[static_cast<std::size_t>(slot(ih_.delay[l])) * num_inputs_ + ih_.source[l]];
    }
    const double a = activate(Activation::sigmoid, sum);
    hid_now[h] = leak_ == 1 ? a : hid_before[h] + leak_ * (a - hid_before[h]);
  }
  for (std::size_t o = 0; o < num_outputs_; ++o) {
    double sum = 0;
    for (std::uint32_t l = ho_.begin[o]; l < ho_.begin[o + 1]; ++l) {
      sum +=
          ho_.weight[l] * hidden_history_[static_cast<std::size_t>(slot(ho_.delay[l])) * num_hidden_ + ho_.source[l]];
    }
    const double a = activate(Activation::sigmoid, sum);
    output_state_[o] = leak_ == 1 ? a : output_state_[o] + leak_ * (a - output_state_[o]);
    outputs[o] = output_state_[o];
  }
}

}  // namespace taugait::evolution
