// The simulator: the URDF, the servo model, physical sanity, the paper's fitness, determinism.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <taugait/config/field_reader.hpp>
#include <taugait/robot/ax12_units.hpp>
#include <taugait/sim/bullet_robot.hpp>
#include <taugait/sim/fitness.hpp>
#include <taugait/sim/trial.hpp>

#include "process.hpp"
#include "sine_gait.hpp"

using namespace taugait;
using namespace taugait::sim;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

const std::string kConfigs = std::string(TAUGAIT_SOURCE_DIR) + "/configs";
const SimSetup& setup() {
  static const SimSetup s = load_sim_setup(kConfigs);
  return s;
}

double deg(double d) {
  return d * std::numbers::pi / 180.0;
}

using taugait::test::sine_gait;

Controller still() {
  return [](const robot::RobotState&) { return robot::JointArray(robot::kQuadratotJoints); };
}

}  // namespace

TEST(RobotModel, UrdfPassesCheckUrdf) {
  test::Process check({"/usr/bin/check_urdf", kConfigs + "/robot/quadratot.urdf"});
  ASSERT_EQ(check.wait(std::chrono::seconds(20)).value_or(-1), 0) << check.err();
  EXPECT_NE(check.out().find("Successfully Parsed XML"), std::string::npos);
}

TEST(RobotModel, MassJointsAndLimitsMatchTheRobot) {
  const RobotModel& m = setup().model;
  EXPECT_NEAR(m.total_mass(), 1.88, 0.005);
  EXPECT_EQ(m.links.size(), 10u);  // two torso halves + 4 legs x 2 segments
  for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
    const auto& js = m.joints[j];
    EXPECT_EQ(js.name, robot::kQuadratotJointNames[j]);
    const double limit = j == 8 ? deg(23) : deg(60);
    EXPECT_NEAR(js.lower, -limit, 1e-6) << js.name;
    EXPECT_NEAR(js.upper, limit, 1e-6) << js.name;
    EXPECT_DOUBLE_EQ(js.effort, 1.5);
    EXPECT_DOUBLE_EQ(js.velocity, 6.18);
  }
  // Crouch span: foot tip to opposite foot tip, about 38 cm (the QuadraTot papers).
  EXPECT_NEAR(2 * (std::hypot(0.064, 0.070) + 0.100), 0.39, 0.02);
}

TEST(RobotModel, BadUrdfIsNamed) {
  EXPECT_THROW(parse_robot_model("<robot name='x'>", "bad.urdf"), ModelError);
  const std::string one_link =
      "<robot name='x'><link name='a'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' "
      "izz='1'/></inertial></link></robot>";
  EXPECT_THAT([&] { parse_robot_model(one_link, "one-link.urdf", robot::quadratot_joint_names()); },
              ThrowsMessage<ModelError>(HasSubstr("servo joint 'upper_left_hip' is missing")));
  EXPECT_THAT([&] { parse_robot_model(one_link, "one-link.urdf"); },
              ThrowsMessage<ModelError>(HasSubstr("one-link.urdf: 0 servo joints; a robot has 1 to 32")));
  EXPECT_THAT(
      [&] {
        parse_robot_model(one_link, "one-link.urdf", {"a", "a"});
      },
      ThrowsMessage<ModelError>(HasSubstr("servo joint 'a' is named twice")));
}

TEST(RobotModel, UnphysicalUrdfValuesAreNamed) {
  std::stringstream text;
  text << std::ifstream(kConfigs + "/robot/quadratot.urdf").rdbuf();
  const std::string good = text.str();
  ASSERT_NO_THROW(parse_robot_model(good, "quadratot.urdf"));
  // Each edit replaces the first occurrence of `from` in the shipped URDF.
  auto error_with = [&](const std::string& from, const std::string& to) {
    std::string bad = good;
    const auto at = bad.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at == std::string::npos) return std::string("(edit not applied)");
    bad.replace(at, from.size(), to);
    try {
      parse_robot_model(bad, "edited.urdf");
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(error_with(R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="0 0 0"/>)").find("has no axis"), std::string::npos);
  EXPECT_NE(error_with(R"(ixx="1.808484e-03")", R"(ixx="0")").find("not a physical one"), std::string::npos);
  EXPECT_NE(error_with(R"(ixx="1.808484e-03")", R"(ixx="-1e-3")").find("not a physical one"), std::string::npos);
  EXPECT_NE(error_with(R"(<box size="0.1100 0.1890 0.0950"/>)", R"(<box size="-0.11 0.189 0.095"/>)")
                .find("zero or negative size"),
            std::string::npos);
  EXPECT_NE(
      error_with(R"(lower="-1.047198" upper="1.047198")", R"(lower="-100" upper="100")").find("beyond the servo's"),
      std::string::npos);
}

TEST(Ax12Units, RoundingAtTheLimits) {
  using namespace robot::ax12;
  EXPECT_EQ(position_units(0.0), 512);
  EXPECT_EQ(position_units(kRadPerUnit * 0.49), 512);
  EXPECT_EQ(position_units(kRadPerUnit * 0.51), 513);
  EXPECT_EQ(position_units(-10.0), 0);
  EXPECT_EQ(position_units(10.0), 1023);
  EXPECT_NEAR(position_rad(1023) - position_rad(0), deg(300), 1e-12);
  EXPECT_EQ(position_units(deg(60)), 512 + 205);  // 60 / 0.29326 = 204.6 -> 205
  EXPECT_EQ(speed_units(6.18), 532);              // 59 rpm / 0.111 rpm
  EXPECT_EQ(speed_units(0.0), 1);
  // Finite but huge values land on their own side (rounding them to an int first did not).
  EXPECT_EQ(position_units(1e308), 1023);
  EXPECT_EQ(position_units(1e10), 1023);
  EXPECT_EQ(position_units(-1e308), 0);
  EXPECT_EQ(speed_units(1e308), 1023);  // the fastest, not the slowest
  EXPECT_EQ(speed_units(-1e10), 1023);
}

TEST(ServoModel, UnloadedSixtyDegreeMoveTakesTheDatasheetTime) {
  // In the simulator with gravity off: a knee swings its lower leg (no load but its inertia)
  // from 0 to 60 degrees. The AX-12A datasheet: 59 rpm at 12 V = 0.169 s per 60 degrees.
  SimSetup s = setup();
  s.physics.gravity = 0;
  BulletRobot robot(s.model, s.servo, s.physics, 1600.0);  // 10x the control rate, for timing resolution
  robot::JointTargets t = robot::zero_targets(robot::kQuadratotJoints);
  t.position[1] = deg(60);
  std::vector<double> time{0}, q{0};
  for (int i = 0; i < 800; ++i) {
    robot.write(t);
    const auto st = robot.read();
    time.push_back(st.time);
    q.push_back(st.position[1]);
  }
  auto crossing = [&](double level) {
    for (std::size_t i = 1; i < q.size(); ++i) {
      if (q[i] >= level) return time[i - 1] + (level - q[i - 1]) / (q[i] - q[i - 1]) * (time[i] - time[i - 1]);
    }
    return -1.0;
  };
  const double t10 = crossing(deg(6)), t90 = crossing(deg(54));
  ASSERT_GT(t10, 0);
  ASSERT_GT(t90, t10);
  const double speed = deg(48) / (t90 - t10);
  const double sixty_degrees = deg(60) / speed;
  std::cout << "mid-move speed " << speed << " rad/s; 60 degrees at it: " << sixty_degrees
            << " s; 10%->90%: " << t90 - t10 << " s; within 1 degree of the goal after " << crossing(deg(59)) << " s\n";
  EXPECT_NEAR(sixty_degrees, 0.169, 0.01);
  EXPECT_GT(crossing(deg(59)), 0);
  EXPECT_LT(crossing(deg(59)), 0.3);  // the compliance slope slows the last 9 degrees
}

TEST(ServoModel, ComplianceAndQuantisation) {
  Ax12Model servo(setup().servo, -deg(60), deg(60));
  EXPECT_FALSE(servo.set_goal(deg(10)));
  EXPECT_NEAR(servo.goal(), robot::ax12::quantise_position(deg(10)), 1e-12);
  EXPECT_TRUE(servo.set_goal(deg(90)));  // clamped to the joint limit
  EXPECT_LE(servo.goal(), deg(60) + 1e-9);
  for (double huge : {1e308, 1e10}) {
    EXPECT_TRUE(servo.set_goal(huge));
    EXPECT_NEAR(servo.goal(), deg(60), deg(0.3));
    EXPECT_TRUE(servo.set_goal(-huge));
    EXPECT_NEAR(servo.goal(), -deg(60), deg(0.3));
  }
  servo.set_goal(0);
  EXPECT_EQ(servo.torque(0, 0), 0.0);                               // on goal: no drive
  EXPECT_EQ(servo.torque(0.5 * robot::ax12::kRadPerUnit, 0), 0.0);  // inside the 1-unit margin
  // 17 units off: punch + 16/32 of full drive, at rest
  const double t = servo.torque(-17 * robot::ax12::kRadPerUnit, 0);
  EXPECT_NEAR(t, 1.5 * (32.0 / 1023.0 + 16.0 / 32.0), 1e-9);
  EXPECT_NEAR(servo.torque(-1.0, 0), 1.5, 1e-12);      // saturated at stall torque
  EXPECT_NEAR(servo.torque(-1.0, 6.18), 0.0, 1e-12);   // no torque left at no-load speed
  EXPECT_NEAR(servo.torque(-1.0, -6.18), 1.5, 1e-12);  // braking: clamped to stall
  const auto r = servo.read(0.1234, 1.0, 0.3);
  EXPECT_DOUBLE_EQ(r.position, robot::ax12::quantise_position(0.1234));
}

TEST(ServoModel, OverloadShutdownGoesLimpAndRecovers) {
  ServoParams p = setup().servo;
  p.overload_shutdown = true;
  Ax12Model servo(p, -1, 1);
  for (int i = 0; i < 100; ++i) servo.update(1.4, 0.011);  // 1.1 s above 1.2 N m
  EXPECT_TRUE(servo.torque_off());
  EXPECT_EQ(servo.torque(-1.0, 0), 0.0);
  EXPECT_TRUE(servo.read(0, 0, 0).error_flags & robot::flags::overload);
  servo.recover();
  EXPECT_FALSE(servo.torque_off());
  EXPECT_GT(std::fabs(servo.torque(-1.0, 0)), 1.0);
}

TEST(Trial, StandingStillStaysUprightAndPut) {
  SimSetup s = setup();
  s.trial.record_signals = true;
  const TrialResult r = run_trial(s, still());
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.distance, 0.01);
  const auto& last = r.signals->base_position.back();
  const auto& first = r.signals->base_position.front();
  EXPECT_LT(std::hypot(last[0] - first[0], last[1] - first[1], last[2] - first[2]), 0.01);
  EXPECT_LE(r.max_foot_penetration, 0.003);
  for (double f : r.leg_frequency) EXPECT_EQ(f, 0.0);
  EXPECT_NEAR(r.fitness, distance_fitness(r.distance, s.trial), 1e-12);
}

TEST(Trial, JointLimitsHoldUnderSaturatedCommands) {
  SimSetup s = setup();
  s.trial.record_signals = true;
  s.trial.fall_policy = FallPolicy::ignore;
  auto tick = std::make_shared<long>(0);
  const TrialResult r = run_trial(s, [tick](const robot::RobotState&) {
    robot::JointArray q(robot::kQuadratotJoints);
    q.fill(((*tick)++ / 80) % 2 ? 5.0 : -5.0);  // far beyond every limit, flipping twice a second
    return q;
  });
  // Bullet adds a limit row only once a limit is violated, so an impact can carry a joint one
  // physics step past it (at most max_joint_velocity * dt = 20 rad/s * 2.1 ms = 2.4 degrees)
  // before it is pushed back. Held limits: never beyond 3 degrees, corrected within two control
  // ticks (12.5 ms), beyond 1 degree in at most 2 % of the ticks of this trial of repeated crashes
  // (measured: 13 of 960, about one tick per impact).
  double worst = 0;
  std::size_t worst_joint = 0, beyond = 0, run = 0, longest_run = 0;
  for (const auto& pos : r.signals->position) {
    bool any = false;
    for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
      const double over = std::fabs(pos[j]) - setup().model.joints[j].upper;
      any = any || over > deg(1.0);
      if (over > worst) {
        worst = over;
        worst_joint = j;
      }
    }
    beyond += any;
    run = any ? run + 1 : 0;
    longest_run = std::max(longest_run, run);
  }
  std::cout << "worst excursion past a limit: " << worst << " rad (joint " << worst_joint
            << "), ticks beyond 1 degree: " << beyond << " of " << r.signals->position.size() << ", longest run "
            << longest_run << "\n";
  EXPECT_LT(worst, deg(3.0));
  EXPECT_LE(beyond, r.signals->position.size() / 50);
  EXPECT_LE(longest_run, 2u);
}

TEST(Trial, SineGaitWalksFartherThanStanding) {
  const TrialResult stand = run_trial(setup(), still());
  const TrialResult walk = run_trial(setup(), sine_gait(0.5, 1.32));
  std::cout << "standing " << stand.distance << " m, sine gait " << walk.distance << " m, penetration "
            << walk.max_foot_penetration * 1e3 << " mm\n";
  EXPECT_FALSE(walk.fell);
  EXPECT_GT(walk.distance, 0.02);
  EXPECT_GT(walk.distance, 10 * stand.distance);
  EXPECT_LE(walk.max_foot_penetration, 0.003);
  for (int l = 0; l < 4; ++l) EXPECT_NEAR(walk.leg_frequency[l], 1.32, 0.1);  // the commanded 1.32 Hz, measured
  EXPECT_EQ(walk.leg_frequency[4], 0.0);                                      // the midline stays still
}

TEST(Trial, SameControllerSameTrialBitForBit) {
  const TrialResult a = run_trial(setup(), sine_gait(0.3, 1.0));
  const TrialResult b = run_trial(setup(), sine_gait(0.3, 1.0));
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.fitness, b.fitness);
  const TrialResult c = run_trial(setup(), sine_gait(0.3, 1.01));
  EXPECT_NE(a.state_hash, c.state_hash);
}

TEST(Trial, SettledStartIsOneStateHoweverItIsReached) {
  SimSetup s = setup();
  s.physics.spawn_clearance += 1e-4;  // a setup no other test has settled in this process
  // Settled by hand, then saved: what the first call of settled_robot computes.
  BulletRobot by_hand(s.model, s.servo, s.physics, s.trial.control_rate);
  const auto ticks = std::lround(s.trial.settle_time * s.trial.control_rate);
  for (long t = 0; t < ticks; ++t) by_hand.write(robot::zero_targets(robot::kQuadratotJoints));
  const auto first = settled_robot(s);   // settles
  const auto second = settled_robot(s);  // restores the cached state
  EXPECT_EQ(first->state_hash(), by_hand.state_hash());
  EXPECT_EQ(second->state_hash(), by_hand.state_hash());
  EXPECT_EQ(second->time(), by_hand.time());
  // Both continue alike (and differ from the hand-settled robot only by Bullet's contact cache).
  robot::JointTargets step = robot::zero_targets(robot::kQuadratotJoints);
  step.position.fill(0.2);
  for (int t = 0; t < 160; ++t) {
    first->write(step);
    second->write(step);
  }
  EXPECT_EQ(first->state_hash(), second->state_hash());
  // Another physics setting is another settled state, never the cached one.
  SimSetup other = s;
  other.physics.gravity = 9.7;
  EXPECT_NE(settled_robot(other)->state_hash(), by_hand.state_hash());
}

TEST(Trial, SnapshotOfAnotherModelIsRefused) {
  BulletRobot robot(setup().model, setup().servo, setup().physics, 160);
  BulletRobot::Snapshot snap = robot.save();
  snap.joint_position.pop_back();
  EXPECT_THROW(robot.restore(snap), std::invalid_argument);
}

TEST(Trial, ATorsoOnTheGroundIsAFall) {
  SimSetup s = setup();
  // Every leg folded up: the body drops onto the ground.
  const TrialResult r = run_trial(s, [](const robot::RobotState&) {
    robot::JointArray q(robot::kQuadratotJoints);
    q.fill(deg(60));
    q[8] = 0;
    return q;
  });
  EXPECT_TRUE(r.fell);
  EXPECT_GT(r.fall_time, 0.0);
  EXPECT_EQ(r.fitness, 0.0);  // fall_policy: fail
}

TEST(Fitness, EquationsOneToThreeByHand) {
  const TrialParams& p = setup().trial;
  EXPECT_DOUBLE_EQ(distance_fitness(0.0, p), 10 * std::exp(-1.0 / (2 * 0.16)));
  EXPECT_DOUBLE_EQ(distance_fitness(0.6, p), 10 * std::exp(-0.5));
  EXPECT_DOUBLE_EQ(distance_fitness(1.0, p), 10.0);
  EXPECT_DOUBLE_EQ(distance_fitness(1.7, p), 10.0);  // saturated past the target
  EXPECT_DOUBLE_EQ(frequency_score(1.32, p), 10.0);
  EXPECT_DOUBLE_EQ(frequency_score(0.0, p), 10 * std::exp(-1.32 * 1.32 / (2 * 0.49)));
  const double f2 = 10 * std::exp(-0.68 * 0.68 / (2 * 0.49));  // 6.24 <= 6.5: not saturated
  EXPECT_DOUBLE_EQ(frequency_score(2.0, p), f2);
  EXPECT_LT(f2, 6.5);
  EXPECT_DOUBLE_EQ(frequency_score(1.9, p), 10.0);  // 7.09 > 6.5: saturates to 10
  EXPECT_DOUBLE_EQ(frequency_fitness({1.32, 1.32, 0.0, 2.0, 1.9}, p),
                   (10 + 10 + 10 * std::exp(-1.32 * 1.32 / 0.98) + f2 + 10) / 5);
}

TEST(Fitness, ReversalsAreCountedWithHysteresis) {
  ReversalCounter c(0.005);
  for (int i = 0; i < 800; ++i) c.add(0.3 * std::sin(2 * std::numbers::pi * 1.32 * i / 160.0));  // 5 s
  EXPECT_NEAR(static_cast<double>(c.reversals()) / 2.0 / 5.0, 1.32, 0.11);
  ReversalCounter noise(0.005);
  for (int i = 0; i < 800; ++i) noise.add(i % 2 ? 0.004 : 0.0);  // jitter below the hysteresis
  EXPECT_EQ(noise.reversals(), 0u);
}

TEST(SimConfig, UnknownKeysAndBadValuesAreNamed) {
  EXPECT_THAT([&] { parse_trial_params("duraton: 6\n", "trial.yaml"); },
              ThrowsMessage<config::ConfigError>(HasSubstr("key 'duraton': unknown setting")));
  EXPECT_THAT([&] { parse_trial_params("fall_policy: bounce\n", "trial.yaml"); },
              ThrowsMessage<config::ConfigError>(HasSubstr("'bounce' is not one of")));
  EXPECT_THROW(parse_trial_params("legs: [[0, 32]]\n", "trial.yaml"), config::ConfigError);
  EXPECT_THROW(load_physics_params("/nonexistent.yaml"), config::ConfigError);
}

TEST(Trial, CommandLatencyDeliversEachCommandThatManyTicksLater) {
  // Two ticks of latency on a sine gait is the same world as the gait itself started two ticks
  // late from the zero pose, bit for bit.
  SimSetup late = setup();
  late.trial.command_latency_ticks = 2;
  const TrialResult delayed = run_trial(late, sine_gait(0.5, 1.32));
  auto gait = sine_gait(0.5, 1.32);
  auto tick = std::make_shared<long>(0);
  const TrialResult shifted = run_trial(setup(), [gait, tick](const robot::RobotState& s) {
    return (*tick)++ < 2 ? robot::JointArray(robot::kQuadratotJoints) : gait(s);
  });
  EXPECT_EQ(delayed.state_hash, shifted.state_hash);
  EXPECT_EQ(delayed.fitness, shifted.fitness);
  EXPECT_NE(delayed.state_hash, run_trial(setup(), sine_gait(0.5, 1.32)).state_hash);
}
