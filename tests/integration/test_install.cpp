// An installed taugait (cmake --install) runs from its prefix: it reads the configs installed in
// <prefix>/share/taugait/configs, not the source tree's.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "process.hpp"
#include "run_files.hpp"

using taugait::test::Process;
using taugait::test::read_text;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

TEST(Install, TheInstalledBinaryReadsTheInstalledConfigs) {
  const fs::path prefix = fs::path(::testing::TempDir()) / "taugait_prefix";
  fs::remove_all(prefix);
  Process install({"/usr/bin/cmake", "--install", TAUGAIT_BINARY_DIR, "--prefix", prefix.string()});
  ASSERT_EQ(install.wait(300s).value_or(-1), 0) << install.err();
  ASSERT_TRUE(fs::exists(prefix / "bin" / "taugait"));
  ASSERT_TRUE(fs::exists(prefix / "share" / "taugait" / "scripts" / "plot_study.py"));
  // The installed trial lasts 2 s instead of 6: a trial run by the installed binary shows it.
  const fs::path trial = prefix / "share" / "taugait" / "configs" / "sim" / "trial.yaml";
  std::string text = read_text(trial);
  const auto at = text.find("duration: 6.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "duration: 2.0");
  std::ofstream(trial) << text;
  const fs::path csv = fs::path(::testing::TempDir()) / "installed_trial.csv";
  const std::string genome =
      std::string(TAUGAIT_SOURCE_DIR) + "/docs/results/paper-study/tau-hyperneat-1/champion.genome.yaml";
  Process run({(prefix / "bin" / "taugait").string(), "run", genome, "--lockstep", "--csv", csv.string()});
  ASSERT_EQ(run.wait(120s).value_or(-1), 0) << run.err();
  const std::string rows = read_text(csv);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 1 + 320) << "a 2 s trial at 160 Hz, plus the header";
}
