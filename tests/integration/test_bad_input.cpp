// Bad input at the command line and in the environment: each gets a clear error that names it,
// before anything starts; and children never outlive the process that started them.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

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

TEST(BadInput, AnUnknownServoModelOrAnXSeriesIdOver252IsNamed) {
  expect_refused({"emulator", "--model", "MX-28"}, "'MX-28' is not one of AX-12A, XL430-W250, XM430-W350");
  expect_refused({"emulator", "--model", "xl430", "--ids", "253"}, "an X-series servo's id is at most 252");
  expect_refused({"bus", "scan", "--protocol", "3"}, "--protocol");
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

// A device or a FIFO where a file is expected is refused at once, by name: before, /dev/zero was
// read until the OOM killer came, and a FIFO blocked the reader (and SIGTERM with it).
TEST(BadInput, InputsThatAreNotRegularFilesAreRefusedAtOnce) {
  const fs::path dir = fs::path(::testing::TempDir()) / "not-regular";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A config directory whose trial.yaml is a device.
  const fs::path configs = dir / "configs";
  fs::copy(fs::path(TAUGAIT_SOURCE_DIR) / "configs", configs, fs::copy_options::recursive);
  fs::remove(configs / "sim" / "trial.yaml");
  fs::create_symlink("/dev/zero", configs / "sim" / "trial.yaml");
  const std::string out = (dir / "out").string();
  for (const std::string& bad : {std::string("/dev/zero"), fifo}) {
    const std::string kind =
        bad == fifo ? "is a FIFO, not a regular file" : "is a character device, not a regular file";
    expect_refused({"genome", "draw", bad, "-o", (dir / "g.svg").string()}, kind);
    expect_refused({"evolution", "--local", "--neat", bad, "--out", out, "--generations", "1"}, kind);
    expect_refused({"controller", "--genome", bad}, kind);
    expect_refused({"bus", "scan", "--config", bad}, kind);
    expect_refused({"--dds-profiles", bad, "topic", "list", "--wait", "0.1"}, kind);
    expect_refused({"play", bad}, kind);
    expect_refused({"view", "--replay", bad, "--port", "0", "--duration", "1"}, kind);
  }
  expect_refused({"evolution", "--local", "--config-dir", configs.string(), "--out", out, "--generations", "1"},
                 "is a character device, not a regular file");
  EXPECT_FALSE(fs::exists(dir / "g.svg"));
}

TEST(BadInput, NaNAndInfinitiesAreRefusedByEveryNumberOption) {
  const std::string file = (fs::path(::testing::TempDir()) / "never.mcap").string();
  expect_refused({"record", "-o", file, "--duration", "nan"}, "'nan' is not a finite number");
  expect_refused({"topic", "list", "--wait", "nan"}, "not a finite number");
  expect_refused({"topic", "echo", "rt/taugait/joint_state", "--timeout", "inf"}, "--timeout");
  expect_refused({"topic", "echo", "rt/taugait/joint_state", "--timeout", "nan"}, "not a finite number");
  expect_refused({"emulator", "--latency-ms", "nan"}, "not a finite number");
  expect_refused({"view", "--max-rate", "NaN"}, "not a finite number");
  expect_refused({"render", genome_file(), "-o", "x.gif", "--fps", "nan"}, "not a finite number");
  expect_refused({"play", genome_file(), "--rate", "1e-300"}, "--rate");
  expect_refused({"play", genome_file(), "--rate", "nan"}, "not a finite number");
  expect_refused({"experiment", "robustness", ::testing::TempDir(), "--seed", "-1"}, "--seed");
  expect_refused({"render", genome_file(), "-o", "x.gif", "--size", "640x360junk"}, "is not WIDTHxHEIGHT");
  expect_refused({"render", genome_file(), "-o", "x.gif", "--size", "20000x20000"}, "larger than 4096x4096");
  EXPECT_FALSE(fs::exists(file));
}

TEST(BadInput, ARecordingThatCannotBeWrittenStopsTheSessionBeforeItStarts) {
  const fs::path dir = fs::path(::testing::TempDir()) / "record-target";
  fs::remove_all(dir);
  expect_refused({"run", genome_file(), "--lockstep", "--record", "/nonexistent-dir/x.mcap"},
                 "the directory '/nonexistent-dir' does not exist");
  expect_refused({"evolve", "--out", dir.string(), "--generations", "1", "--population", "4", "--record",
                  "/nonexistent-dir/x.mcap"},
                 "does not exist");
  EXPECT_FALSE(fs::exists(dir)) << "the run started without its recording";
}

TEST(BadInput, AStaleParentPidInTheEnvironmentIsIgnoredWithAWarning) {
  // A living process that is not the parent (the test's own parent): not ours, so not fatal.
  const Outcome o = run({"--version"}, {"TAUGAIT_PARENT_PID=" + std::to_string(::getppid())});
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.err.find("taugait 0.1.0"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("ignoring TAUGAIT_PARENT_PID="), std::string::npos) << o.err;
  const Outcome junk = run({"--version"}, {"TAUGAIT_PARENT_PID=abc"});
  EXPECT_EQ(junk.status, 0) << junk.err;
}

TEST(BadInput, AStudyNeverWritesIntoADirectoryItDidNotCreate) {
  const fs::path p = fs::path(::testing::TempDir()) / "study-target";
  fs::remove_all(p);
  fs::create_directories(p);
  std::ofstream(p / "mine.txt") << "mine\n";
  expect_refused(
      {"experiment", "run", "paper", "--runs", "1", "--generations", "1", "--population", "4", "--out", p.string()},
      "is not empty (it holds 'mine.txt')");
  // The base configs inside --out: a study would rewrite them with its overrides.
  fs::remove(p / "mine.txt");
  fs::copy(fs::path(TAUGAIT_SOURCE_DIR) / "configs", p / "configs", fs::copy_options::recursive);
  std::ifstream before_in(p / "configs" / "sim" / "trial.yaml");
  const std::string before((std::istreambuf_iterator<char>(before_in)), std::istreambuf_iterator<char>());
  expect_refused({"experiment", "run", "free-rhythm", "--runs", "1", "--generations", "1", "--population", "4",
                  "--config-dir", (p / "configs").string(), "--out", p.string()},
                 "is not empty");
  std::ifstream after_in(p / "configs" / "sim" / "trial.yaml");
  const std::string after((std::istreambuf_iterator<char>(after_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(after, before);
  EXPECT_FALSE(fs::exists(p / "study.yaml"));
}

TEST(BadInput, ARecordingOfNothingNeverReplacesAGoodFile) {
  const fs::path file = fs::path(::testing::TempDir()) / "good.mcap";
  std::ofstream(file) << "a good recording\n";
  const Outcome o = run({"record", "-o", file.string(), "--duration", "0.5", "rt/taugait/nobody_writes_this"});
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("nothing was recorded: " + file.string() + " is left as it was"), std::string::npos) << o.err;
  std::ifstream in(file);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "a good recording");
  EXPECT_FALSE(fs::exists(file.string() + ".part"));
}

TEST(BadInput, AViewOnANonLoopbackAddressMustBeAskedFor) {
  expect_refused({"view", "--bind", "0.0.0.0", "--port", "0", "--duration", "1"},
                 "--bind 0.0.0.0 is not a loopback address");
}

// An error reaching the top of the command is said once and exits with its kind's status
// (taugait/errors): bad input 2, something unavailable 3.
TEST(BadInput, AnErrorsKindIsItsExitStatus) {
  const fs::path genome = fs::path(::testing::TempDir()) / "broken.genome.yaml";
  std::ofstream(genome) << "taugait_genome: 1\nnonsense: [\n";
  const Outcome bad = run({"genome", "draw", genome.string(), "-o", (genome.parent_path() / "broken.dot").string()});
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("not valid YAML"), std::string::npos) << bad.err;
  const Outcome absent = run({"bus", "scan", "--port", (genome.parent_path() / "no-such-port").string()});
  EXPECT_EQ(absent.status, 3) << absent.err;
  EXPECT_NE(absent.err.find("cannot open serial port"), std::string::npos) << absent.err;
}

// --version: the project's version from CMake and the commit the binary was built from.
TEST(BadInput, VersionSaysTheProjectVersionAndTheSourceCommit) {
  const Outcome o = run({"--version"}, {});
  EXPECT_EQ(o.status, 0) << o.err;
  const std::string& said = o.err;
  EXPECT_NE(said.find("taugait 0.1.0 (source commit "), std::string::npos) << said;
  Process git({"/usr/bin/git", "-C", TAUGAIT_SOURCE_DIR, "rev-parse", "HEAD"});
  if (git.wait(30s).value_or(-1) == 0 && git.out().size() >= 40) {
    EXPECT_NE(said.find(git.out().substr(0, 40)), std::string::npos) << said << " (HEAD " << git.out() << ")";
  }
}
