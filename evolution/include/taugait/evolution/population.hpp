// A NEAT population across generations: it hands out a batch of genomes, takes one fitness per
// genome, and breeds the next generation. It never sees the robot or the network that a genome
// decodes into (the evaluator does). All randomness comes from the engine held in its state,
// so a run is a pure function of (config, seed) and a restored state continues bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <taugait/evolution/genome.hpp>
#include <taugait/evolution/innovation_record.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/random.hpp>

namespace taugait::evolution {

struct Species {
  std::uint32_t id = 0;
  Genome representative;               // a member of the previous generation
  std::vector<std::uint64_t> members;  // genome ids of the current generation
  double best_fitness = 0;             // best ever seen in this species
  std::uint32_t last_improved = 0;     // generation of that best
  std::uint32_t created = 0;
  bool operator==(const Species&) const = default;
};

struct GenerationStats {
  std::uint32_t generation = 0;
  double best = 0, mean = 0, stddev = 0, worst = 0;
  std::uint64_t best_genome = 0;
  std::uint32_t species = 0;
  double threshold = 0;
  double mean_connections = 0;  // enabled connection genes per genome
  double mean_hidden = 0;       // hidden nodes per genome
  bool operator==(const GenerationStats&) const = default;
};

struct ChampionRecord {
  Genome genome;
  double fitness = 0;
  std::uint32_t generation = 0;
  bool operator==(const ChampionRecord&) const = default;
};

// Everything a checkpoint holds; Population is a thin behaviour layer over it.
struct PopulationState {
  std::uint32_t generation = 0;  // index of the generation in `genomes` (not yet evaluated)
  std::uint32_t num_inputs = 0, num_outputs = 0;
  std::vector<Genome> genomes;
  std::vector<Species> species;
  InnovationRecord innovations;
  Rng rng;
  std::uint64_t next_genome_id = 0;
  std::uint32_t next_species_id = 0;
  double threshold = 0;
  std::optional<ChampionRecord> champion;
  std::vector<GenerationStats> history;
  bool operator==(const PopulationState&) const = default;
};

class Population {
 public:
  // A first generation of `config.population_size` fully connected genomes.
  Population(const NeatConfig& config, std::uint32_t inputs, std::uint32_t outputs, std::uint64_t seed);
  // Continues from a checkpointed state (validated by the checkpoint reader).
  Population(const NeatConfig& config, PopulationState state);

  const std::vector<Genome>& genomes() const { return state_.genomes; }
  std::uint32_t generation() const { return state_.generation; }
  const std::vector<Species>& species() const { return state_.species; }
  const std::optional<ChampionRecord>& champion() const { return state_.champion; }
  const std::vector<GenerationStats>& history() const { return state_.history; }
  const PopulationState& state() const { return state_; }
  const NeatConfig& config() const { return config_; }

  // Scores the current generation (one fitness >= 0 per genome, in genomes() order), records
  // its statistics and champion, and breeds the next generation. Throws InvalidInput when a
  // fitness is missing, negative or not finite (the population is then unchanged).
  const GenerationStats& advance(std::span<const double> fitness);

 private:
  void speciate();
  std::vector<Genome> breed_species(std::span<const double> fitness);
  std::vector<Genome> breed_global_roulette(std::span<const double> fitness);
  // A whole population drawn from the initial-genome prior: generation 0, and every generation of
  // random_search.
  std::vector<Genome> fresh_genomes();
  std::uint64_t new_id() { return state_.next_genome_id++; }

  NeatConfig config_;
  PopulationState state_;
};

}  // namespace taugait::evolution
