#include <taugait/sim_node/sim_node.hpp>

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <memory>

#include <taugait/config/config_set.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/robot/periodic_clock.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/robot_dds/robot_description.hpp>
#include <taugait/robot_dds/ros_mirror.hpp>
#include <taugait/sim/bullet_robot.hpp>
#include <taugait/sim/sim_config.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::sim_node {

namespace {

bool shutting_down() {
  auto* s = dds::Shutdown::instance();
  return s && s->requested();
}

struct Node {
  sim::SimSetup setup;
  std::unique_ptr<sim::BulletRobot> robot;
  dds::Participant participant;
  dds::Reader<msg::JointCommand> commands;
  dds::Writer<msg::JointState> states;
  dds::Writer<msg::Odometry> odometry;
  robot_dds::RobotDescriptionWriter description;  // the robot's name and joint names, latched
  std::string source;
  robot::JointTargets held;  // the last valid command
  std::uint32_t rejected = 0;
  std::uint64_t seq = 0;
  // The ROS 2 mirrors, and an exclusive-ownership reader of joint_state that tells whether a
  // stronger writer (a bridge) owns the robot now: then the bridge mirrors and the sim is quiet,
  // so ROS tools (which have no ownership) see one robot, not two.
  std::unique_ptr<robot_dds::RosMirror> mirror;
  std::unique_ptr<dds::Reader<msg::JointState>> owner;
  std::chrono::steady_clock::time_point other_owner_seen{};

  Node(const dds::DdsOptions& dds_options, const SimNodeOptions& o, sim::SimSetup s)
      : setup(std::move(s)),
        robot(std::make_unique<sim::BulletRobot>(setup.model, setup.servo, setup.physics, setup.trial.control_rate)),
        participant(named(dds_options, "taugait sim")),
        commands(participant, msg::kJointCommandTopic, command_role(o.clock)),
        states(participant, msg::kJointStateTopic, strength(o.ownership_strength, o.clock)),
        odometry(participant, msg::kOdometryTopic, strength(o.ownership_strength, o.clock)),
        description(participant, robot_dds::describe_robot(setup.model.name, setup.model.joint_names(), o.source)),
        source(o.source) {
    held = robot::zero_targets(setup.model.joint_count());  // the zero pose until a command comes
    if (o.ros_mirror) {
      robot_dds::RosMirrorOptions mirror_options;
      mirror_options.urdf = config::ConfigSet(o.config_dir).robot_urdf();
      mirror_options.joint_names = setup.model.joint_names();
      mirror = std::make_unique<robot_dds::RosMirror>(participant, mirror_options);
      owner = std::make_unique<dds::Reader<msg::JointState>>(participant, msg::kJointStateTopic);
    }
  }

  void mirror_unless_owned_elsewhere(const robot::RobotState& s, const msg::JointState& published) {
    msg::JointState seen;
    const auto now = std::chrono::steady_clock::now();
    while (owner->take(seen)) {
      if (seen.source() != source) other_owner_seen = now;
    }
    if (now - other_owner_seen > std::chrono::milliseconds(100))
      mirror->publish(s, published.stamp_sec(), published.stamp_nanosec());
  }

  static dds::DdsOptions named(dds::DdsOptions o, const char* name) {
    return dds::for_component(std::move(o), name, "sim");
  }
  // Lock-step is request/reply with one peer (QosRole::lockstep); real time the 160 Hz roles.
  static dds::WriterOptions strength(std::int32_t s, Clock clock) {
    dds::WriterOptions w;
    w.ownership_strength = s;
    if (clock == Clock::lockstep) w.role = msg::QosRole::lockstep;
    return w;
  }
  static dds::ReaderOptions command_role(Clock clock) {
    dds::ReaderOptions r;
    if (clock == Clock::lockstep) r.role = msg::QosRole::lockstep;
    return r;
  }

  // A valid command becomes the held one; an invalid one is refused and counted.
  void accept(const msg::JointCommand& cmd) {
    auto checked = robot_dds::check_command(cmd, setup.model.joint_count());
    if (checked.targets) {
      held = *checked.targets;
    } else if (rejected++ % 100 == 0) {
      spdlog::warn("rejected joint command {} from '{}': {} ({} rejected so far)", cmd.seq(), cmd.source(),
                   checked.problem, rejected);
    }
  }

  // Takes everything waiting (real time: the newest valid command holds).
  void take_commands() {
    msg::JointCommand cmd;
    while (commands.take(cmd)) accept(cmd);
  }

  // A fresh world, settled at the zero pose for the trial's settle time (exactly as run_trial starts).
  void reset(bool settle) {
    robot = settle
                ? sim::settled_robot(setup)
                : std::make_unique<sim::BulletRobot>(setup.model, setup.servo, setup.physics, setup.trial.control_rate);
    held = robot::zero_targets(setup.model.joint_count());
  }

  void publish(const robot::RobotState& s) {
    ++seq;
    const msg::JointState joints = robot_dds::to_joint_state(s, seq, rejected, source);
    // One instant, one stamp: the odometry (and the mirrors) of a tick carry the joint state's.
    msg::Odometry pose = robot_dds::to_odometry(s, seq, source);
    pose.stamp_sec(joints.stamp_sec());
    pose.stamp_nanosec(joints.stamp_nanosec());
    states.write(joints);
    odometry.write(pose);
    if (mirror) mirror_unless_owned_elsewhere(s, joints);
  }

  void tick() {
    robot->write(held);
    publish(robot->read());
  }
};

}  // namespace

int run_sim_node(const dds::DdsOptions& dds_options, const SimNodeOptions& o) {
  sim::SimSetup setup = sim::load_sim_setup(o.config_dir);
  Node node(dds_options, o, std::move(setup));
  node.reset(o.settle);
  spdlog::info("taugait sim up: {} clock, ownership strength {}, source '{}'",
               o.clock == Clock::realtime ? "realtime" : "lockstep", o.ownership_strength, o.source);

  if (o.clock == Clock::lockstep) {
    dds::TakeLoop loop;
    bool started = false;
    loop.add(node.commands, [&] {
      // One control period per command received (an invalid one advances with the held command,
      // so the peer is never left waiting). Seq 0 asks for a new trial: a fresh, settled world,
      // answered with its state and no step.
      msg::JointCommand cmd;
      while (node.commands.take(cmd)) {
        started = true;
        if (cmd.seq() == 0) {
          node.reset(o.settle);
          robot::RobotState s = node.robot->read();
          s.command_seq = 0;
          node.publish(s);
          continue;
        }
        node.accept(cmd);
        node.tick();
        if (o.ticks && node.seq >= o.ticks) loop.stop();
      }
    });
    // Until commands come: the settled state, again and again (command_seq 0), so a peer can see
    // the simulator is ready and where the robot starts (best effort may drop any one of them).
    auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    loop.run(std::chrono::milliseconds(20), [&] {
      if (started || std::chrono::steady_clock::now() - last < std::chrono::milliseconds(100)) return;
      last = std::chrono::steady_clock::now();
      node.publish(node.robot->read());
    });
  } else {
    const double rate = node.setup.trial.control_rate;
    robot::PeriodicClock clock(rate);
    while (!shutting_down() && (o.ticks == 0 || node.seq < o.ticks)) {
      node.take_commands();
      node.tick();
      clock.sleep();
      if (node.seq % static_cast<std::uint64_t>(rate) == 0) {
        if (const auto skipped = clock.take_skipped())
          spdlog::warn(
              "fell behind real time: the world paused for {} control periods ({:.0f} ms) instead of "
              "catching up ({} skipped since the start)",
              skipped, 1e3 * static_cast<double>(skipped) * clock.period_seconds(), clock.skipped());
      }
    }
  }
  spdlog::info("taugait sim down after {} ticks ({} commands rejected)", node.seq, node.rejected);
  return 0;
}

}  // namespace taugait::sim_node
