// A study as data: configs/experiments/<name>.yaml names the methods, the runs, the budget, the
// primary endpoint and the study's changes to the NEAT, substrate, trial, physics and servo
// configs. Beginning a study writes its own copy of every config, with those changes made,
// under <study>/configs/: the runs, the workers and the analysis read only that copy, so a
// study's configs travel (and are committed) with its results.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <taugait/config/config_set.hpp>

namespace taugait::experiment {

// What the report tests first, fixed before the study runs.
enum class PrimaryEndpoint {
  last20_mean,  // the population's mean F, averaged over the last 20 generations
  final_best,   // the best F of the last generation (for an uncapped fitness, which keeps improving)
  // per run, the share of its final population's best 10 genomes that keep F >= 5 in >= 90 of
  // 100 seeded perturbations (960 Hz physics in every other one): `experiment robustness` measures it
  robust_top10,
};
std::string endpoint_name(PrimaryEndpoint e);
PrimaryEndpoint endpoint_from_name(const std::string& name);  // BadInput naming the choices

// The config files a study may change, by the name an experiment file uses for them.
struct ConfigFile {
  const char* key;        // in the experiment file's `overrides`
  std::string_view path;  // under a config directory (config::config_file)
};
inline constexpr ConfigFile kOverridableConfigs[] = {{"substrate", config::config_file::substrate},
                                                     {"trial", config::config_file::trial},
                                                     {"physics", config::config_file::physics},
                                                     {"servo", config::config_file::servo}};

struct ExperimentDefinition {
  std::string name;         // the file's stem unless it says otherwise
  std::string description;  // what the variant asks, for the report
  std::vector<std::string> methods{"hyperneat", "tau-hyperneat"};
  std::uint32_t runs = 5, generations = 100, population = 100;
  std::uint64_t seed = 1;
  PrimaryEndpoint primary_endpoint = PrimaryEndpoint::last20_mean;
  std::string neat = "paper.yaml";              // the base NEAT file, in <config dir>/neat/
  std::map<std::string, YAML::Node> overrides;  // "neat" or a kOverridableConfigs key -> mapping
};

// Strict: an unknown key, method, endpoint or config name is a BadInput naming the file.
ExperimentDefinition load_experiment(const std::filesystem::path& file);
// A NAME means <config dir>/experiments/NAME.yaml; anything with a '/' or ending in .yaml is a
// file. BadInput listing the known names when there is no such experiment.
std::filesystem::path find_experiment(const std::string& name_or_file, const std::string& config_dir);
std::vector<std::string> known_experiments(const std::string& config_dir);

// Writes <out>/{robot,sim,substrate,neat}/ from `base_config_dir` with the definition's overrides
// applied to top-level keys (a file without overrides is copied as it is), then loads every
// written file with its strict loader, so a bad override fails here, naming the experiment, the
// config and the key. The NEAT base is `neat_file` when given, else <base>/neat/<e.neat>; returns
// the NEAT file written (<out>/neat/<its name>).
std::filesystem::path write_study_configs(const ExperimentDefinition& e, const std::filesystem::path& file,
                                          const std::string& base_config_dir, const std::filesystem::path& out,
                                          const std::filesystem::path& neat_file = {});

}  // namespace taugait::experiment
