// The substrate at run time: one step() per control tick (1/160 s). Every link's delay is a read
// k ticks back in its source node's history ring (the same as the paper's per-link FIFO of
// length k: push w*x, pop the oldest), so a tick allocates nothing. Layers update input ->
// hidden -> output within one tick: a zero-delay signal crosses the substrate in one step.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <taugait/evolution/substrate.hpp>

namespace taugait::evolution {

class SubstrateNetwork {
 public:
  explicit SubstrateNetwork(const SubstrateSpec& spec, bool squash_inputs = true);

  std::size_t num_inputs() const { return num_inputs_; }
  std::size_t num_outputs() const { return num_outputs_; }
  // Hidden and output nodes are bipolar sigmoids of their delayed, weighted inputs; with a leak
  // below 1, leaky integrators of them (x += leak * (sigmoid - x) each tick).
  void step(std::span<const double> inputs, std::span<double> outputs);
  // Clears every delay line (all history zero) and the tick counter.
  void reset();

 private:
  struct Links {
    std::vector<std::uint32_t> begin;  // per target: first link; size targets + 1
    std::vector<std::uint32_t> source;
    std::vector<double> weight;
    std::vector<std::uint32_t> delay;
  };
  static Links pack(const std::vector<SubstrateLink>& links, std::uint32_t targets);

  std::size_t num_inputs_, num_hidden_, num_outputs_;
  std::uint32_t depth_;  // history slots per node = max delay + 1
  bool squash_inputs_;
  double leak_;
  Links ih_, ho_;
  std::vector<double> input_history_;   // depth_ x num_inputs
  std::vector<double> hidden_history_;  // depth_ x num_hidden
  std::vector<double> output_state_;    // the outputs' last values (the leak's memory)
  std::uint32_t head_ = 0;              // slot of the current tick
};

}  // namespace taugait::evolution
