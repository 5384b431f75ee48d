// StudyRunner on fake processes and fake run files: which services `taugait experiment run`
// starts with which arguments, how progress reports map to the study's runs, and what an exit does.
#include <taugait/experiment/study_runner.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "fake_processes.hpp"

using namespace taugait::experiment;
using taugait::process::RunSupervisor;
using taugait::test::FakeLauncher;
using taugait::test::FakeProcess;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

// Run files by directory name ("hyperneat-1"): what the checkpoint holds and the run id in run.yaml.
struct FakeRunFiles : RunFiles {
  std::map<std::string, std::uint32_t> finished;
  std::set<std::string> checkpoints;
  std::map<std::string, std::string> wire_ids;
  bool has_checkpoint(const fs::path& d) const override { return checkpoints.count(d.filename().string()) > 0; }
  std::uint32_t finished_generations(const fs::path& d) const override {
    const auto it = finished.find(d.filename().string());
    return it == finished.end() ? 0 : it->second;
  }
  std::string wire_run_id(const fs::path& d) const override {
    const auto it = wire_ids.find(d.filename().string());
    return it == wire_ids.end() ? "" : it->second;
  }
};

StudyPlan two_by_two() {
  StudyPlan p;
  p.methods = {"hyperneat", "tau-hyperneat"};
  p.runs = 2;
  p.generations = 10;
  p.population = 8;
  p.seed = 5;
  p.neat_config = "/s/configs/neat/paper.yaml";
  p.config_dir = "/s/configs";
  return p;
}

// The running service of `name`'s study run (its second argument after the common ones).
FakeProcess& service(FakeLauncher& l, const std::string& study_run) {
  for (FakeProcess* p : l.started)
    if (p->alive && p->args.size() > 4 && p->args[4] == "/s/" + study_run) return *p;
  throw std::logic_error("no running service of " + study_run);
}

}  // namespace

TEST(StudyRunner, StartsAtMostParallelRunsWithANewRunsArgumentsOrAResumesArguments) {
  FakeLauncher launcher;
  RunSupervisor supervisor(launcher, {0, 0});
  FakeRunFiles files;
  files.checkpoints = {"tau-hyperneat-1"};
  files.finished = {{"tau-hyperneat-1", 4}};
  StudyRunner runner(two_by_two(), "/s", {2, true, {"--domain", "7"}}, supervisor, files);
  EXPECT_FALSE(runner.done());
  EXPECT_TRUE(runner.step().changed);
  ASSERT_EQ(launcher.started.size(), 2u);
  EXPECT_THAT(launcher.started[0]->args,
              ElementsAre("--domain", "7", "evolution", "--generations", "10", "--out", "/s/hyperneat-1", "--method",
                          "hyperneat", "--seed", "5", "--population", "8", "--neat", "/s/configs/neat/paper.yaml",
                          "--config-dir", "/s/configs"));
  EXPECT_THAT(launcher.started[1]->args, ElementsAre("--domain", "7", "evolution", "--generations", "10", "--resume",
                                                     "/s/tau-hyperneat-1", "--allow-other-binary"));
  EXPECT_FALSE(runner.step().changed) << "two run at once";
  EXPECT_EQ(launcher.started.size(), 2u);
  EXPECT_EQ(runner.scheduler().finished_generations(), 4.0);
}

TEST(StudyRunner, MapsEachServicesRunIdToItsStudyRunAndIgnoresOtherIds) {
  FakeLauncher launcher;
  RunSupervisor supervisor(launcher, {0, 0});
  FakeRunFiles files;
  StudyRunner runner(two_by_two(), "/s", {2, false, {}}, supervisor, files);
  (void)runner.step();
  EXPECT_FALSE(runner.progress("hyperneat-1-abc", 1, 0.5)) << "run.yaml not written yet: not known";
  files.wire_ids = {{"hyperneat-1", "hyperneat-1-abc"}, {"tau-hyperneat-1", "tau-hyperneat-1-def"}};
  EXPECT_TRUE(runner.progress("hyperneat-1-abc", 1, 0.5));
  EXPECT_FALSE(runner.progress("hyperneat-1-abc", 1, 0.5)) << "the same generation again is no news";
  EXPECT_TRUE(runner.progress("tau-hyperneat-1-def", 2, 1.5));
  EXPECT_FALSE(runner.progress("someone-else-1-xyz", 9, 9.0));
  EXPECT_FALSE(runner.progress("", 9, 9.0));

  const StudyProgress line = runner.progress_inputs(12.5, true);
  EXPECT_EQ(line.finished_generations, 3.0);
  EXPECT_EQ(line.total_generations, 40.0);
  EXPECT_EQ(line.generations_this_session, 3u);
  EXPECT_EQ(line.elapsed_seconds, 12.5);
  EXPECT_EQ(line.population, 8u);
  EXPECT_EQ(line.generations_per_run, 10u);
  EXPECT_TRUE(line.blind);
  ASSERT_EQ(line.running.size(), 2u);
  EXPECT_EQ(line.running[0].id, "hyperneat-1");
  EXPECT_TRUE(line.running[0].reported);
  EXPECT_EQ(line.running[0].generation, 1u);
  EXPECT_EQ(line.running[0].best_ever, 0.5);
  EXPECT_EQ(line.running[1].id, "tau-hyperneat-1");
  EXPECT_EQ(line.running[1].best_ever, 1.5);
}

TEST(StudyRunner, AFinishedRunMakesRoomForTheNextAndItsLateReportsAreIgnored) {
  FakeLauncher launcher;
  RunSupervisor supervisor(launcher, {0, 0});
  FakeRunFiles files;
  files.wire_ids = {{"hyperneat-1", "h1"}};
  StudyRunner runner(two_by_two(), "/s", {2, false, {}}, supervisor, files);
  (void)runner.step();
  EXPECT_TRUE(runner.progress("h1", 9, 3.0));
  files.finished["hyperneat-1"] = 10;  // its directory is the truth: the last report was lost
  service(launcher, "hyperneat-1").alive = false;
  const StudyRunner::Step step = runner.step();
  EXPECT_TRUE(step.changed);
  EXPECT_TRUE(step.problems.empty());
  EXPECT_EQ(runner.scheduler().finished("hyperneat-1"), 10u);
  ASSERT_EQ(launcher.started.size(), 3u);
  EXPECT_EQ(launcher.started[2]->args.at(4), "/s/hyperneat-2");
  EXPECT_FALSE(runner.progress("h1", 11, 3.0)) << "an exited run's report changes nothing";
  EXPECT_EQ(runner.scheduler().finished("hyperneat-1"), 10u);
  const StudyProgress line = runner.progress_inputs(0, false);
  ASSERT_EQ(line.running.size(), 2u);
  EXPECT_EQ(line.running[1].id, "hyperneat-2");
  EXPECT_FALSE(line.running[1].reported) << "starting";
}

TEST(StudyRunner, ARunThatStopsShortFailsTheStudyAndNothingMoreStarts) {
  FakeLauncher launcher;
  RunSupervisor supervisor(launcher, {0, 0});
  FakeRunFiles files;
  StudyRunner runner(two_by_two(), "/s", {2, false, {}}, supervisor, files);
  (void)runner.step();
  files.finished["tau-hyperneat-1"] = 6;
  service(launcher, "tau-hyperneat-1").alive = false;  // exit status 0, but 6 of 10 generations
  const StudyRunner::Step step = runner.step();
  EXPECT_THAT(step.problems, ElementsAre("run tau-hyperneat-1 stopped at generation 6 (status 0)"));
  EXPECT_EQ(runner.failed(), 1);
  EXPECT_EQ(launcher.started.size(), 2u) << "no new run after a failure";
  FakeProcess& other = service(launcher, "hyperneat-1");
  other.alive = false;
  other.exit_status = 3;
  files.finished["hyperneat-1"] = 2;
  EXPECT_THAT(runner.step().problems, ElementsAre(HasSubstr("run hyperneat-1 stopped at generation 2 (status 3)")));
  EXPECT_EQ(runner.failed(), 1) << "the first failure's status";
  EXPECT_TRUE(runner.done());
  EXPECT_EQ(launcher.started.size(), 2u);
}

TEST(StudyRunner, AFinishedStudyIsDoneAndStartsNothing) {
  FakeLauncher launcher;
  RunSupervisor supervisor(launcher, {0, 0});
  FakeRunFiles files;
  for (const char* r : {"hyperneat-1", "hyperneat-2", "tau-hyperneat-1", "tau-hyperneat-2"}) files.finished[r] = 10;
  StudyRunner runner(two_by_two(), "/s", {2, false, {}}, supervisor, files);
  EXPECT_TRUE(runner.done());
  EXPECT_EQ(runner.scheduler().runs_to_evolve(), 0u);
  EXPECT_FALSE(runner.step().changed);
  EXPECT_TRUE(launcher.started.empty());
}
