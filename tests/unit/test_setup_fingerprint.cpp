// The set-up fingerprint: equal for the same problem however the files are laid out, different
// (naming the file) when a setting that changes a trial's score differs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/gait/setup_fingerprint.hpp>

namespace fs = std::filesystem;
using taugait::gait::fingerprint_difference;
using taugait::gait::setup_fingerprint;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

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

TEST(SetupFingerprint, NumbersCountByValueAndTheUrdfAsParsed) {
  const std::string mine = setup_fingerprint(kConfigs.string());
  EXPECT_EQ(mine.rfind("fp3 ", 0), 0u) << mine;
  EXPECT_TRUE(taugait::gait::comparable_form(mine));
  // 1.0 written as 1.00 or 1e0 is the same friction.
  EXPECT_EQ(
      setup_fingerprint(edited("zeros", "sim/bullet.yaml", "ground_friction: 1.0", "ground_friction: 1.00").string()),
      mine);
  EXPECT_EQ(
      setup_fingerprint(edited("exp", "sim/bullet.yaml", "ground_friction: 1.0", "ground_friction: 1e0").string()),
      mine);
  // A comment or a line break in the URDF is not a change of the robot ...
  EXPECT_EQ(
      setup_fingerprint(edited("urdf-comment", "robot/quadratot.urdf", "<robot", "<!-- a note -->\n<robot").string()),
      mine);
  // ... a changed mass is.
  const fs::path heavier = edited("urdf-mass", "robot/quadratot.urdf", "<mass value=\"", "<mass value=\"1");
  EXPECT_EQ(fingerprint_difference(mine, setup_fingerprint(heavier.string())), "robot/quadratot.urdf");
  // A fingerprint of the older form (hashes of text) is not compared as if it were of this one.
  EXPECT_FALSE(taugait::gait::comparable_form("robot/quadratot.urdf=f3b92aed sim/trial.yaml=3c103b31"));
  EXPECT_EQ(fingerprint_difference(mine, mine.substr(4)), "the fingerprint's form");
}

TEST(SetupFingerprint, AConfigThatIsADeviceIsRefusedAtOnce) {
  const fs::path dir = edited("device", "sim/trial.yaml", "duration", "duration");
  fs::remove(dir / "sim" / "trial.yaml");
  fs::create_symlink("/dev/zero", dir / "sim" / "trial.yaml");
  EXPECT_THAT([&] { setup_fingerprint(dir.string()); },
              ThrowsMessage<taugait::evolution::InvalidInput>(HasSubstr("is a character device, not a regular file")))
      << "a device was read";
}

TEST(SetupFingerprint, TheStandardFnv1aAndTheLegacyFormStillCompares) {
  const std::string mine = setup_fingerprint(kConfigs.string());
  // Each part is the low 32 bits of the standard FNV-1a of the file's canonical content: the
  // trial file's part changes with the file, and the legacy form (fp2) is another hash of it.
  const std::string legacy = setup_fingerprint(kConfigs.string(), "fp2 sim/trial.yaml=00000000");
  EXPECT_EQ(legacy.rfind("fp2 ", 0), 0u) << legacy;
  EXPECT_TRUE(taugait::gait::comparable_form(legacy));
  EXPECT_NE(legacy.substr(4), mine.substr(4));
  // A run begun by a build of the legacy form compares with a fingerprint made in its form ...
  EXPECT_EQ(fingerprint_difference(setup_fingerprint(kConfigs.string(), legacy), legacy), "");
  const std::string target = setup_fingerprint(
      edited("legacy-target", "sim/trial.yaml", "target_frequency: 1.32", "target_frequency: 0.5").string(), legacy);
  EXPECT_EQ(fingerprint_difference(target, legacy), "sim/trial.yaml");
  // ... and never across forms.
  EXPECT_EQ(fingerprint_difference(mine, legacy), "the fingerprint's form");
}
