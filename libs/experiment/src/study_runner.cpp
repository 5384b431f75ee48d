#include <taugait/experiment/study_runner.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <utility>

namespace taugait::experiment {

namespace fs = std::filesystem;

namespace {

StudyScheduler schedule(const StudyPlan& plan, const fs::path& dir, unsigned parallel_runs, const RunFiles& files) {
  const std::vector<StudyRun> runs = study_runs(plan, dir);
  std::map<std::string, std::uint32_t> finished;
  for (const auto& r : runs) finished[r.id()] = files.finished_generations(r.dir);
  return StudyScheduler(runs, finished, plan.generations, parallel_runs);
}

}  // namespace

StudyRunner::StudyRunner(const StudyPlan& plan, const fs::path& dir, StudySession session,
                         process::RunSupervisor& supervisor, const RunFiles& files)
    : plan_(plan),
      session_(std::move(session)),
      supervisor_(supervisor),
      files_(files),
      scheduler_(schedule(plan, dir, session_.parallel_runs, files)) {}

bool StudyRunner::progress(const std::string& wire_run_id, std::uint32_t generation, double best_fitness_ever) {
  if (wire_run_id.empty()) return false;
  // A run's wire id is in its run.yaml, which its service writes as it starts: look again when
  // an id is new.
  if (!study_run_of_.count(wire_run_id)) {
    for (const auto& r : scheduler_.active()) study_run_of_[files_.wire_run_id(r.dir)] = r.id();
  }
  const auto named = study_run_of_.find(wire_run_id);
  if (named == study_run_of_.end()) return false;
  const auto& active = scheduler_.active();
  if (std::none_of(active.begin(), active.end(), [&](const StudyRun& r) { return r.id() == named->second; }))
    return false;  // a late report of a run that has exited
  latest_[named->second] = RunningRun{named->second, true, generation, best_fitness_ever};
  return scheduler_.progress(named->second, generation);
}

StudyRunner::Step StudyRunner::step() {
  Step step;
  for (const process::ServiceExit& e : supervisor_.take_exits()) {
    const auto& active = scheduler_.active();
    const auto run = std::find_if(active.begin(), active.end(), [&](const StudyRun& r) { return r.id() == e.name; });
    if (run == active.end()) continue;  // every service this runner starts is an active run
    const std::uint32_t done = files_.finished_generations(run->dir);
    scheduler_.exited(e.name, e.status, done);
    latest_.erase(e.name);
    if (e.status != 0 || done < plan_.generations)
      step.problems.push_back(fmt::format("run {} stopped at generation {} (status {})", e.name, done, e.status));
    step.changed = true;
  }
  if (scheduler_.failed()) return step;
  for (const StudyRun& r : scheduler_.start()) {
    supervisor_.start_service(r.id(), service_arguments(r));
    step.changed = true;
  }
  return step;
}

StudyProgress StudyRunner::progress_inputs(double elapsed_seconds, bool blind) const {
  StudyProgress line;
  line.finished_generations = scheduler_.finished_generations();
  line.total_generations = scheduler_.total_generations();
  line.generations_this_session = scheduler_.generations_this_session();
  line.elapsed_seconds = elapsed_seconds;
  line.population = plan_.population;
  line.generations_per_run = plan_.generations;
  line.blind = blind;
  for (const auto& r : scheduler_.active()) {
    const auto it = latest_.find(r.id());
    line.running.push_back(it == latest_.end() ? RunningRun{r.id()} : it->second);
  }
  return line;
}

std::vector<std::string> StudyRunner::service_arguments(const StudyRun& run) const {
  std::vector<std::string> args = session_.common_arguments;
  args.insert(args.end(), {"evolution", "--generations", std::to_string(plan_.generations)});
  if (files_.has_checkpoint(run.dir)) {
    args.insert(args.end(), {"--resume", run.dir.string()});
    if (session_.allow_other_binary) args.push_back("--allow-other-binary");
  } else {
    args.insert(args.end(),
                {"--out", run.dir.string(), "--method", run.method, "--seed", std::to_string(run.seed), "--population",
                 std::to_string(plan_.population), "--neat", plan_.neat_config, "--config-dir", plan_.config_dir});
  }
  return args;
}

}  // namespace taugait::experiment
