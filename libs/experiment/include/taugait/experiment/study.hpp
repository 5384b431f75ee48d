// A study: the same evolution repeated `runs` times for each method, every run a normal run
// directory of the evolution service, all of them under one study directory:
//   study.yaml           the plan (methods, runs, budget, seeds, configs), for --resume
//   <method>-<k>/        run k of a method (run.yaml, checkpoint.yaml, generations.csv, champion)
//   analysis/            what is computed from the finished runs (CSV), figures/, report.md
// Run k of every method uses seed `seed + k - 1`, so the methods are compared on the same seeds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace taugait::experiment {

struct StudyPlan {
  std::string name = "paper";
  std::vector<std::string> methods{"hyperneat", "tau-hyperneat"};
  std::uint32_t runs = 5;
  std::uint32_t generations = 100;
  std::uint32_t population = 100;
  std::uint64_t seed = 1;
  std::string description;                       // what the experiment asks (its file's description)
  std::string primary_endpoint = "last20_mean";  // experiment::PrimaryEndpoint, fixed before the runs
  std::string neat_config;                       // the NEAT parameters (configs/neat/paper.yaml: Table 1)
  std::string config_dir;  // robot, sim and substrate configs (a study's own copy: <study>/configs)
  // What the runs were made with, recorded when the study began (empty in older study files):
  std::string source_commit;      // git commit of the source tree ("-dirty" with local changes)
  std::string setup_fingerprint;  // gait::setup_fingerprint of config_dir
  std::string
      neat_config_hash;  // experiment::neat_config_hash of the NEAT parameters (older forms: of the file's bytes)
};

struct StudyRun {
  std::string method;
  std::uint32_t index = 1;  // 1-based
  std::uint64_t seed = 1;
  std::filesystem::path dir;
  std::string id() const { return method + "-" + std::to_string(index); }
};

// Every run of the plan, methods outermost in the plan's order, runs 1..n within.
std::vector<StudyRun> study_runs(const StudyPlan& plan, const std::filesystem::path& study_dir);

void write_study_file(const std::filesystem::path& study_dir, const StudyPlan& plan);
// BadInput naming the file and the field for a missing, unreadable or inconsistent study.yaml.
StudyPlan read_study_file(const std::filesystem::path& study_dir);

// Generations a run directory has finished (its newest readable checkpoint's generation); 0 when
// it has none. BadInput if it has checkpoints but none is readable.
std::uint32_t finished_generations(const std::filesystem::path& run_dir);

// Which binaries computed a run: the commit of each session (start or resume) its run.yaml lists,
// and whether a session was forced past a binary check (--allow-other-binary). Empty commits: the
// run predates session records. BadInput when run.yaml is missing or unreadable.
struct RunProvenance {
  std::vector<std::string> commits;  // per session, in order
  bool other_binary = false;
};
RunProvenance read_run_provenance(const std::filesystem::path& run_dir);

}  // namespace taugait::experiment
