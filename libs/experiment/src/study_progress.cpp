#include <taugait/experiment/study_progress.hpp>

#include <fmt/format.h>

#include <taugait/experiment/progress_format.hpp>

namespace taugait::experiment {

std::string study_progress_line(const StudyProgress& p) {
  const double f = p.finished_generations, total = p.total_generations;
  const double seconds_per_generation =
      p.generations_this_session ? p.elapsed_seconds / static_cast<double>(p.generations_this_session) : 0;
  const double trials_per_second =
      p.elapsed_seconds > 0 ? static_cast<double>(p.generations_this_session) * p.population / p.elapsed_seconds : 0.0;
  std::string running;
  for (const RunningRun& r : p.running) {
    if (!r.reported)
      running += fmt::format("  {} starting", r.id);
    else if (p.blind)
      running += fmt::format("  {} {}/{}", r.id, r.generation, p.generations_per_run);
    else
      running += fmt::format("  {} {}/{} best {:.2f}", r.id, r.generation, p.generations_per_run, r.best_ever);
  }
  return fmt::format("[{}] {:.0f}/{:.0f} generations {:.1f}%  {:.1f} trials/s  ETA {} |{}",
                     progress_bar(total > 0 ? f / total : 0, 20), f, total, total > 0 ? 100 * f / total : 0.0,
                     trials_per_second,
                     seconds_per_generation > 0 ? format_duration(seconds_per_generation * (total - f)) : "?", running);
}

}  // namespace taugait::experiment
