// The variation operators of NEAT on CPPN genomes. Every operator keeps the genome valid: genes
// sorted, ids unique, no cycles (add-connection and union crossover never close a loop).
#pragma once

#include <taugait/evolution/genome.hpp>
#include <taugait/evolution/innovation_record.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/random.hpp>

namespace taugait::evolution {

// A fully connected genome (every input to every output), weights U[-init_range, init_range].
// Innovations and node ids come from `record`.
Genome initial_genome(std::uint32_t inputs, std::uint32_t outputs, const NeatConfig& config, InnovationRecord& record,
                      Rng& rng);

// Gaussian perturbation/reset or the paper code's blend, per connection with the configured rate.
void mutate_weights(Genome& g, const NeatConfig& config, Rng& rng);
// Splits a random enabled connection whose split node this genome lacks; false if none.
bool mutate_add_node(Genome& g, const NeatConfig& config, InnovationRecord& record, Rng& rng);
// Links a random unconnected (source, target) pair that keeps the genome acyclic; false if none
// is found. Sources are inputs and hidden nodes, targets hidden and output nodes.
bool mutate_add_connection(Genome& g, const NeatConfig& config, InnovationRecord& record, Rng& rng);
// Re-draws each node's activation (within the configured scope) with the configured rate.
void mutate_activations(Genome& g, const NeatConfig& config, Rng& rng);
// Flips one random connection's enabled flag with the configured rate.
void mutate_toggle_enable(Genome& g, const NeatConfig& config, Rng& rng);

// All of the above as one child's mutation: weights (when `weights`), then structure with the
// small/large-genome rates, activations and toggling.
void mutate_child(Genome& g, bool weights, const NeatConfig& config, InnovationRecord& record, Rng& rng);

// Crossover of `fitter` with `other`; matching genes from either parent at random. With
// CrossoverRule::fitter disjoint and excess genes come from `fitter` only; with union_ from both,
// skipping any of `other`'s genes that would close a cycle. The child's id is `child_id`.
Genome crossover(const Genome& fitter, const Genome& other, std::uint64_t child_id, const NeatConfig& config, Rng& rng);

}  // namespace taugait::evolution
