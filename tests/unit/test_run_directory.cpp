// The run directory: unique run ids, the exclusive lock, run.yaml round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution_service/run_directory.hpp>

namespace es = taugait::evolution_service;
namespace fs = std::filesystem;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / "run-directory" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(RunDirectory, RunIdsAreTheNamePlusARandomSuffixAndFitTheWire) {
  const fs::path a = fresh("x") / "run", b = fresh("y") / "run";
  const std::string ia = es::new_run_id(a), ib = es::new_run_id(b);
  EXPECT_EQ(ia.rfind("run-", 0), 0u) << ia;
  EXPECT_EQ(ia.size(), 12u) << ia;
  EXPECT_NE(ia, ib) << "two directories named 'run' got one id";
  EXPECT_EQ(ia.find_first_not_of("0123456789abcdef", 4), std::string::npos) << ia;
  const std::string long_id = es::new_run_id(fresh("z") / std::string(200, 'n'));
  EXPECT_LE(long_id.size(), 64u);
  EXPECT_EQ(es::new_run_id("runs/trailing/").rfind("trailing-", 0), 0u);
}

TEST(RunDirectory, RunFileRoundTripsAndItsIdIsReadable) {
  const fs::path d = fresh("file");
  EXPECT_EQ(es::run_id_in(d), "");
  es::RunFile r;
  r.run_id = "file-0123abcd";
  r.method = "hyperneat";
  r.seed = 7;
  r.generations = 3;
  r.population = 10;
  const fs::path configs = fs::absolute(d.parent_path() / "configs");
  r.neat_config = (configs / "neat" / "paper.yaml").string();
  r.config_dir = configs.string();
  es::write_run_file(d, r);
  // On disk relative to the run directory; read back absolute.
  std::ifstream in(d / "run.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("config_dir: ../configs"), std::string::npos) << text;
  const es::RunFile back = es::read_run_file(d);
  EXPECT_EQ(back.config_dir, r.config_dir);
  EXPECT_EQ(back.neat_config, r.neat_config);
  EXPECT_EQ(back.run_id, r.run_id);
  EXPECT_EQ(back.seed, 7u);
  EXPECT_EQ(es::run_id_in(d), "file-0123abcd");
}

TEST(RunDirectory, OnlyOneHolderOfTheLock) {
  const fs::path d = fresh("lock");
  EXPECT_FALSE(es::run_directory_locked(d));
  {
    es::RunDirectoryLock first(d);
    std::string holder;
    EXPECT_TRUE(es::run_directory_locked(d, &holder));
    EXPECT_EQ(holder, "process " + std::to_string(::getpid()));
    EXPECT_THAT([&] { es::RunDirectoryLock second(d); },
                ThrowsMessage<taugait::evolution::InvalidInput>(HasSubstr("is in use by process")))
        << "two holders";
    // The lock file does not make the directory look like someone else's.
    EXPECT_NO_THROW(es::check_new_run_directory(d));
  }
  EXPECT_FALSE(es::run_directory_locked(d));
  EXPECT_NO_THROW(es::RunDirectoryLock again(d));
}

namespace {
es::RunFile sample_run(const fs::path& d) {
  es::RunFile r;
  r.run_id = "strict-0123abcd";
  r.method = "hyperneat";
  r.seed = 7;
  r.generations = 3;
  r.population = 10;
  r.neat_config = (d / "paper.yaml").string();
  r.config_dir = d.string();
  r.setup_fingerprint = "fp2 sim/trial.yaml=01234567";
  return r;
}
std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
std::string refusal(const fs::path& d) {
  try {
    es::read_run_file(d);
  } catch (const taugait::evolution::InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RunDirectory, RunFileIsReadStrictlyAndAnEditIsNoticed) {
  const fs::path d = fresh("strict");
  es::write_run_file(d, sample_run(d));
  EXPECT_EQ(es::read_run_file(d).setup_fingerprint, "fp2 sim/trial.yaml=01234567");
  const std::string text = text_of(d / "run.yaml");
  ASSERT_EQ(text.rfind("# checksum ", 0), 0u) << text;
  const std::string body = text.substr(text.find('\n') + 1);
  // An edited seed: the checksum says so, naming the file.
  std::string edited = text;
  edited.replace(edited.find("seed: 7"), 7, "seed: 8");
  std::ofstream(d / "run.yaml") << edited;
  EXPECT_NE(refusal(d).find("run.yaml': its checksum does not match"), std::string::npos) << refusal(d);
  // Without the checksum line (a run from before it, or a hand edit owned up to), keys are checked.
  std::ofstream(d / "run.yaml") << body;
  EXPECT_EQ(refusal(d), "");
  std::ofstream(d / "run.yaml") << body << "extra: 1\n";
  EXPECT_NE(refusal(d).find("key 'extra'"), std::string::npos) << refusal(d);
  std::ofstream(d / "run.yaml") << body << "seed: 9\n";
  EXPECT_NE(refusal(d).find("key 'seed': appears twice"), std::string::npos) << refusal(d);
  std::ofstream(d / "run.yaml") << "steps: []\n";
  EXPECT_NE(refusal(d).find((d / "run.yaml").string()), std::string::npos) << refusal(d);
  std::ofstream(d / "run.yaml") << "{{{";
  EXPECT_NE(refusal(d).find((d / "run.yaml").string()), std::string::npos) << refusal(d);
}

TEST(RunDirectory, AFileMerelyNamedRunYamlDoesNotMakeADirectoryARun) {
  const fs::path d = fresh("not-a-run");
  std::ofstream(d / "run.yaml") << "steps: []\n";
  std::ofstream(d / "notes.txt") << "mine\n";
  EXPECT_THAT([&] { es::check_new_run_directory(d); },
              ThrowsMessage<taugait::evolution::InvalidInput>(HasSubstr("is not empty")))
      << "a directory of somebody's files was taken for a run";
  fs::remove(d / "notes.txt");
  EXPECT_THROW(es::check_new_run_directory(d), taugait::evolution::InvalidInput) << "run.yaml is not ours";
  // A run of ours that never finished a generation may start again.
  es::write_run_file(d, sample_run(d));
  std::ofstream(d / "generations.csv") << "generation\n";
  EXPECT_NO_THROW(es::check_new_run_directory(d));
}

TEST(RunDirectory, TheLockIsNeverFollowedThroughALinkNorTakenFromAnotherKindOfFile) {
  const fs::path d = fresh("lock-link");
  const fs::path precious = d.parent_path() / "precious.txt";
  std::ofstream(precious) << "keep me\n";
  fs::create_symlink(precious, d / "run.lock");
  EXPECT_THAT([&] { es::RunDirectoryLock lock(d); },
              ThrowsMessage<taugait::evolution::InvalidInput>(HasSubstr("symbolic link")))
      << "the lock followed a symlink";
  EXPECT_EQ(text_of(precious), "keep me\n");
  fs::remove(d / "run.lock");
  ASSERT_EQ(::mkfifo((d / "run.lock").c_str(), 0600), 0);
  EXPECT_THROW(es::RunDirectoryLock lock(d), taugait::evolution::InvalidInput);
  // Another purpose, another file and another message (a study's lock).
  es::RunDirectoryLock study(d, "study.lock", "this study is already running");
  EXPECT_THAT([&] { es::RunDirectoryLock second(d, "study.lock", "this study is already running"); },
              ThrowsMessage<taugait::evolution::InvalidInput>(HasSubstr("(this study is already running)")))
      << "two holders";
}
