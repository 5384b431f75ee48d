// The set-up fingerprint: equal for the same problem however the files are laid out, different
// (naming the file) when a setting that changes a trial's score differs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/gait/setup_fingerprint.hpp>

namespace fs = std::filesystem;
using taugait::gait::fingerprint_difference;
using taugait::gait::setup_fingerprint;

namespace {
const fs::path kConfigs = fs::path(TAUGAIT_SOURCE_DIR) / "configs";

// A copy of configs/ with `file`'s first `from` replaced by `to`.
fs::path edited(const std::string& name, const std::string& file, const std::string& from, const std::string& to) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("fingerprint-" + name);
  fs::remove_all(dir);
  fs::copy(kConfigs, dir, fs::copy_options::recursive);
  std::stringstream text;
  text << std::ifstream(dir / file).rdbuf();
  std::string s = text.str();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  std::ofstream(dir / file) << s;
  return dir;
}
}  // namespace

TEST(SetupFingerprint, SameProblemSameFingerprintWhateverTheLayout) {
  const std::string mine = setup_fingerprint(kConfigs.string());
  EXPECT_LE(mine.size(), 256u) << mine;
  EXPECT_NE(mine.find("sim/trial.yaml="), std::string::npos) << mine;
  EXPECT_EQ(setup_fingerprint(kConfigs.string()), mine);
  // Comments, spacing and the requests' own duration do not change the problem.
  EXPECT_EQ(
      setup_fingerprint(edited("comment", "sim/trial.yaml", "target_distance:", "# a note\ntarget_distance:").string()),
      mine);
  EXPECT_EQ(setup_fingerprint(edited("duration", "sim/trial.yaml", "duration: 6.0", "duration: 3.0").string()), mine);
  EXPECT_EQ(fingerprint_difference(mine, mine), "");
}

TEST(SetupFingerprint, ADifferentSettingNamesItsFile) {
  const std::string mine = setup_fingerprint(kConfigs.string());
  const std::string target =
      setup_fingerprint(edited("target", "sim/trial.yaml", "target_frequency: 1.32", "target_frequency: 0.5").string());
  EXPECT_EQ(fingerprint_difference(mine, target), "sim/trial.yaml");
  const std::string friction =
      setup_fingerprint(edited("friction", "sim/bullet.yaml", "ground_friction: 1.0", "ground_friction: 0.7").string());
  EXPECT_EQ(fingerprint_difference(mine, friction), "sim/bullet.yaml");
  EXPECT_EQ(fingerprint_difference(mine, "garbage"), "the fingerprint's form");
  EXPECT_THROW(setup_fingerprint("/nonexistent/configs"), taugait::evolution::InvalidInput);
}
