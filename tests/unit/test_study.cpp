// The study plan: its runs and seeds, its file, and the errors a damaged study.yaml gives.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/experiment/study.hpp>

namespace fs = std::filesystem;
using namespace taugait::experiment;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("study_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string error_of(const fs::path& d) {
  try {
    read_study_file(d);
  } catch (const taugait::evolution::InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Study, RunsShareSeedsAcrossMethods) {
  StudyPlan p;
  p.runs = 3;
  p.seed = 10;
  const auto runs = study_runs(p, "/s");
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].id(), "hyperneat-1");
  EXPECT_EQ(runs[0].seed, 10u);
  EXPECT_EQ(runs[2].seed, 12u);
  EXPECT_EQ(runs[3].id(), "tau-hyperneat-1");
  EXPECT_EQ(runs[3].seed, 10u);
  EXPECT_EQ(runs[5].dir, fs::path("/s/tau-hyperneat-3"));
}

TEST(Study, FileRoundTrips) {
  const auto d = fresh("roundtrip");
  StudyPlan p;
  p.runs = 4;
  p.generations = 7;
  p.population = 9;
  p.seed = 123456789012345ull;
  p.neat_config = "/x/paper.yaml";
  p.config_dir = "/x";
  write_study_file(d, p);
  const StudyPlan q = read_study_file(d);
  EXPECT_EQ(q.methods, p.methods);
  EXPECT_EQ(q.runs, 4u);
  EXPECT_EQ(q.generations, 7u);
  EXPECT_EQ(q.population, 9u);
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(q.neat_config, p.neat_config);
  EXPECT_EQ(q.config_dir, p.config_dir);
  // On disk the paths are relative to the study directory, so a study can be moved or committed.
  std::ifstream in(d / "study.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text.find("neat_config: /"), std::string::npos) << text;
  EXPECT_EQ(text.find("config_dir: /"), std::string::npos) << text;
  EXPECT_NE(text.find("x/paper.yaml"), std::string::npos) << text;
}

TEST(Study, RecordsTheSetUpItWasBegunWith) {
  const auto d = fresh("plan_fields");
  StudyPlan p;
  p.neat_config = "/x/paper.yaml";
  p.config_dir = "/x";
  p.source_commit = "0123abcd-dirty";
  p.setup_fingerprint = "sim/trial.yaml=1a2b3c4d";
  p.neat_config_hash = "00000000deadbeef";
  write_study_file(d, p);
  const auto q = read_study_file(d);
  EXPECT_EQ(q.source_commit, p.source_commit);
  EXPECT_EQ(q.setup_fingerprint, p.setup_fingerprint);
  EXPECT_EQ(q.neat_config_hash, p.neat_config_hash);
}

TEST(Study, DamagedFilesAreNamed) {
  const auto d = fresh("damaged");
  EXPECT_NE(error_of(d).find("has no study.yaml"), std::string::npos) << error_of(d);
  write_study_file(d, StudyPlan{});
  std::string text;
  {
    std::ifstream in(d / "study.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& t) { std::ofstream(d / "study.yaml") << t; };
  std::string no_runs = text;
  no_runs.replace(no_runs.find("runs:"), 5, "rums:");
  write(no_runs);
  EXPECT_NE(error_of(d).find("field 'runs'"), std::string::npos) << error_of(d);
  std::string bad_method = text;
  bad_method.replace(bad_method.find("tau-hyperneat"), 13, "neat-tau");
  write(bad_method);
  EXPECT_NE(error_of(d).find("neat-tau"), std::string::npos) << error_of(d);
  write("[unclosed");
  EXPECT_NE(error_of(d).find("cannot read"), std::string::npos) << error_of(d);
}

TEST(Study, FinishedGenerationsOfAnEmptyRunIsZero) {
  EXPECT_EQ(finished_generations(fresh("empty")), 0u);
}
