// A CPPN genome compiled into a flat evaluation program: the nodes that can influence an output,
// in topological order, with their incoming links in contiguous arrays. Built once per genome,
// then queried cheaply (a substrate decode queries it 240 times).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <taugait/evolution/activation.hpp>
#include <taugait/evolution/genome.hpp>

namespace taugait::evolution {

class Cppn {
 public:
  // Validates `genome` (InvalidInput on any defect) and compiles it.
  explicit Cppn(const Genome& genome);

  std::size_t num_inputs() const { return num_inputs_; }
  std::size_t num_outputs() const { return output_slots_.size(); }
  // Inputs pass through their node's activation (identity by default); every other node is
  // activation(sum of weight * source) over its enabled incoming links. Not thread-safe (it
  // reuses one value buffer); use one Cppn per thread.
  void evaluate(std::span<const double> inputs, std::span<double> outputs);

 private:
  struct Op {
    std::uint32_t slot;
    Activation activation;
    std::uint32_t first_link, num_links;
  };
  std::size_t num_inputs_ = 0;
  std::vector<Activation> input_activation_;
  std::vector<Op> ops_;
  std::vector<std::uint32_t> link_source_;
  std::vector<double> link_weight_;
  std::vector<std::uint32_t> output_slots_;
  std::vector<double> values_;
};

}  // namespace taugait::evolution
