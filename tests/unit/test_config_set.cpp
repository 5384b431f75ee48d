// ConfigSet: which directory a set-up's configs come from, and that each file it names is where
// the repository keeps it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <taugait/config/config_set.hpp>
#include <taugait/config/data_dir.hpp>

namespace fs = std::filesystem;
using taugait::config::ConfigSet;

namespace {

// Sets or clears TAUGAIT_CONFIG_DIR for one test, and puts back what was there.
class ConfigDirEnv {
 public:
  explicit ConfigDirEnv(const char* value) {
    if (const char* v = std::getenv("TAUGAIT_CONFIG_DIR")) saved_ = v, had_ = true;
    value ? setenv("TAUGAIT_CONFIG_DIR", value, 1) : unsetenv("TAUGAIT_CONFIG_DIR");
  }
  ~ConfigDirEnv() { had_ ? setenv("TAUGAIT_CONFIG_DIR", saved_.c_str(), 1) : unsetenv("TAUGAIT_CONFIG_DIR"); }
  ConfigDirEnv(const ConfigDirEnv&) = delete;
  ConfigDirEnv& operator=(const ConfigDirEnv&) = delete;

 private:
  std::string saved_;
  bool had_ = false;
};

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
