#include <taugait/experiment/study_scheduler.hpp>

#include <algorithm>
#include <stdexcept>

namespace taugait::experiment {

StudyScheduler::StudyScheduler(const std::vector<StudyRun>& runs, const std::map<std::string, std::uint32_t>& finished,
                               std::uint32_t generations, unsigned parallel_runs)
    : generations_(generations), parallel_(std::max(1u, parallel_runs)) {
  for (const auto& r : runs) {
    const auto it = finished.find(r.id());
    finished_[r.id()] = it == finished.end() ? 0 : it->second;
    if (finished_[r.id()] < generations_) pending_.push_back(r);
  }
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const StudyRun& a, const StudyRun& b) { return a.index < b.index; });
  to_evolve_ = pending_.size();
}

std::vector<StudyRun> StudyScheduler::start() {
  std::vector<StudyRun> started;
  while (failed_ == 0 && active_.size() < parallel_ && !pending_.empty()) {
    active_.push_back(pending_.front());
    started.push_back(pending_.front());
    pending_.pop_front();
  }
  return started;
}

bool StudyScheduler::progress(const std::string& run, std::uint32_t generation) {
  const auto it = finished_.find(run);
  if (it == finished_.end() || generation <= it->second) return false;
  session_ += std::min(generation, generations_) - std::min(it->second, generations_);
  it->second = generation;
  return true;
}

void StudyScheduler::exited(const std::string& run, int status, std::uint32_t finished) {
  const auto it = std::find_if(active_.begin(), active_.end(), [&](const StudyRun& r) { return r.id() == run; });
  if (it == active_.end()) throw std::logic_error("study run " + run + " exited but was not running");
  active_.erase(it);
  // The directory is the truth (a progress report may have been lost).
  progress(run, finished);
  if ((status != 0 || finished < generations_) && failed_ == 0) {
    failed_ = status != 0 ? status : 1;
    failed_run_ = run;
  }
}

double StudyScheduler::finished_generations() const {
  double s = 0;
  for (const auto& [id, g] : finished_) s += std::min(g, generations_);
  return s;
}

}  // namespace taugait::experiment
