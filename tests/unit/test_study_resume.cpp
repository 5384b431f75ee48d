// A study continues only with the configs, NEAT parameters and binary that began it (the binary
// unless allowed), and says which of them changed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <taugait/config/config_set.hpp>
#include <taugait/config/data_dir.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/experiment/study_resume.hpp>
#include <taugait/gait/setup_fingerprint.hpp>

namespace fs = std::filesystem;
namespace ex = taugait::experiment;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

// A study begun now by commit "abc" on a copy of the repository's configs.
struct BegunStudy {
  fs::path dir;
  ex::StudyPlan plan;
  explicit BegunStudy(const std::string& name) : dir(fs::path(::testing::TempDir()) / name) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(taugait::config::data_dir() / "configs", dir / "configs", fs::copy_options::recursive);
    plan.config_dir = (dir / "configs").string();
    plan.neat_config = taugait::config::ConfigSet(plan.config_dir).neat().string();
    plan.setup_fingerprint = taugait::gait::setup_fingerprint(plan.config_dir);
    plan.neat_config_hash = ex::neat_config_hash(plan.neat_config);
    plan.source_commit = "abc";
  }
  void append(const fs::path& file, const std::string& text) const { std::ofstream(file, std::ios::app) << text; }
};

}  // namespace

TEST(StudyResume, TheSameSetUpAndBinaryResumeWithoutAWord) {
  const BegunStudy s("resume_same");
  EXPECT_TRUE(ex::check_resumable(s.dir, s.plan, "abc", false).empty());
  // A comment or a reformatting is not a change of set-up.
  s.append(taugait::config::ConfigSet(s.plan.config_dir).trial(), "# a note\n");
  EXPECT_TRUE(ex::check_resumable(s.dir, s.plan, "abc", false).empty());
}

TEST(StudyResume, ChangedConfigsAreRefusedByFile) {
  const BegunStudy s("resume_configs");
  s.append(taugait::config::ConfigSet(s.plan.config_dir).physics(), "gravity: 9.7\n");
  EXPECT_THAT(
      [&] { ex::check_resumable(s.dir, s.plan, "abc", false); },
      ThrowsMessage<taugait::BadInput>(HasSubstr("was begun with other configs (sim/bullet.yaml changed since)")));
}

TEST(StudyResume, ChangedNeatParametersAreRefusedButNotAComment) {
  const BegunStudy s("resume_neat");
  // The parameters are hashed as read: a comment or another spelling of a value is no change.
  s.append(s.plan.neat_config, "# a note\n");
  EXPECT_TRUE(ex::check_resumable(s.dir, s.plan, "abc", false).empty());
  s.append(s.plan.neat_config, "toggle_enable_rate: 0.5\n");
  EXPECT_THAT([&] { ex::check_resumable(s.dir, s.plan, "abc", false); },
              ThrowsMessage<taugait::BadInput>(HasSubstr("was begun with other NEAT parameters")));
}

TEST(StudyResume, AStudyThatRecordedTheNeatFilesBytesIsComparedByBytes) {
  BegunStudy s("resume_neat_bytes");
  s.plan.neat_config_hash = ex::neat_config_hash(s.plan.neat_config, "fnv1a64:0000000000000000");
  ASSERT_EQ(s.plan.neat_config_hash.rfind("fnv1a64:", 0), 0u) << s.plan.neat_config_hash;
  EXPECT_TRUE(ex::check_resumable(s.dir, s.plan, "abc", false).empty());
  s.append(s.plan.neat_config, "# even a comment: this form hashes the file's bytes\n");
  EXPECT_THAT([&] { ex::check_resumable(s.dir, s.plan, "abc", false); },
              ThrowsMessage<taugait::BadInput>(HasSubstr("was begun with other NEAT parameters")));
}

TEST(StudyResume, AnotherBinaryOnlyWhenAllowedAndThenSaid) {
  const BegunStudy s("resume_binary");
  EXPECT_THAT([&] { ex::check_resumable(s.dir, s.plan, "def", false); },
              ThrowsMessage<taugait::BadInput>(HasSubstr("was begun by commit abc; this binary is from def")));
  const auto warnings = ex::check_resumable(s.dir, s.plan, "def", true);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("resuming anyway, as asked"));
}

TEST(StudyResume, AnOlderFingerprintIsNotComparedAndSaysSo) {
  BegunStudy s("resume_old_form");
  s.plan.setup_fingerprint = "robot/quadratot.urdf=00000000";  // no form word: hashes of text
  const auto warnings = ex::check_resumable(s.dir, s.plan, "abc", false);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("of an older form and cannot be compared"));
}

TEST(StudyResume, TheNeatHashKeepsTheFormItIsComparedWith) {
  const BegunStudy s("resume_hash_form");
  const std::string now = ex::neat_config_hash(s.plan.neat_config);
  ASSERT_EQ(now.rfind(ex::kNeatValuesHash, 0), 0u) << now;
  EXPECT_EQ(now.size(), ex::kNeatValuesHash.size() + 16u);
  const std::string bytes = ex::neat_config_hash(s.plan.neat_config, "fnv1a64:0123456789abcdef");
  ASSERT_EQ(bytes.rfind("fnv1a64:", 0), 0u) << bytes;
  EXPECT_EQ(bytes.size(), 8u + 16u);
  EXPECT_NE(bytes.substr(8), now.substr(now.size() - 16)) << "the bytes and the values hash differently";
  const std::string legacy = ex::neat_config_hash(s.plan.neat_config, "0123456789abcdef");
  EXPECT_EQ(legacy.size(), 16u);
  EXPECT_NE(legacy, bytes.substr(8)) << "the legacy basis gives another hash";
}
