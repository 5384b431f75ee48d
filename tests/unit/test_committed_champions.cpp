// Every committed champion, replayed in its run's own configs by this binary, scores the F and
// distance its file stores, bit for bit: the simulator, the trial and the decoder have not moved
// under the committed results. A run whose configs are the repository's own (not a copy kept
// with its study) replays while they are unchanged (its fingerprint, e.g. the hexapod's run);
// once they have changed it is counted apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution_service/run_directory.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/gait/score.hpp>
#include <taugait/gait/setup_fingerprint.hpp>

#include "scoped_env.hpp"

using namespace taugait;
namespace fs = std::filesystem;

namespace {

const fs::path kSource(TAUGAIT_SOURCE_DIR);

// The run's config directory as its run.yaml names it when it lies inside the study, or when it
// is the repository's and still holds what the run started with (its set-up fingerprint, with
// the run's robot); else empty (the repository's configs, changed since).
fs::path own_configs(const fs::path& run_dir) {
  const evolution_service::RunFile run = evolution_service::read_run_file(run_dir);
  const fs::path configs = fs::weakly_canonical(run.config_dir);
  const fs::path study = fs::weakly_canonical(run_dir.parent_path());
  const auto [end, _] = std::mismatch(study.begin(), study.end(), configs.begin(), configs.end());
  if (end == study.end()) return configs;
  if (!run.setup_fingerprint.empty() &&
      gait::setup_fingerprint(configs.string(), run.setup_fingerprint) == run.setup_fingerprint)
    return configs;
  return {};
}

}  // namespace

TEST(CommittedChampions, ReplayToTheirStoredFitnessAndDistance) {
  int replayed = 0, not_own = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "docs/results")) {
    if (entry.path().filename() != "champion.genome.yaml") continue;
    const fs::path run_dir = entry.path().parent_path();
    if (!fs::exists(run_dir / "run.yaml")) continue;  // a copy kept beside an analysis
    // The run's robot, as `--robot` would set it.
    const test::ScopedEnv robot("TAUGAIT_ROBOT", evolution_service::read_run_file(run_dir).robot.c_str());
    const fs::path configs = own_configs(run_dir);
    if (configs.empty()) {
      ++not_own;
      continue;
    }
    const evolution::GenomeFile file = evolution::load_genome(entry.path());
    const gait::ChampionInfo stored = gait::read_champion_info(file, entry.path());
    const gait::GaitSetup setup = gait::load_gait_setup(evolution::method_from_name(file.method), configs.string());
    const gait::Score now = gait::score_of(gait::run_gait_trial(file.genome, setup));
    const std::string what = entry.path().lexically_relative(kSource).string();
    EXPECT_EQ(now.fitness, stored.score.fitness) << what;
    EXPECT_EQ(now.distance, stored.score.distance) << what;
    ++replayed;
  }
  std::cout << replayed << " champions replayed, " << not_own << " left out (configs not kept with the study)\n";
  EXPECT_GE(replayed, 100);
}
