#include <taugait/evolution_service/evolution_run.hpp>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <optional>

#include <taugait/build_info/build_info.hpp>
#include <taugait/config/config_set.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution_service/generation_table.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/gait/joint_roles.hpp>
#include <taugait/gait/setup_fingerprint.hpp>

namespace taugait::evolution_service {

namespace fs = std::filesystem;
namespace ev = evolution;

namespace {

Moments moments(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  m.best = *std::max_element(v.begin(), v.end());
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.stddev += (x - m.mean) * (x - m.mean);
  m.stddev = std::sqrt(m.stddev / static_cast<double>(v.size()));
  return m;
}

// Drops the rows of generations at or after `generation` (written after the checkpoint resumed from).
void keep_generations_before(const fs::path& csv, std::uint32_t generation) {
  std::ifstream in(csv);
  if (!in) return;
  std::string kept, line;
  std::size_t dropped = 0;
  for (bool header = true; std::getline(in, line); header = false) {
    if (!header && !line.empty() && std::strtoul(line.c_str(), nullptr, 10) >= generation) {
      ++dropped;
      continue;
    }
    kept += line + "\n";
  }
  in.close();
  if (dropped) {
    spdlog::info("{}: {} row(s) after the checkpoint dropped; they are computed again", csv.string(), dropped);
    ev::write_file_atomically(csv, kept);
  }
}

}  // namespace

namespace {
RunSession this_session(std::string setup_fingerprint) {
  RunSession s;
  s.commit = std::string(build_info::commit());
  s.build_type = std::string(build_info::build_type());
  s.setup_fingerprint = std::move(setup_fingerprint);
  s.started = fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr)));
  return s;
}
}  // namespace

EvolutionRun::EvolutionRun(const EvolutionOptions& o) {
  if (!o.resume.empty()) {
    dir_ = o.resume;
    run_ = read_run_file(dir_);
    lock_ = std::make_unique<RunDirectoryLock>(dir_);  // before anything in it is read for writing or rewritten
    if (const std::string robot = config::ConfigSet(run_.config_dir).robot(); robot != run_.robot)
      throw BadInput(fmt::format("cannot resume '{}': the run evolves robot '{}', not '{}'; resume it with --robot {}",
                                 dir_.string(), run_.robot, robot, run_.robot));
    // A run that moved, or whose configs changed, would go on with another problem than it began with.
    const std::string now = gait::setup_fingerprint(run_.config_dir);
    if (!run_.setup_fingerprint.empty()) {
      // In the run's own form: a run begun by a build with the legacy hash compares as it was made.
      const bool current = run_.setup_fingerprint.rfind(std::string(gait::kFormat) + " ", 0) == 0;
      const std::string same_form = current ? now : gait::setup_fingerprint(run_.config_dir, run_.setup_fingerprint);
      if (const std::string differ = gait::fingerprint_difference(same_form, run_.setup_fingerprint); !differ.empty())
        throw BadInput(fmt::format(
            "cannot resume '{}': the configs in '{}' are not those the run started with ({} differ{}); put the run "
            "back beside its configs, or restore them",
            dir_.string(), run_.config_dir, differ, differ.find(',') == std::string::npos ? "s" : ""));
    }
    // One run, one binary: a resume by another build would mix two programs' results in one run.
    RunSession session = this_session(now);
    if (!run_.sessions.empty()) {
      const RunSession& last = run_.sessions.back();
      if (last.commit != session.commit || last.build_type != session.build_type) {
        if (!o.allow_other_binary)
          throw BadInput(fmt::format(
              "cannot resume '{}': its last session was computed by commit {} ({} build), this binary is {} ({} "
              "build); resuming would mix two programs' results in one run. Resume with that binary, or pass "
              "--allow-other-binary to go on anyway (run.yaml then records it)",
              dir_.string(), last.commit, last.build_type, session.commit, session.build_type));
        session.other_binary = true;
        spdlog::warn("resuming {} with another binary ({} {}) than its last session ({} {}), as asked", dir_.string(),
                     session.commit, session.build_type, last.commit, last.build_type);
      }
    } else {
      spdlog::info("{}: its earlier sessions did not record their binary; this one does", dir_.string());
    }
    const ev::LoadedCheckpoint loaded = ev::load_run_checkpoint(dir_);
    if (!loaded.refused.empty()) {
      spdlog::error("{}; resuming from the previous checkpoint '{}' (generation {}) instead", loaded.refused,
                    loaded.file.string(), loaded.checkpoint.state.generation);
    }
    const ev::Checkpoint& cp = loaded.checkpoint;
    population_.emplace(cp.config, cp.state);
    keep_generations_before(dir_ / "generations.csv", cp.state.generation);
    if (o.generations) run_.generations = *o.generations;  // extend (or shorten) the budget
    run_.sessions.push_back(std::move(session));
    write_run_file(dir_, run_);
    spdlog::info("resuming run {} at generation {} of {}", run_.run_id, population_->generation(), run_.generations);
  } else {
    run_.method = o.method;
    run_.seed = o.seed;
    run_.local = o.local;
    // Absolute, so that a resume from another working directory reads the same files.
    const config::ConfigSet configs(fs::absolute(config::ConfigSet(o.config_dir).root()).lexically_normal());
    run_.config_dir = configs.root().string();
    run_.robot = configs.robot();
    run_.neat_config =
        o.neat_config.empty() ? configs.neat().string() : fs::absolute(o.neat_config).lexically_normal().string();
    ev::NeatConfig config = ev::load_neat_config(run_.neat_config);
    if (o.population) config.population_size = *o.population;
    if (o.generations) config.generations = *o.generations;
    run_.generations = config.generations;
    run_.population = config.population_size;
    dir_ = o.out.empty() ? default_run_directory(o.method, o.seed) : o.out;
    check_new_run_directory(dir_);
    fs::create_directories(dir_);
    lock_ = std::make_unique<RunDirectoryLock>(dir_);
    check_new_run_directory(dir_);  // again under the lock: another service may have started it
    run_.run_id = new_run_id(dir_);
    run_.setup_fingerprint = gait::setup_fingerprint(run_.config_dir);
    run_.sessions = {this_session(run_.setup_fingerprint)};
    const ev::Method method = ev::method_from_name(run_.method);
    const auto layout = gait::load_gait_substrate(configs.substrate());
    population_.emplace(config, ev::cppn_inputs(layout), ev::cppn_outputs(method), run_.seed);
    write_run_file(dir_, run_);
    std::ofstream(dir_ / "generations.csv") << generation_csv_header();
  }
  best_ever_ = population_->champion() ? population_->champion()->fitness : 0;
}

GenerationRecord EvolutionRun::record(const std::vector<ev::Outcome>& outcomes, double seconds) {
  ev::Population& population = *population_;
  GenerationRecord r;
  r.generation = population.generation();
  const std::uint32_t g = r.generation;
  // Every outcome read as a score first: one from another evaluator stops the run before anything is written.
  std::vector<gait::Score> scores;
  scores.reserve(outcomes.size());
  std::optional<std::size_t> legs;  // of the first scored trial; every other must score as many
  for (const ev::Outcome& out : outcomes) {
    scores.push_back(gait::score_of(out));
    if (!out.error.empty()) continue;
    if (!legs) legs = scores.back().leg_frequency.size();
    if (scores.back().leg_frequency.size() != *legs)
      throw BadInput(
          fmt::format("an outcome scores {} legs where the generation's others score {}: its "
                      "evaluator runs another robot's trial",
                      scores.back().leg_frequency.size(), *legs));
  }
  std::vector<double> f, fd, fm, dist;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& out = outcomes[i];
    if (!out.error.empty()) {
      ++r.errors;
      r.genome_errors.push_back(fmt::format("genome {}: {}", population.genomes()[i].id, out.error));
    }
    f.push_back(out.fitness);
    fd.push_back(scores[i].fitness_distance);
    fm.push_back(scores[i].fitness_frequency);
    dist.push_back(scores[i].distance);
    r.falls += scores[i].fell;
  }
  // A generation in which no trial could run is no generation: stop before breeding from it,
  // so the checkpoint stays at the last real one and the reason reaches the user.
  if (!outcomes.empty() && r.errors == static_cast<int>(outcomes.size())) {
    throw BadInput(fmt::format(
        "every trial of generation {} failed ({} of {}), e.g. genome {}: {}; the run stops at generation {} "
        "(its checkpoint is kept)",
        g, r.errors, outcomes.size(), population.genomes()[0].id, outcomes[0].error, g));
  }
  const std::size_t best = static_cast<std::size_t>(std::max_element(f.begin(), f.end()) - f.begin());
  const ev::Genome best_genome = population.genomes()[best];
  r.stats = population.advance(f);  // F's best, mean and std are the population's own statistics
  if (f[best] > best_ever_ || g == 0) {
    best_ever_ = std::max(best_ever_, f[best]);
    ev::GenomeFile file{best_genome, run_.method, gait::champion_info(scores[best], g)};
    ev::save_genome(dir_ / "champion.genome.yaml", file);
    r.new_champion = std::move(file);
    r.new_champion_score = scores[best];
  }
  r.best_ever = best_ever_;
  r.fitness_distance = moments(fd);
  r.fitness_frequency = moments(fm);
  r.distance = moments(dist);
  std::ofstream(dir_ / "generations.csv", std::ios::app) << generation_csv_row({r, f.size(), seconds});
  ev::save_run_checkpoint(dir_, population.config(), population.state());
  return r;
}

}  // namespace taugait::evolution_service
