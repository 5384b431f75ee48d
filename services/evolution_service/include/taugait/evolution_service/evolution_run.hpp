// One run of an evolution as a core with no DDS and no clock: the run directory opened (a new
// run, or a resumed one), and each generation's outcomes turned into the next generation and the
// directory's files. The shell (run_evolution) evaluates, times and publishes; unit tests drive
// record() with outcomes of their own.
//
// Files, in this order per generation: champion.genome.yaml (when the generation's best beats
// the run's, or for generation 0), the generations.csv row, then checkpoint.yaml. A crash between
// the row and the checkpoint leaves a row that the resumed run drops and writes again
// (identically), never a generation without its row.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/population.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution_service/evolution_service.hpp>
#include <taugait/evolution_service/run_directory.hpp>
#include <taugait/gait/score.hpp>

namespace taugait::evolution_service {

struct Moments {
  double best = 0, mean = 0, stddev = 0;
};

// What a finished generation was, for the shell to log and publish.
struct GenerationRecord {
  std::uint32_t generation = 0;      // the generation scored (0-based); the population is now at +1
  evolution::GenerationStats stats;  // F (best, mean, std), species, complexity
  Moments fitness_distance, fitness_frequency, distance;
  int falls = 0, errors = 0;
  std::vector<std::string> genome_errors;  // "genome <id>: <error>" per failed trial
  // The run's champion, if this generation's best became it (champion.genome.yaml rewritten).
  std::optional<evolution::GenomeFile> new_champion;
  gait::Score new_champion_score;  // its score, when new_champion
  double best_ever = 0;
};

class EvolutionRun {
 public:
  // A new run in options.out (or the default directory), or the run in options.resume; the
  // directory is locked for the object's life. BadInput for a directory that holds another
  // run, a run file or checkpoint that cannot be read, or a locked directory.
  explicit EvolutionRun(const EvolutionOptions& options);

  const RunFile& run() const { return run_; }
  const std::filesystem::path& dir() const { return dir_; }
  evolution::Population& population() { return *population_; }
  bool finished() const { return population_->generation() >= run_.generations; }
  double best_ever() const { return best_ever_; }

  // Scores the current generation with `outcomes` (genomes() order), evaluated in `seconds`,
  // breeds the next and writes the files. BadInput, with nothing written and the population
  // unchanged, when every trial failed: no generation is bred from no scores.
  GenerationRecord record(const std::vector<evolution::Outcome>& outcomes, double seconds);

 private:
  RunFile run_;
  std::filesystem::path dir_;
  std::unique_ptr<RunDirectoryLock> lock_;
  std::optional<evolution::Population> population_;
  double best_ever_ = 0;
};

}  // namespace taugait::evolution_service
