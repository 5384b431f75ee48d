#include <taugait/evolution/cppn.hpp>

#include <map>
#include <set>

#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

Cppn::Cppn(const Genome& genome) {
  validate(genome);
  num_inputs_ = genome.num_inputs;
  // Slots: inputs first (0..n-1), then every other node in topological order.
  std::map<std::uint32_t, std::uint32_t> slot;
  for (std::uint32_t i = 0; i < genome.num_inputs; ++i) {
    slot[i] = i;
    input_activation_.push_back(genome.nodes[i].activation);
  }
  std::map<std::uint32_t, std::vector<const ConnectionGene*>> incoming;
  for (const auto& c : genome.connections) {
    if (c.enabled) incoming[c.target].push_back(&c);
  }
  // Only nodes upstream of an output matter.
  std::set<std::uint32_t> needed;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t o = 0; o < genome.num_outputs; ++o) stack.push_back(genome.num_inputs + o);
  while (!stack.empty()) {
    const auto n = stack.back();
    stack.pop_back();
    if (!needed.insert(n).second) continue;
    for (const auto* c : incoming[n]) stack.push_back(c->source);
  }
  // Depth-first post-order (the genome is acyclic, checked by validate()), with an explicit
  // stack: a chain of tens of thousands of hidden nodes must not overflow the call stack.
  std::set<std::uint32_t> done;
  std::uint32_t next_slot = genome.num_inputs;
  auto emit = [&](std::uint32_t n) {
    done.insert(n);
    const auto& in = incoming[n];
    Op op{next_slot, genome.node(n)->activation, static_cast<std::uint32_t>(link_source_.size()),
          static_cast<std::uint32_t>(in.size())};
    for (const auto* c : in) {
      link_source_.push_back(slot.at(c->source));
      link_weight_.push_back(c->weight);
    }
    slot[n] = next_slot++;
    ops_.push_back(op);
  };
  struct Frame {
    std::uint32_t node;
    std::size_t next_input;
  };
  std::vector<Frame> path;
  for (auto root : needed) {
    if (root < genome.num_inputs || done.count(root)) continue;
    path.push_back({root, 0});
    while (!path.empty()) {
      Frame& top = path.back();
      const auto& in = incoming[top.node];
      if (top.next_input < in.size()) {
        const auto source = in[top.next_input++]->source;
        if (source >= genome.num_inputs && !done.count(source)) path.push_back({source, 0});
      } else {
        emit(top.node);
        path.pop_back();
      }
    }
  }
  for (std::uint32_t o = 0; o < genome.num_outputs; ++o) output_slots_.push_back(slot.at(genome.num_inputs + o));
  values_.assign(next_slot, 0.0);
}

void Cppn::evaluate(std::span<const double> inputs, std::span<double> outputs) {
  if (inputs.size() != num_inputs_ || outputs.size() != output_slots_.size()) {
    throw InvalidInput("CPPN query with " + std::to_string(inputs.size()) + " inputs / " +
                       std::to_string(outputs.size()) + " outputs; it has " + std::to_string(num_inputs_) + " / " +
                       std::to_string(output_slots_.size()));
  }
  for (std::size_t i = 0; i < num_inputs_; ++i) values_[i] = activate(input_activation_[i], inputs[i]);
  for (const Op& op : ops_) {
    double sum = 0;
    for (std::uint32_t l = op.first_link; l < op.first_link + op.num_links; ++l)
      sum += link_weight_[l] * values_[link_source_[l]];
    values_[op.slot] = activate(op.activation, sum);
  }
  for (std::size_t o = 0; o < output_slots_.size(); ++o) outputs[o] = values_[output_slots_[o]];
}

}  // namespace taugait::evolution
