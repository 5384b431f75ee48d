// The run directory: unique run ids, the exclusive lock, run.yaml round trip.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution_service/run_directory.hpp>

namespace es = taugait::evolution_service;
namespace fs = std::filesystem;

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
    try {
      es::RunDirectoryLock second(d);
      FAIL() << "two holders";
    } catch (const taugait::evolution::InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("is in use by process"), std::string::npos) << e.what();
    }
    // The lock file does not make the directory look like someone else's.
    EXPECT_NO_THROW(es::check_new_run_directory(d));
  }
  EXPECT_FALSE(es::run_directory_locked(d));
  EXPECT_NO_THROW(es::RunDirectoryLock again(d));
}
