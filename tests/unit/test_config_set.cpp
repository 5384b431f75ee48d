// ConfigSet: which directory a set-up's configs come from, and that each file it names is where
// the repository keeps it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <taugait/errors/errors.hpp>

#include <taugait/config/config_set.hpp>
#include <taugait/config/data_dir.hpp>

#include "scoped_env.hpp"

namespace fs = std::filesystem;
using taugait::config::ConfigSet;
using taugait::test::ScopedEnv;

namespace {

struct ConfigDirEnv : ScopedEnv {
  explicit ConfigDirEnv(const char* value) : ScopedEnv("TAUGAIT_CONFIG_DIR", value) {}
};

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "x";
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const taugait::BadInput& e) {
    return e.what();
  }
  return "(no BadInput)";
}

}  // namespace

TEST(ConfigSet, TheDefaultIsTheEnvironmentsThenTheDataDirectorysAndAGivenRootWins) {
  {
    ConfigDirEnv env(nullptr);
    EXPECT_EQ(ConfigSet().root(), taugait::config::data_dir() / "configs");
  }
  {
    ConfigDirEnv env("");  // set but empty: as if unset
    EXPECT_EQ(ConfigSet().root(), taugait::config::data_dir() / "configs");
  }
  ConfigDirEnv env("/elsewhere/configs");
  EXPECT_EQ(ConfigSet().root(), fs::path("/elsewhere/configs"));
  EXPECT_EQ(ConfigSet("").root(), fs::path("/elsewhere/configs"));
  EXPECT_EQ(ConfigSet("study/configs").root(), fs::path("study/configs"));
}

TEST(ConfigSet, NamesEachFileUnderItsRoot) {
  const ConfigSet c("run/configs");
  EXPECT_EQ(c.robot_urdf(), fs::path("run/configs/robot/quadratot.urdf"));
  EXPECT_EQ(c.servo(), fs::path("run/configs/robot/ax12a.yaml"));
  EXPECT_EQ(c.physics(), fs::path("run/configs/sim/bullet.yaml"));
  EXPECT_EQ(c.trial(), fs::path("run/configs/sim/trial.yaml"));
  EXPECT_EQ(c.substrate(), fs::path("run/configs/substrate/quadratot.yaml"));
  EXPECT_EQ(c.hardware(), fs::path("run/configs/hardware/quadratot.yaml"));
  EXPECT_EQ(c.neat(), fs::path("run/configs/neat/paper.yaml"));
  EXPECT_EQ(c.neat("paper-code"), fs::path("run/configs/neat/paper-code.yaml"));
}

TEST(ConfigSet, EveryFileItNamesIsInTheRepositorysConfigs) {
  const ConfigSet c(taugait::config::data_dir() / "configs");
  for (const fs::path& f : {c.robot_urdf(), c.servo(), c.physics(), c.trial(), c.substrate(), c.hardware(), c.neat()})
    EXPECT_TRUE(fs::is_regular_file(f)) << f;
}

TEST(ConfigSet, ARobotsFilesAreInItsOwnDirectory) {
  ScopedEnv robot("TAUGAIT_ROBOT", nullptr);
  const fs::path root = fs::path(::testing::TempDir()) / "config-set-robots";
  fs::remove_all(root);
  for (const char* f : {"robot.urdf", "hardware.yaml", "substrate.yaml", "legs.yaml"})
    touch(root / "robots/hexapod" / f);
  const ConfigSet c(root, "hexapod");
  EXPECT_EQ(c.robot(), "hexapod");
  EXPECT_TRUE(c.robot_has_own_dir());
  EXPECT_EQ(c.robot_urdf(), root / "robots/hexapod/robot.urdf");
  EXPECT_EQ(c.hardware(), root / "robots/hexapod/hardware.yaml");
  EXPECT_EQ(c.substrate(), root / "robots/hexapod/substrate.yaml");
  EXPECT_EQ(c.legs(), root / "robots/hexapod/legs.yaml");
  EXPECT_EQ(c.servo(), root / "robot/ax12a.yaml") << "the servo model and the trial are the set-up's";
  EXPECT_EQ(c.trial(), root / "sim/trial.yaml");
  EXPECT_EQ(c.setup_files(),
            (std::vector<std::string>{"robots/hexapod/robot.urdf", "robot/ax12a.yaml", "sim/bullet.yaml",
                                      "sim/trial.yaml", "robots/hexapod/substrate.yaml", "robots/hexapod/legs.yaml"}));
  // Without a legs file the trial's legs count, and the fingerprint does not name one.
  fs::remove(root / "robots/hexapod/legs.yaml");
  EXPECT_EQ(ConfigSet(root, "hexapod").legs(), fs::path());
  EXPECT_EQ(ConfigSet(root, "hexapod").setup_files().size(), 5u);
}

TEST(ConfigSet, TheQuadratotKeepsItsPlacesBeforeRobotsUnlessItHasADirectory) {
  ScopedEnv robot("TAUGAIT_ROBOT", nullptr);
  const fs::path root = fs::path(::testing::TempDir()) / "config-set-legacy";
  fs::remove_all(root);
  const ConfigSet legacy(root);
  EXPECT_EQ(legacy.robot(), "quadratot");
  EXPECT_FALSE(legacy.robot_has_own_dir());
  EXPECT_EQ(legacy.legs(), fs::path());
  EXPECT_EQ(legacy.setup_files(),
            (std::vector<std::string>{"robot/quadratot.urdf", "robot/ax12a.yaml", "sim/bullet.yaml", "sim/trial.yaml",
                                      "substrate/quadratot.yaml"}))
      << "a study's copy fingerprints as it did";
  touch(root / "robots/quadratot/robot.urdf");
  EXPECT_EQ(ConfigSet(root).robot_urdf(), root / "robots/quadratot/robot.urdf");
}

TEST(ConfigSet, TheRobotComesFromTheEnvironmentAndAnUnknownOneIsNamedWithThoseThereAre) {
  const fs::path root = fs::path(::testing::TempDir()) / "config-set-env";
  fs::remove_all(root);
  touch(root / "robots/hexapod/robot.urdf");
  {
    ScopedEnv robot("TAUGAIT_ROBOT", "hexapod");
    EXPECT_EQ(ConfigSet(root).robot(), "hexapod");
    EXPECT_EQ(ConfigSet(root, "quadratot").robot(), "quadratot") << "a given name wins";
  }
  ScopedEnv robot("TAUGAIT_ROBOT", nullptr);
  EXPECT_EQ(what_of([&] { (void)ConfigSet(root, "biped"); }),
            "no robot 'biped' in " + root.string() + ": " + (root / "robots/biped").string() +
                " is not a directory (robots here: hexapod, quadratot)");
  EXPECT_EQ(what_of([&] { (void)ConfigSet(root, "../hexapod"); }),
            "robot '../hexapod' is not a robot's name (lower-case letters, digits, '-' and '_')");
}

TEST(ConfigSet, TheRepositoryHoldsTheHexapodsFiles) {
  const ConfigSet c(taugait::config::data_dir() / "configs", "hexapod");
  for (const fs::path& f : {c.robot_urdf(), c.hardware(), c.substrate(), c.legs()})
    EXPECT_TRUE(fs::is_regular_file(f)) << f;
}
