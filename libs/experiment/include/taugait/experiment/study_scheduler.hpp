// Which runs of a study run when, and what is done: the decisions of `experiment run`, with no
// processes, DDS or clock. The shell starts the runs it is told to, reports each one's progress
// and exit, and shows the counts; unit tests drive it directly.
//
// Rules:
//  - Unfinished runs start in index order across methods (run 1 of every method, then run 2, ...),
//    so a study stopped half-way has every method half done, never one method complete and the
//    other not started.
//  - At most `parallel_runs` at once.
//  - A run that exits with a non-zero status or short of the study's generations fails the
//    study: nothing more starts, and done() once the others have exited or been stopped.
//  - Progress only moves forward: a late or repeated report of an earlier generation is ignored.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include <taugait/experiment/study.hpp>

namespace taugait::experiment {

class StudyScheduler {
 public:
  // `finished` holds each run's finished generations at the start (by StudyRun::id()).
  StudyScheduler(const std::vector<StudyRun>& runs, const std::map<std::string, std::uint32_t>& finished,
                 std::uint32_t generations, unsigned parallel_runs);

  // The runs to start now (and from now on active), in order.
  [[nodiscard]] std::vector<StudyRun> start();
  // A run's service reports `generation` finished; true if that is news.
  bool progress(const std::string& run, std::uint32_t generation);
  // A run's service exited with `status`, its directory holding `finished` generations.
  void exited(const std::string& run, int status, std::uint32_t finished);

  bool done() const { return active_.empty() && (pending_.empty() || failed_ != 0); }
  // 0, or the first failed run's status (1 when it exited 0 short of the generations).
  int failed() const { return failed_; }
  const std::string& failed_run() const { return failed_run_; }
  const std::vector<StudyRun>& active() const { return active_; }
  std::size_t pending() const { return pending_.size(); }
  std::size_t runs() const { return finished_.size(); }
  std::size_t runs_to_evolve() const { return to_evolve_; }

  // Generations finished over all runs (each counted up to the study's), of runs() x generations.
  double finished_generations() const;
  double total_generations() const { return static_cast<double>(finished_.size()) * generations_; }
  // Generations finished since this scheduler started (the session's rate and ETA).
  std::uint32_t generations_this_session() const { return session_; }
  std::uint32_t finished(const std::string& run) const { return finished_.at(run); }

 private:
  std::uint32_t generations_;
  unsigned parallel_;
  std::map<std::string, std::uint32_t> finished_;
  std::deque<StudyRun> pending_;
  std::vector<StudyRun> active_;
  std::size_t to_evolve_ = 0;
  std::uint32_t session_ = 0;
  int failed_ = 0;
  std::string failed_run_;
};

}  // namespace taugait::experiment
