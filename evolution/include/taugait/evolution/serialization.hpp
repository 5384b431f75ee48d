// Files the evolution core reads and writes: standalone genomes (for `taugait run`) and
// checkpoints of a whole population. Both are YAML, human-readable, versioned, with doubles
// written shortest-exact (they read back to the same bits). Checkpoints are written atomically
// (temporary file, fsync, rename) and end in a checksum line, so a truncated or corrupt file is
// refused with a message instead of resuming from garbage.
#pragma once

#include <cstdint>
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
  std::string method;                  // one of kMethodNames (substrate.hpp), "" (plain NEAT)
  std::map<std::string, double> info;  // e.g. fitness, fitness_distance, generation
};

std::string genome_to_yaml(const GenomeFile& file);
// Parses and validates; InvalidInput names the defect and `origin`: unknown or repeated keys,
// more than kGenomeMaxNodes / kGenomeMaxConnections genes, and a first line
// "# checksum <hex>" that does not match the rest (files without that line are accepted).
GenomeFile parse_genome(const std::string& yaml, const std::string& origin = "(string)");
// Writes the checksum line, then genome_to_yaml (atomically).
void save_genome(const std::filesystem::path& path, const GenomeFile& file);
GenomeFile load_genome(const std::filesystem::path& path);  // refuses anything but a regular file of <= 16 MiB

std::string neat_config_to_yaml(const NeatConfig& config);

struct Checkpoint {
  NeatConfig config;
  PopulationState state;
};
std::string checkpoint_to_yaml(const NeatConfig& config, const PopulationState& state);
Checkpoint parse_checkpoint(const std::string& text, const std::string& origin = "(string)");
void write_checkpoint(const std::filesystem::path& path, const NeatConfig& config, const PopulationState& state);
Checkpoint read_checkpoint(const std::filesystem::path& path);

// A run directory keeps two checkpoints: checkpoint.yaml (the last finished generation) and
// checkpoint.prev.yaml (the one before). Saving moves the current one to .prev first, so a crash
// or a damaged file at any moment still leaves a readable checkpoint. A current one that does not
// read back is never made the previous one: it is moved aside to checkpoint.unreadable.yaml.
inline constexpr const char* kCheckpointFile = "checkpoint.yaml";
inline constexpr const char* kPreviousCheckpointFile = "checkpoint.prev.yaml";
inline constexpr const char* kUnreadableCheckpointFile = "checkpoint.unreadable.yaml";
void save_run_checkpoint(const std::filesystem::path& run_dir, const NeatConfig& config, const PopulationState& state);
struct LoadedCheckpoint {
  Checkpoint checkpoint;
  std::filesystem::path file;  // the one read
  std::string refused;         // why checkpoint.yaml was refused, when the previous one was used
};
// The newest readable checkpoint of a run directory. InvalidInput naming both files and what is
// wrong with each when neither is readable (nothing is deleted).
LoadedCheckpoint load_run_checkpoint(const std::filesystem::path& run_dir);
bool has_run_checkpoint(const std::filesystem::path& run_dir);

// "# checksum fnv1a64 <16 hex digits>\n" for a body (FNV-1a, config/fnv1a.hpp): a checkpoint's
// last line, a saved genome's and run.yaml's first. Older files' "# checksum <16 hex digits>"
// (the legacy basis) still check.
std::string checksum_line(const std::string& body);
// A text that may start with a checksum line (saved genomes, run.yaml): the rest when the line
// matches it, the text as it is when there is no such line, nullopt when the line does not match.
std::optional<std::string> body_after_checksum_line(const std::string& text);

// config::write_file_atomically (a temporary file beside it, fsync, rename), throwing InvalidInput.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace taugait::evolution
