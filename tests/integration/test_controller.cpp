// The controller and the simulator as two participants: in lock-step a trial over DDS gives the
// bit-identical fitness of the in-process trial; in real time the controller notices when the
// simulator dies and holds its last command.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <taugait/evolution/reproduction.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/gait/gait.hpp>

#include "process.hpp"

using taugait::test::Process;
using namespace std::chrono_literals;
namespace ev = taugait::evolution;

namespace {

// A tau-HyperNEAT genome that moves the robot (sine outputs), saved for `taugait run`.
std::string genome_file(std::uint64_t seed) {
  ev::NeatConfig c;
  c.init_range = 2.0;
  ev::InnovationRecord r(9, 0);
  ev::Rng rng(seed);
  ev::Genome g = ev::initial_genome(5, 4, c, r, rng);
  for (auto& n : g.nodes) {
    if (n.kind == ev::NodeKind::output) n.activation = n.id % 2 ? ev::Activation::sine : ev::Activation::gaussian;
  }
  g.id = seed;
  const std::string path = ::testing::TempDir() + fmt::format("/genome_{}.yaml", seed);
  ev::save_genome(path, {g, "tau-hyperneat", {}});
  return path;
}

// `run --result`'s file holds the in-process trial's score, every double exactly.
void expect_result_file(const std::string& path, const taugait::sim::TrialResult& expected, const std::string& out) {
  ASSERT_TRUE(std::filesystem::exists(path)) << out;
  const YAML::Node r = YAML::LoadFile(path);
  EXPECT_EQ(r["fitness"].as<double>(), expected.fitness) << out;
  EXPECT_EQ(r["fitness_distance"].as<double>(), expected.fitness_distance);
  EXPECT_EQ(r["fitness_frequency"].as<double>(), expected.fitness_frequency);
  EXPECT_EQ(r["distance"].as<double>(), expected.distance);
  EXPECT_EQ(r["fell"].as<bool>(), expected.fell);
  ASSERT_EQ(r["leg_frequency"].size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(r["leg_frequency"][i].as<double>(), expected.leg_frequency[i]) << i;
}

}  // namespace

TEST(Controller, LockstepTrialOverDdsEqualsTheInProcessTrial) {
  for (std::uint64_t seed : {11u, 12u}) {
    const std::string file = genome_file(seed);
    const auto in_process = taugait::gait::run_gait_trial(
        ev::load_genome(file).genome,
        taugait::gait::load_gait_setup(ev::Method::tau_hyperneat, std::string(TAUGAIT_SOURCE_DIR) + "/configs"));
    const std::string result = ::testing::TempDir() + fmt::format("/result_{}.json", seed);
    std::filesystem::remove(result);
    Process run({taugait::test::taugait_bin(), "run", file, "--lockstep", "--result", result});
    ASSERT_EQ(run.wait(120s).value_or(-1), 0) << run.err();
    expect_result_file(result, in_process, run.out());
  }
}

// The same with the motors' commands averaged over 4 ticks and arriving 3 ticks late: the
// lock-step loop over DDS actuates exactly as the in-process trial does.
TEST(Controller, LockstepTrialWithCommandLatencyAndAveragingEqualsTheInProcessTrial) {
  namespace fs = std::filesystem;
  const fs::path configs = fs::path(::testing::TempDir()) / "taugait_latency_configs";
  fs::remove_all(configs);
  fs::copy(fs::path(TAUGAIT_SOURCE_DIR) / "configs", configs, fs::copy_options::recursive);
  std::string trial = [&] {
    std::ifstream in(configs / "sim" / "trial.yaml");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  for (const auto& [from, to] : {std::pair{"command_averaging: 1", "command_averaging: 4"},
                                 std::pair{"command_latency_ticks: 0", "command_latency_ticks: 3"}}) {
    const auto at = trial.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    trial.replace(at, std::string(from).size(), to);
  }
  std::ofstream(configs / "sim" / "trial.yaml") << trial;
  const std::string file = genome_file(14);
  const auto setup = taugait::gait::load_gait_setup(ev::Method::tau_hyperneat, configs.string());
  ASSERT_EQ(setup.sim.trial.command_latency_ticks, 3);
  ASSERT_EQ(setup.sim.trial.command_averaging, 4);
  const auto in_process = taugait::gait::run_gait_trial(ev::load_genome(file).genome, setup);
  const auto plain = taugait::gait::run_gait_trial(
      ev::load_genome(file).genome,
      taugait::gait::load_gait_setup(ev::Method::tau_hyperneat, std::string(TAUGAIT_SOURCE_DIR) + "/configs"));
  EXPECT_NE(in_process.distance, plain.distance) << "latency and averaging changed nothing: a weak test";
  const std::string result = ::testing::TempDir() + "/result_latency.json";
  std::filesystem::remove(result);
  Process run(
      {taugait::test::taugait_bin(), "run", file, "--lockstep", "--config-dir", configs.string(), "--result", result});
  ASSERT_EQ(run.wait(120s).value_or(-1), 0) << run.err();
  expect_result_file(result, in_process, run.out());
}

TEST(Controller, ARunWhoseResultFileCannotBeWrittenIsRefusedBeforeItsTrial) {
  Process run(
      {taugait::test::taugait_bin(), "run", genome_file(15), "--lockstep", "--result", "/nonexistent-dir/result.json"});
  EXPECT_NE(run.wait(60s).value_or(-1), 0);
  EXPECT_NE(run.err().find("no directory '/nonexistent-dir' to write it in"), std::string::npos) << run.err();
  EXPECT_EQ(run.err().find("replaying genome"), std::string::npos) << "the trial started: " << run.err();
}

TEST(Controller, HoldsTheLastCommandWhenTheSimulatorDies) {
  Process sim({taugait::test::taugait_bin(), "sim"});
  Process controller({taugait::test::taugait_bin(), "controller", "--genome", genome_file(13)});
  for (int i = 0; i < 200 && controller.err().find("controller up") == std::string::npos; ++i)
    std::this_thread::sleep_for(20ms);
  std::this_thread::sleep_for(1s);  // running, states flowing
  sim.signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  while (controller.err().find("holding the last command") == std::string::npos &&
         std::chrono::steady_clock::now() - killed < 5s) {
    std::this_thread::sleep_for(5ms);
  }
  const auto noticed = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - killed);
  EXPECT_NE(controller.err().find("holding the last command"), std::string::npos) << controller.err();
  EXPECT_LT(noticed.count(), 500) << "noticed after " << noticed.count() << " ms";
  std::cout << "controller noticed the dead simulator after " << noticed.count() << " ms\n";
  // A new simulator: the controller carries on.
  Process sim2({taugait::test::taugait_bin(), "sim"});
  const auto restarted = std::chrono::steady_clock::now();
  while (controller.err().find("joint states are back") == std::string::npos &&
         std::chrono::steady_clock::now() - restarted < 20s) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_NE(controller.err().find("joint states are back (from 'sim')"), std::string::npos) << controller.err();
  controller.signal(SIGTERM);
  EXPECT_EQ(controller.wait(10s).value_or(-1), 0);
}
