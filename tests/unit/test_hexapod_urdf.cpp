// The second robot's model, configs/robots/hexapod/robot.urdf (docs/hexapod.md): the output of
// scripts/hexapod_urdf.py, accepted by check_urdf, 18 revolute joints in servo order with the
// AX-12A's effort and speed, physically possible inertias; and its substrate is the generator's.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate_file.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/gait/gait_controller.hpp>
#include <taugait/gait/joint_roles.hpp>
#include <taugait/gait/setup_fingerprint.hpp>
#include <taugait/gait/substrate_generator.hpp>
#include <taugait/hardware/hardware_config.hpp>
#include <taugait/sim/kinematic_tree.hpp>
#include <taugait/sim/robot_model.hpp>
#include <taugait/sim/trial.hpp>

#include "process.hpp"
#include "scoped_env.hpp"

namespace {

namespace fs = std::filesystem;
namespace ev = taugait::evolution;
using namespace std::chrono_literals;

const fs::path kSource(TAUGAIT_SOURCE_DIR);
const fs::path kUrdf = kSource / "configs/robots/hexapod/robot.urdf";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// TAUGAIT_ROBOT for one test (what --robot sets for a command and the processes it starts).
struct RobotEnv : taugait::test::ScopedEnv {
  explicit RobotEnv(const char* name) : ScopedEnv("TAUGAIT_ROBOT", name) {}
};

std::vector<std::string> servo_order() {
  std::vector<std::string> names;
  for (const char* leg : {"left_front", "left_middle", "left_rear", "right_front", "right_middle", "right_rear"})
    for (const char* joint : {"coxa", "femur", "tibia"}) names.push_back(std::string(leg) + "_" + joint);
  return names;
}

TEST(HexapodUrdf, IsTheScriptsOutputAndPassesCheckUrdf) {
  taugait::test::Process script({"/usr/bin/python3", (kSource / "scripts/hexapod_urdf.py").string()});
  ASSERT_EQ(script.wait(30s), std::optional<int>(0)) << script.err();
  EXPECT_EQ(script.out(), read_text(kUrdf)) << "configs/robots/hexapod/robot.urdf is not what the script writes now";
  taugait::test::Process check({"/usr/bin/check_urdf", kUrdf.string()});
  ASSERT_EQ(check.wait(30s), std::optional<int>(0)) << check.out() << check.err();
  EXPECT_NE(check.out().find("Successfully Parsed XML"), std::string::npos) << check.out();
  EXPECT_NE(check.out().find("root Link: body has 6 child(ren)"), std::string::npos) << check.out();
}

TEST(HexapodUrdf, HasEighteenServoJointsAndPossibleInertias) {
  const auto model = urdf::parseURDF(read_text(kUrdf));
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), "hexapod");
  std::size_t revolute = 0;
  for (const auto& name : servo_order()) {
    const auto j = model->getJoint(name);
    ASSERT_TRUE(j) << name;
    EXPECT_EQ(j->type, urdf::Joint::REVOLUTE) << name;
    ASSERT_TRUE(j->limits) << name;
    EXPECT_LT(j->limits->lower, 0) << name;
    EXPECT_GT(j->limits->upper, 0) << name;
    EXPECT_EQ(j->limits->effort, 1.5) << name;  // AX-12A at 12 V
    EXPECT_EQ(j->limits->velocity, 6.18) << name;
    ++revolute;
  }
  EXPECT_EQ(revolute, 18u);
  EXPECT_EQ(model->joints_.size(), 18u) << "no joint beyond the servos'";
  double total = 0;
  for (const auto& [name, link] : model->links_) {
    ASSERT_TRUE(link->inertial) << name;
    const auto& i = *link->inertial;
    EXPECT_GT(i.mass, 0) << name;
    total += i.mass;
    // A rigid body's principal moments are positive and obey the triangle inequality.
    EXPECT_GT(i.ixx, 0) << name;
    EXPECT_GT(i.iyy, 0) << name;
    EXPECT_GT(i.izz, 0) << name;
    EXPECT_LE(i.ixx, i.iyy + i.izz) << name;
    EXPECT_LE(i.iyy, i.ixx + i.izz) << name;
    EXPECT_LE(i.izz, i.ixx + i.iyy) << name;
    EXPECT_FALSE(link->collision_array.empty()) << name;
  }
  EXPECT_NEAR(total, 1.713, 0.001) << "docs/hexapod.md's total";
}

TEST(HexapodUrdf, ItsSubstrateIsTheGeneratorsCellForCell) {
  const auto g = taugait::gait::generate_substrate(taugait::sim::load_kinematic_tree(kUrdf), servo_order());
  EXPECT_EQ(g.rows, 9u);
  EXPECT_FALSE(g.mirrored);
  EXPECT_TRUE(g.middle.empty()) << "no body joint";
  const ev::SubstrateLayout committed = ev::load_substrate_layout(kSource / "configs/robots/hexapod/substrate.yaml");
  const ev::SubstrateLayout quadratot = ev::load_substrate_layout(kSource / "configs/substrate/quadratot.yaml");
  auto same = [](const std::vector<ev::SubstrateCell>& a, const std::vector<ev::SubstrateCell>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const auto& p, const auto& q) { return p.x == q.x && p.y == q.y && p.role == q.role; });
  };
  EXPECT_TRUE(same(committed.inputs, g.inputs));
  EXPECT_TRUE(same(committed.hidden, g.hidden));
  EXPECT_TRUE(same(committed.outputs, g.outputs));
  EXPECT_EQ(committed.inputs.size(), 20u);
  EXPECT_EQ(committed.hidden.size(), 27u);
  EXPECT_EQ(committed.outputs.size(), 18u);
  // The scalar parameters are the Quadratot's.
  EXPECT_EQ(committed.weight_threshold, quadratot.weight_threshold);
  EXPECT_EQ(committed.max_delay_ticks, quadratot.max_delay_ticks);
  EXPECT_EQ(committed.tick_rate, quadratot.tick_rate);
}

// The gait controller takes any joint count: a genome decoded onto the hexapod's layout drives its
// 18 joints within the URDF's limits, and they move. A robot of another joint count says so by
// name when handed these targets.
TEST(HexapodUrdf, TheGaitControllerDrivesItsEighteenJoints) {
  const auto layout = taugait::gait::load_gait_substrate(kSource / "configs/robots/hexapod/substrate.yaml", 18);
  const auto model = urdf::parseURDF(read_text(kUrdf));
  ASSERT_TRUE(model);
  std::vector<taugait::gait::JointRange> ranges;
  for (const auto& name : servo_order())
    ranges.push_back({model->getJoint(name)->limits->lower, model->getJoint(name)->limits->upper});
  const auto champion =
      ev::load_genome(kSource / "docs/results/paper-tau-zero/study/tau-hyperneat-1/champion.genome.yaml");
  taugait::gait::GaitController controller(ev::decode(champion.genome, ev::Method::tau_hyperneat, layout), layout,
                                           ranges);
  EXPECT_EQ(controller.joint_count(), 18u);
  std::vector<double> lowest(18, 1e9), highest(18, -1e9);
  for (int t = 0; t < 320; ++t) {
    const auto& targets = controller.step();
    ASSERT_EQ(targets.size(), 18u);
    for (std::size_t j = 0; j < 18; ++j) {
      EXPECT_GE(targets[j], ranges[j].lower);
      EXPECT_LE(targets[j], ranges[j].upper);
      lowest[j] = std::min(lowest[j], targets[j]);
      highest[j] = std::max(highest[j], targets[j]);
    }
  }
  int moving = 0;
  for (std::size_t j = 0; j < 18; ++j) moving += highest[j] - lowest[j] > 1e-3;
  EXPECT_GT(moving, 0) << "no joint moved in two seconds";
  EXPECT_EQ(taugait::gait::seam_targets(controller.step(), 18).size(), 18u);
  try {
    (void)taugait::gait::seam_targets(controller.step(), 9);
    FAIL() << "a nine-joint robot took eighteen targets";
  } catch (const taugait::BadInput& e) {
    EXPECT_STREQ(e.what(), "the substrate drives 18 joints; the robot has 9");
  }
}

// The simulator takes the hexapod as it comes: its servo order is the URDF's joint tree, depth
// first (leg by leg, body outwards), and a trial of a champion decoded onto its substrate runs its
// 18 joints, scores its six legs, moves, and is the same trial bit for bit when run again.
TEST(HexapodUrdf, ATrialRunsItsEighteenJointsInTheSimulator) {
  namespace gait = taugait::gait;
  const taugait::sim::RobotModel model = taugait::sim::load_robot_model(kUrdf);
  EXPECT_EQ(model.joint_names(), servo_order());
  const RobotEnv robot("hexapod");  // the set-up of configs/robots/hexapod/, as --robot hexapod selects it
  gait::GaitSetup setup = gait::load_gait_setup(ev::Method::tau_hyperneat, (kSource / "configs").string());
  EXPECT_EQ(setup.sim.model.joint_names(), servo_order());
  EXPECT_EQ(setup.sim.trial.legs,
            (std::vector<std::vector<int>>{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {9, 10, 11}, {12, 13, 14}, {15, 16, 17}}))
      << "the robot's legs.yaml, not trial.yaml's";
  setup.sim.trial.duration = 2;
  const auto champion =
      ev::load_genome(kSource / "docs/results/paper-tau-zero/study/tau-hyperneat-1/champion.genome.yaml");
  const taugait::sim::TrialResult r = gait::run_gait_trial(champion.genome, setup, true);
  ASSERT_TRUE(r.signals);
  ASSERT_FALSE(r.signals->position.empty());
  EXPECT_EQ(r.signals->position.front().size(), 18u);
  EXPECT_EQ(r.signals->command.back().size(), 18u);
  EXPECT_EQ(r.leg_frequency.size(), 6u);
  double travelled = 0;
  for (std::size_t j = 0; j < 18; ++j)
    travelled = std::max(travelled, std::abs(r.signals->position.back()[j] - r.signals->position.front()[j]));
  EXPECT_GT(travelled, 1e-3) << "no joint moved";
  const taugait::sim::TrialResult again = gait::run_gait_trial(champion.genome, setup, false);
  EXPECT_EQ(again.state_hash, r.state_hash);
  EXPECT_EQ(again.fitness, r.fitness);
}

// A fitness leg naming a joint the robot does not have is refused by name when the set-up loads.
TEST(HexapodUrdf, ALegBeyondTheRobotsJointsIsRefusedByName) {
  const fs::path dir = fs::path(::testing::TempDir()) / "legs-beyond";
  fs::remove_all(dir);
  fs::copy(kSource / "configs", dir, fs::copy_options::recursive);
  std::string trial = read_text(dir / "sim/trial.yaml");
  const std::string legs = "legs: [[0, 1], [2, 3], [4, 5], [6, 7], [8]]";
  ASSERT_NE(trial.find(legs), std::string::npos);
  trial.replace(trial.find(legs), legs.size(), "legs: [[0, 1], [2, 3], [4, 5], [6, 7], [8, 17]]");
  std::ofstream(dir / "sim/trial.yaml", std::ios::trunc) << trial;
  try {
    (void)taugait::sim::load_sim_setup(dir.string());
    FAIL() << "a leg with joint 17 of a nine-joint robot was taken";
  } catch (const taugait::BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("legs: joint 17 is not one of the robot's 9 joints"), std::string::npos)
        << e.what();
  }
}

}  // namespace

// The hexapod is data: its servo table names the URDF's joints in servo order with ids 1..18 and
// the URDF's limits, and the set-up's fingerprint covers its files by their places, so a worker of
// the Quadratot's set-up is never sent the hexapod's genomes.
TEST(HexapodUrdf, ItsServoTableAndFingerprintAreItsOwn) {
  namespace hw = taugait::hardware;
  const taugait::sim::RobotModel model = taugait::sim::load_robot_model(kUrdf);
  const hw::HardwareConfig bus = hw::load_hardware_config((kSource / "configs/robots/hexapod/hardware.yaml").string());
  ASSERT_EQ(bus.joint_count(), 18u);
  EXPECT_EQ(bus.joint_names(), servo_order());
  for (std::size_t j = 0; j < 18; ++j) {
    EXPECT_EQ(bus.joints[j].id, j + 1) << j;
    EXPECT_NEAR(bus.limit(j), model.joints[j].upper, 1e-6) << servo_order()[j];
    EXPECT_LE(std::abs(bus.crouch[j]), bus.limit(j)) << j;
  }
  const std::string quadratot = taugait::gait::setup_fingerprint((kSource / "configs").string());
  std::string hexapod;
  {
    const RobotEnv robot("hexapod");
    hexapod = taugait::gait::setup_fingerprint((kSource / "configs").string());
    EXPECT_EQ(hw::default_hardware_config_path(), (kSource / "configs/robots/hexapod/hardware.yaml").string());
  }
  EXPECT_NE(hexapod.find(" robots/hexapod/robot.urdf="), std::string::npos) << hexapod;
  EXPECT_NE(hexapod.find(" robots/hexapod/legs.yaml="), std::string::npos) << hexapod;
  EXPECT_EQ(hexapod.find("quadratot"), std::string::npos) << hexapod;
  EXPECT_NE(quadratot.find(" robot/quadratot.urdf="), std::string::npos) << quadratot;
  EXPECT_NE(taugait::gait::fingerprint_difference(hexapod, quadratot), "");
}
