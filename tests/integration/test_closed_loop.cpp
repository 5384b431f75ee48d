// The closed loop over DDS: the evolution service with workers in other processes. Fitness is a
// pure function of genome and settings, so where and in which order genomes are scored must not
// change the run: the in-process path, one worker and two workers give the same statistics and
// champion, a worker killed mid-generation loses and double-counts nothing, and a resumed run
// equals an uninterrupted one.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "process.hpp"
#include "run_files.hpp"
#include "waiting.hpp"

using taugait::test::dispatch_count;
using taugait::test::finish;
using taugait::test::Process;
using taugait::test::read_text;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

std::string bin() {
  return taugait::test::taugait_bin();
}

fs::path dir_of(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("closed_loop_" + name);
}
fs::path fresh_dir(const std::string& name) {
  fs::remove_all(dir_of(name));
  return dir_of(name);
}

std::vector<std::string> evolution_args(const fs::path& dir, const std::string& generations = "3") {
  return {bin(),          "evolution", "--out",         dir.string(), "--seed",   "1",
          "--population", "12",        "--generations", generations,  "--no-plot"};
}

// generations.csv without the timing columns (seconds, evaluations per second).
std::vector<std::string> statistics(const fs::path& dir) {
  std::ifstream in(dir / "generations.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    for (int k = 0; k < 2; ++k) line = line.substr(0, line.rfind(','));
    rows.push_back(line);
  }
  return rows;
}

const std::vector<std::string>& reference() {
  static const std::vector<std::string> rows = [] {
    const fs::path dir = fresh_dir("reference");
    auto args = evolution_args(dir);
    args.push_back("--local");
    Process local(args);
    EXPECT_EQ(finish(local), 0) << local.err();
    return statistics(dir);
  }();
  return rows;
}

}  // namespace

TEST(ClosedLoop, OneAndTwoWorkersGiveTheInProcessRun) {
  ASSERT_EQ(reference().size(), 4u);  // header + 3 generations
  for (int workers : {1, 2}) {
    const fs::path dir = fresh_dir("workers" + std::to_string(workers));
    std::vector<std::unique_ptr<Process>> pool;
    for (int w = 0; w < workers; ++w) {
      pool.push_back(
          std::make_unique<Process>(std::vector<std::string>{bin(), "worker", "--id", "w" + std::to_string(w)}));
    }
    Process evolution(evolution_args(dir));
    ASSERT_EQ(finish(evolution), 0) << evolution.err();
    EXPECT_EQ(statistics(dir), reference()) << workers << " worker(s)";
    EXPECT_EQ(read_text(dir / "champion.genome.yaml"), read_text(dir_of("reference") / "champion.genome.yaml"));
    // Every request reached a worker that answered it: none went out twice.
    EXPECT_EQ(dispatch_count(dir, "requests"), 36) << evolution.err();
    EXPECT_EQ(dispatch_count(dir, "redispatched"), 0) << evolution.err();
    EXPECT_EQ(dispatch_count(dir, "backup_copies"), 0) << evolution.err();
    EXPECT_EQ(dispatch_count(dir, "best_results_rescored"), 3) << evolution.err();
    EXPECT_EQ(dispatch_count(dir, "rescored_contradicted"), 0) << evolution.err();
    // Each worker's record: together they counted every result, and each was busy for some of it.
    const YAML::Node dispatch = YAML::LoadFile((dir / "dispatch.yaml").string());
    ASSERT_EQ(dispatch["workers"].size(), static_cast<std::size_t>(workers));
    std::uint64_t results = 0;
    for (const YAML::Node& w : dispatch["workers"]) {
      results += w["results"].as<std::uint64_t>();
      EXPECT_GT(w["busy_seconds"].as<double>(), 0) << w["id"];
      EXPECT_GE(w["joined_after_seconds"].as<double>(), 0) << w["id"];
    }
    EXPECT_EQ(results, 36u);
    EXPECT_LE(dispatch["evaluating_seconds"].as<double>(),
              dispatch["evaluating_until_unix"].as<double>() - dispatch["evaluating_from_unix"].as<double>());
  }
}

TEST(ClosedLoop, AWorkerDrivingASeparateSimulatorGivesTheSameRun) {
  // worker --loop dds: every trial runs against `taugait sim --clock lockstep` in another process.
  const fs::path dir = fresh_dir("loop_dds");
  Process sim({bin(), "sim", "--clock", "lockstep"});
  Process worker({bin(), "worker", "--id", "over-dds", "--loop", "dds"});
  Process evolution(evolution_args(dir));
  ASSERT_EQ(finish(evolution), 0) << evolution.err() << worker.err();
  EXPECT_EQ(statistics(dir), reference());
}

TEST(ClosedLoop, AWorkerKilledMidGenerationLosesNothing) {
  const fs::path dir = fresh_dir("killed");
  // The victim is the only worker until it dies, so it certainly holds work then: generation 0
  // cannot finish without a worker. (With both started at once, a loaded machine let the run
  // finish before the victim had even joined.)
  Process victim({bin(), "worker", "--id", "victim"});
  Process evolution(evolution_args(dir));
  ASSERT_TRUE(evolution.wait_for_stderr("worker victim on", 30s)) << evolution.err();
  std::this_thread::sleep_for(300ms);
  victim.signal(SIGKILL);
  Process survivor({bin(), "worker", "--id", "survivor"});
  ASSERT_EQ(finish(evolution), 0) << evolution.err();
  EXPECT_EQ(statistics(dir), reference());  // every genome scored once, with the same result
  // It died holding work: at least one request went to the survivor instead.
  EXPECT_GE(dispatch_count(dir, "redispatched"), 1) << evolution.err();
  EXPECT_EQ(dispatch_count(dir, "workers_lost"), 1) << evolution.err();
}

TEST(ClosedLoop, ResumedRunEqualsUninterruptedRun) {
  const fs::path dir = fresh_dir("resumed");
  auto first = evolution_args(dir, "1");
  first.push_back("--local");
  Process part1(first);
  ASSERT_EQ(finish(part1), 0) << part1.err();
  Process part2({bin(), "evolution", "--resume", dir.string(), "--generations", "3", "--local", "--no-plot"});
  ASSERT_EQ(finish(part2), 0) << part2.err();
  EXPECT_NE(part2.err().find("resuming run"), std::string::npos);
  EXPECT_EQ(statistics(dir), reference());
}

TEST(ClosedLoop, EvolveRunsEndToEndAndWritesItsRunDirectory) {
  const fs::path dir = fresh_dir("evolve");
  Process evolve({bin(), "evolve", "--generations", "2", "--population", "8", "--workers", "2", "--out", dir.string()});
  ASSERT_EQ(finish(evolve), 0) << evolve.err();
  EXPECT_NE(evolve.out().find("champion: fitness"), std::string::npos) << evolve.out();
  EXPECT_NE(evolve.err().find("gen 2/2"), std::string::npos) << evolve.err();
  for (const char* f :
       {"run.yaml", "checkpoint.yaml", "generations.csv", "champion.genome.yaml", "fitness.png", "fitness.svg"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_EQ(statistics(dir).size(), 3u);
}

TEST(ClosedLoop, AnExistingRunIsNotOverwritten) {
  reference();
  const fs::path dir = dir_of("reference");
  auto args = evolution_args(dir);
  args.push_back("--local");
  Process again(args);
  EXPECT_EQ(finish(again), 2) << "bad input";
  EXPECT_NE(again.err().find("already holds a run; resume it with --resume"), std::string::npos) << again.err();
}

// A second robot by name: `evolve --robot hexapod` runs its service and workers on the hexapod's
// set-up (configs/robots/hexapod/: 18 joints, six legs), its champion file carries six legs and
// run.yaml the robot, a resume must name it, and `run --robot hexapod` replays the champion in
// the simulator over DDS to exactly its stored fitness.
TEST(ClosedLoop, EvolveTheHexapodByNameAndRunReplaysItsChampion) {
  const fs::path dir = fresh_dir("hexapod");
  Process evolve({bin(), "evolve", "--robot", "hexapod", "--generations", "1", "--population", "4", "--workers", "2",
                  "--out", dir.string()});
  ASSERT_EQ(finish(evolve), 0) << evolve.err();
  const YAML::Node info = YAML::Load(read_text(dir / "champion.genome.yaml"))["info"];
  ASSERT_TRUE(info["phi_5"]) << "six legs";
  EXPECT_FALSE(info["phi_6"]);
  EXPECT_NE(read_text(dir / "run.yaml").find("robot: hexapod"), std::string::npos);
  EXPECT_NE(read_text(dir / "run.yaml").find("robots/hexapod/legs.yaml="), std::string::npos) << "the fingerprint";

  Process resume({bin(), "evolve", "--resume", dir.string(), "--generations", "2"});
  EXPECT_EQ(finish(resume), 2) << resume.err();
  EXPECT_NE(resume.err().find("the run evolves robot 'hexapod', not 'quadratot'; resume it with --robot hexapod"),
            std::string::npos)
      << resume.err();

  const fs::path result = dir / "replay.json";
  Process run({bin(), "run", (dir / "champion.genome.yaml").string(), "--robot", "hexapod", "--lockstep", "--result",
               result.string()});
  ASSERT_EQ(finish(run), 0) << run.err();
  const YAML::Node replay = YAML::Load(read_text(result));
  EXPECT_EQ(replay["fitness"].as<double>(), info["fitness"].as<double>());
  EXPECT_EQ(replay["distance"].as<double>(), info["distance"].as<double>());
  EXPECT_EQ(replay["leg_frequency"].size(), 6u);
}
