// Files the evolution core reads and writes: standalone genomes (for `taugait run`) and
// checkpoints of a whole population. Both are YAML, human-readable, versioned, with doubles
// written shortest-exact (they read back to the same bits). Checkpoints are written atomically
// (temporary file, fsync, rename) and end in a checksum line, so a truncated or corrupt file is
// refused with a message instead of resuming from garbage.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <taugait/evolution/genome.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/population.hpp>

namespace taugait::evolution {

struct GenomeFile {
  Genome genome;
  std::string method;                  // "hyperneat" | "tau-hyperneat" | "" (plain NEAT)
  std::map<std::string, double> info;  // e.g. fitness, fitness_distance, generation
};

std::string genome_to_yaml(const GenomeFile& file);
// Parses and validates; InvalidInput names the defect and `origin`.
GenomeFile parse_genome(const std::string& yaml, const std::string& origin = "(string)");
void save_genome(const std::filesystem::path& path, const GenomeFile& file);
GenomeFile load_genome(const std::filesystem::path& path);

std::string neat_config_to_yaml(const NeatConfig& config);

struct Checkpoint {
  NeatConfig config;
  PopulationState state;
};
std::string checkpoint_to_yaml(const NeatConfig& config, const PopulationState& state);
Checkpoint parse_checkpoint(const std::string& text, const std::string& origin = "(string)");
void write_checkpoint(const std::filesystem::path& path, const NeatConfig& config, const PopulationState& state);
Checkpoint read_checkpoint(const std::filesystem::path& path);

// Writes `content` to `path` through a temporary file in the same directory, fsync and rename.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace taugait::evolution
