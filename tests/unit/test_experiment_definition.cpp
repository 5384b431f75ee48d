// Studies as data: every shipped experiment file loads; a study's own configs carry exactly the
// overrides (and nothing else changes); a bad experiment file or override is named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/experiment/experiment_definition.hpp>
#include <taugait/sim/sim_config.hpp>

namespace fs = std::filesystem;
using namespace taugait;
using experiment::ExperimentDefinition;

namespace {
const std::string kConfigs = std::string(TAUGAIT_SOURCE_DIR) + "/configs";

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("experiment_def_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
fs::path write(const fs::path& dir, const std::string& name, const std::string& body) {
  std::ofstream(dir / name) << body;
  return dir / name;
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const evolution::InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ExperimentDefinition, EveryShippedExperimentLoadsAndWritesValidConfigs) {
  const auto names = experiment::known_experiments(kConfigs);
  for (const char* required :
       {"paper", "free-rhythm", "uncapped", "tau-zero", "free-rhythm-tau-fixed", "speciation-control", "paper-code"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  for (const auto& name : names) {
    const fs::path file = experiment::find_experiment(name, kConfigs);
    const ExperimentDefinition e = experiment::load_experiment(file);
    EXPECT_EQ(e.name, name);
    EXPECT_FALSE(e.description.empty()) << name;
    const fs::path out = fresh("shipped") / name;
    EXPECT_NO_THROW(experiment::write_study_configs(e, file, kConfigs, out)) << name;
  }
  const auto paper = experiment::load_experiment(experiment::find_experiment("paper", kConfigs));
  EXPECT_EQ(paper.runs, 5u);  // the paper's own sample size
  EXPECT_EQ(paper.methods, (std::vector<std::string>{"hyperneat", "tau-hyperneat"}));
  EXPECT_TRUE(paper.overrides.empty());
  EXPECT_EQ(experiment::load_experiment(experiment::find_experiment("uncapped", kConfigs)).primary_endpoint,
            experiment::PrimaryEndpoint::final_best);
}

TEST(ExperimentDefinition, TheStudysConfigsCarryTheOverridesAndNothingElseChanges) {
  const fs::path d = fresh("overrides");
  const fs::path file = write(d, "mix.yaml",
                              "description: a mix\n"
                              "overrides:\n"
                              "  substrate: {oscillator: false, max_delay_ticks: 4}\n"
                              "  trial: {distance_cap: false, combine: product}\n"
                              "  neat: {target_species: 5}\n");
  const auto e = experiment::load_experiment(file);
  EXPECT_EQ(e.name, "mix");
  const fs::path neat = experiment::write_study_configs(e, file, kConfigs, d / "configs");
  EXPECT_EQ(neat, d / "configs" / "neat" / "paper.yaml");
  const auto layout = evolution::load_substrate_layout(d / "configs" / "substrate" / "quadratot.yaml");
  EXPECT_FALSE(layout.oscillator);
  EXPECT_EQ(layout.inputs.size(), 11u);  // the drive cells stay, carrying a bias
  EXPECT_EQ(layout.max_delay_ticks, 4u);
  EXPECT_EQ(layout.weight_threshold, 0.0111);  // untouched keys keep their values
  const auto trial = sim::load_trial_params((d / "configs" / "sim" / "trial.yaml").string());
  EXPECT_FALSE(trial.distance_cap);
  EXPECT_EQ(trial.combine, sim::FitnessCombination::product);
  EXPECT_EQ(trial.frequency_sigma, 0.7);
  EXPECT_EQ(evolution::load_neat_config(neat.string()).target_species, 5u);
  // Files without overrides are copied byte for byte (their comments too).
  for (const char* f : {"robot/quadratot.urdf", "robot/ax12a.yaml", "sim/bullet.yaml"})
    EXPECT_EQ(text(d / "configs" / f), text(fs::path(kConfigs) / f)) << f;
  EXPECT_NE(text(d / "configs" / "sim" / "trial.yaml").find("for the experiment 'mix'"), std::string::npos);
}

TEST(ExperimentDefinition, BadFilesAndOverridesAreNamed) {
  const fs::path d = fresh("bad");
  auto load = [&](const std::string& body) {
    return error_of([&] { experiment::load_experiment(write(d, "bad.yaml", body)); });
  };
  EXPECT_NE(load("runs: 5\nrun: 3\n").find("key 'run': unknown setting"), std::string::npos);
  EXPECT_NE(load("methods: [hyperneat, neat]\n").find("unknown method 'neat'"), std::string::npos);
  EXPECT_NE(load("methods: [hyperneat, hyperneat]\n").find("appears twice"), std::string::npos);
  EXPECT_NE(load("primary_endpoint: best\n").find("last20_mean, final_best"), std::string::npos);
  EXPECT_NE(load("overrides: {robot: {mass: 2}}\n").find("'robot' is not a config"), std::string::npos);
  EXPECT_NE(load("runs: 0\n").find("key 'runs'"), std::string::npos);
  // An override the config's own loader refuses: named with the experiment, the file and the key.
  const fs::path file = write(d, "typo.yaml", "overrides:\n  trial: {frequency_sigmaa: 0.5}\n");
  const std::string why = error_of(
      [&] { experiment::write_study_configs(experiment::load_experiment(file), file, kConfigs, d / "configs"); });
  EXPECT_NE(why.find("experiment 'typo'"), std::string::npos) << why;
  EXPECT_NE(why.find("frequency_sigmaa"), std::string::npos) << why;
  const fs::path neat = write(d, "neat.yaml", "neat: nope.yaml\n");
  EXPECT_NE(error_of([&] {
              experiment::write_study_configs(experiment::load_experiment(neat), neat, kConfigs, d / "configs2");
            }).find("key 'neat'"),
            std::string::npos);
  const std::string missing = error_of([&] { experiment::find_experiment("free-rythm", kConfigs); });
  EXPECT_NE(missing.find("no experiment 'free-rythm'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("free-rhythm"), std::string::npos) << missing;  // the known ones are listed
}
