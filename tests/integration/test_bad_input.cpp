// Bad input at the command line and in the environment: each gets a clear error that names it,
// before anything starts; and children never outlive the process that started them.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"

using taugait::test::Process;
using taugait::test::taugait_bin;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

struct Outcome {
  int status;
  std::string err;
};

// `env` entries K=V replace the inherited ones (through env(1): ctest sets TAUGAIT_DOMAIN).
Outcome run(std::vector<std::string> args, std::vector<std::string> env = {}) {
  args.insert(args.begin(), taugait_bin());
  args.insert(args.begin(), env.begin(), env.end());
  args.insert(args.begin(), "/usr/bin/env");
  Process p(args);
  const int status = p.wait(30s).value_or(-1);
  return {status, p.err() + p.out()};
}

void expect_refused(const std::vector<std::string>& args, const std::string& names,
                    const std::vector<std::string>& env = {}) {
  const Outcome o = run(args, env);
  std::string shown;
  for (const auto& a : args) shown += a + " ";
  EXPECT_NE(o.status, 0) << shown;
  EXPECT_NE(o.status, 134) << shown << "(aborted)\n" << o.err;
  EXPECT_NE(o.err.find(names), std::string::npos) << shown << "\n" << o.err;
}

std::string genome_file() {
  return std::string(TAUGAIT_SOURCE_DIR) + "/docs/results/paper-study/tau-hyperneat-1/champion.genome.yaml";
}

bool alive(int pid) {
  return ::kill(pid, 0) == 0;
}

}  // namespace

TEST(BadInput, AWrongDomainInTheEnvironmentIsAnErrorNotAnAbort) {
  for (const char* d : {"999", "abc", "-1"}) {
    expect_refused({"--help"}, std::string("TAUGAIT_DOMAIN='") + d + "' is not a DDS domain id",
                   {std::string("TAUGAIT_DOMAIN=") + d});
  }
}

TEST(BadInput, NegativeCountsAndSeedsAreRefusedNotWrapped) {
  expect_refused({"evolve", "--seed", "-1"}, "--seed");
  expect_refused({"sim", "--strength", "-1"}, "--strength");
  expect_refused({"sim", "--ticks", "-5"}, "--ticks");
  expect_refused({"controller", "--genome", genome_file(), "--ticks", "-5"}, "--ticks");
  expect_refused({"topic", "echo", "rt/taugait/joint_state", "-n", "-1"}, "--count");
  expect_refused({"worker", "--max-requests", "-3"}, "--max-requests");
}

TEST(BadInput, OutOfRangeDurationsAndRatesAreRefused) {
  expect_refused({"topic", "list", "--wait", "0"}, "--wait");
  expect_refused({"topic", "list", "--wait", "-2"}, "--wait");
  expect_refused({"topic", "echo", "rt/taugait/joint_state", "--timeout", "1e10"}, "--timeout");
  expect_refused({"topic", "pub", "rt/taugait/genome", "{}", "-r", "1e-10"}, "--rate");
  expect_refused({"evolve", "--generations", "0"}, "--generations");
}

TEST(BadInput, AControllerWithoutAGenomeIsAnError) {
  expect_refused({"controller"}, "give a genome");
}

TEST(BadInput, ARunNeverWritesIntoAnUnrelatedDirectory) {
  const fs::path dir = fs::path(::testing::TempDir()) / "someone-elses";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "generations.csv") << "not ours\n";
  expect_refused({"evolve", "--out", dir.string(), "--generations", "1", "--population", "4"}, "is not empty");
  expect_refused({"evolution", "--local", "--out", dir.string(), "--generations", "1", "--population", "4"},
                 "is not empty (it holds 'generations.csv')");
  expect_refused({"evolve", "--resume", dir.string()}, "is not a run directory");
  std::ifstream in(dir / "generations.csv");
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "not ours");
  EXPECT_FALSE(fs::exists(dir / "processes.log"));
  EXPECT_FALSE(fs::exists(dir / "run.yaml"));
}

TEST(BadInput, OptionsThatWouldMakeAnotherRunAreRefusedWithResume) {
  const fs::path dir = fs::path(::testing::TempDir());
  for (const char* option : {"--population", "--seed", "--method", "--out"}) {
    const std::string value = std::string(option) == "--method" ? "hyperneat" : "8";
    expect_refused({"evolve", "--resume", dir.string(), option, value}, "excludes");
    expect_refused({"evolution", "--resume", dir.string(), option, value}, "excludes");
  }
}

TEST(BadInput, AnEmulatorWithTheSameIdTwiceIsAnError) {
  expect_refused({"emulator", "--ids", "1", "1", "1"}, "servo id 1 is given twice");
}

TEST(BadInput, AnUnwritableSignalsFileFailsBeforeTheTrial) {
  const fs::path dir = fs::path(::testing::TempDir()) / "csv-target";
  fs::create_directories(dir);
  for (const std::string& target : {std::string("/nonexistent-dir/x.csv"), dir.string()}) {
    const auto t0 = std::chrono::steady_clock::now();
    const Outcome o = run({"run", genome_file(), "--lockstep", "--csv", target});
    EXPECT_NE(o.status, 0) << target;
    EXPECT_NE(o.err.find(target), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("joint signals written"), std::string::npos) << o.err;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s) << "it ran the trial first";
  }
}

TEST(BadInput, ChildrenDieWithTheirParentEvenOnSigkill) {
  // `run` starts `taugait sim` as its child; SIGKILL of `run` must not leave the simulator behind.
  Process run({taugait_bin(), "--log-level", "info", "run", genome_file()});
  int sim = -1;
  for (int i = 0; i < 200 && sim < 0; ++i) {
    std::this_thread::sleep_for(50ms);
    for (const auto& e : fs::directory_iterator("/proc")) {
      const std::string name = e.path().filename();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream stat(e.path() / "stat");
      std::string pid, comm, state;
      int ppid = 0;
      if (stat >> pid >> comm >> state >> ppid && ppid == run.pid()) sim = std::stoi(pid);
    }
  }
  ASSERT_GT(sim, 0) << "run started no child\n" << run.err();
  run.signal(SIGKILL);
  ASSERT_TRUE(run.wait(10s));
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (alive(sim) && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(20ms);
  // A zombie still answers kill(0) until init reaps it; its state is Z.
  std::string state;
  if (alive(sim)) {
    std::ifstream stat("/proc/" + std::to_string(sim) + "/stat");
    std::string pid, comm;
    stat >> pid >> comm >> state;
  }
  EXPECT_TRUE(!alive(sim) || state == "Z") << "the simulator " << sim << " outlived its parent";
}

TEST(BadInput, ARunDirectoryHasOneWriterAndARunIdOfItsOwn) {
  const fs::path dir = fs::path(::testing::TempDir()) / "locked" / "run";
  fs::remove_all(dir.parent_path());
  Process first({taugait_bin(), "evolution", "--local", "--threads", "1", "--out", dir.string(), "--generations", "500",
                 "--population", "4"});
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (!fs::exists(dir / "checkpoint.yaml") && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.yaml")) << first.err();
  const std::string holder = "in use by process " + std::to_string(first.pid());
  expect_refused({"evolve", "--resume", dir.string()}, holder);
  expect_refused({"evolution", "--local", "--resume", dir.string()}, holder);
  EXPECT_FALSE(fs::exists(dir / "processes.log")) << "evolve wrote into a run in use";
  // The run's id on the wire is its directory's name plus its own suffix.
  std::ifstream run_file(dir / "run.yaml");
  std::string text((std::istreambuf_iterator<char>(run_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("run_id: run-"), std::string::npos) << text;
  first.signal(SIGINT);
  EXPECT_TRUE(first.wait(30s).has_value());
}
