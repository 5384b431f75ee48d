// One session of a study's evolution, as a core with explicit inputs: which runs' evolution
// services to start and when (StudyScheduler), starting them (process::RunSupervisor), each
// service's progress reports mapped to the study's run names, and each exit checked against the
// generations its directory holds. It owns no DDS reader, clock or timer: `taugait experiment run`
// feeds it the progress messages it reads and calls step() on its timer, and unit tests drive it
// with a fake launcher and fake run files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <taugait/experiment/study.hpp>
#include <taugait/experiment/study_progress.hpp>
#include <taugait/experiment/study_scheduler.hpp>
#include <taugait/process/run_supervisor.hpp>

namespace taugait::experiment {

// What the runner reads from a run's directory: the run files in `taugait experiment run`, fakes
// in tests.
class RunFiles {
 public:
  virtual ~RunFiles() = default;
  virtual bool has_checkpoint(const std::filesystem::path& run_dir) const = 0;
  // The generations its checkpoint holds (0 without one).
  virtual std::uint32_t finished_generations(const std::filesystem::path& run_dir) const = 0;
  // The run id its service wrote to run.yaml (what its progress messages carry); "" before that.
  virtual std::string wire_run_id(const std::filesystem::path& run_dir) const = 0;
};

// How this session runs the study's services.
struct StudySession {
  unsigned parallel_runs = 2;                 // evolution services at once
  bool allow_other_binary = false;            // passed to a resumed run's service
  std::vector<std::string> common_arguments;  // before "evolution" in every service's arguments
};

class StudyRunner {
 public:
  // Every run of `plan` under `dir`, each counted with the generations its files hold now.
  StudyRunner(const StudyPlan& plan, const std::filesystem::path& dir, StudySession session,
              process::RunSupervisor& supervisor, const RunFiles& files);

  // True when nothing is left to evolve, or a run failed and every started one has exited.
  bool done() const { return scheduler_.done(); }
  // 0, or the first failed run's status (1 when it exited 0 short of the study's generations).
  int failed() const { return scheduler_.failed(); }
  const StudyScheduler& scheduler() const { return scheduler_; }

  // A progress report of an evolution service. Reports of runs that are not this study's running
  // ones (another study on the same domain, an empty id) are ignored. True when it is news: a
  // generation the runner had not seen finished.
  bool progress(const std::string& wire_run_id, std::uint32_t generation, double best_fitness_ever);

  struct Step {
    bool changed = false;               // a run exited or started
    std::vector<std::string> problems;  // "run X stopped at generation G (status S)", one per bad exit
  };
  // Takes the services' exits (a run that stopped short of the generations fails the study, which
  // then starts nothing more) and starts the runs the scheduler allows.
  Step step();

  // The progress line's inputs at `elapsed_seconds` into the session.
  StudyProgress progress_inputs(double elapsed_seconds, bool blind) const;

  // The arguments of `run`'s evolution service: a new run's, or a resume's when its directory
  // holds a checkpoint.
  std::vector<std::string> service_arguments(const StudyRun& run) const;

 private:
  StudyPlan plan_;
  StudySession session_;
  process::RunSupervisor& supervisor_;
  const RunFiles& files_;
  StudyScheduler scheduler_;
  std::map<std::string, std::string> study_run_of_;  // wire run id -> the study's run name
  std::map<std::string, RunningRun> latest_;         // by the study's run name
};

}  // namespace taugait::experiment
