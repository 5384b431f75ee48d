// A running study's one-line progress: generations done of the whole study, this session's rate
// and the time left, and each running run's generation with its best F so far. A blind line
// leaves the F out: whoever runs a pre-registered study should not watch the arms race before
// the analysis (`experiment run --blind`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace taugait::experiment {

struct RunningRun {
  std::string id;
  bool reported = false;  // has sent progress yet ("starting" until then)
  std::uint32_t generation = 0;
  double best_ever = 0;
};

struct StudyProgress {
  double finished_generations = 0, total_generations = 0;  // the whole study's
  std::uint64_t generations_this_session = 0;
  double elapsed_seconds = 0;  // of this session
  std::uint32_t population = 0, generations_per_run = 0;
  std::vector<RunningRun> running;
  bool blind = false;
};

// "[####----] 120/600 generations 20.0%  33.1 trials/s  ETA 1h02m |  tau-hyperneat-3 12/100 best 9.61"
std::string study_progress_line(const StudyProgress& p);

}  // namespace taugait::experiment
