#include <taugait/controller/dds_robot.hpp>

#include <cmath>
#include <stdexcept>
#include <thread>

#include <taugait/controller/controller_core.hpp>

#include <taugait/robot_dds/conversions.hpp>

namespace taugait::controller {

DdsRobot::DdsRobot(dds::Participant& participant, std::string source, dds::ReaderOptions state_options)
    : commands_(participant, msg::kJointCommandTopic),
      states_(participant, msg::kJointStateTopic, state_options),
      odometry_(participant, msg::kOdometryTopic),
      source_(std::move(source)) {}

void DdsRobot::write(const robot::JointTargets& targets) {
  commands_.write(robot_dds::to_command(targets, source_));
}

bool DdsRobot::poll() {
  bool fresh = false;
  msg::JointState s;
  while (states_.take(s)) {
    const auto base = latest_.base;
    const bool contact = latest_.torso_contact;
    latest_ = robot_dds::from_joint_state(s);
    latest_.base = base;
    latest_.torso_contact = contact;
    owner_ = s.source().to_string();
    fresh = true;
  }
  msg::Odometry o;
  while (odometry_.take(o)) {
    robot::BasePose b;
    b.position = o.position();
    b.orientation = o.orientation();
    b.linear_velocity = o.linear_velocity();
    b.angular_velocity = o.angular_velocity();
    latest_.base = b;
    latest_.time = o.sim_time();
    latest_.torso_contact = o.torso_contact();
  }
  return fresh;
}

robot::RobotState DdsRobot::read() {
  poll();
  return latest_;
}

std::optional<robot::RobotState> DdsRobot::wait_for(std::uint64_t command_seq, std::chrono::milliseconds timeout) {
  // The simulator numbers a tick's joint state and odometry alike; either may arrive first.
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::optional<msg::JointState> state;
  while (std::chrono::steady_clock::now() < end) {
    msg::JointState s;
    while (states_.take(s)) {
      if (s.command_seq() == command_seq) state = s;
    }
    msg::Odometry o;
    while (odometry_.take(o)) {
      pending_odometry_[o.seq()] = o;
      while (pending_odometry_.size() > 64) pending_odometry_.erase(pending_odometry_.begin());
    }
    if (state) {
      auto it = pending_odometry_.find(state->seq());
      if (it != pending_odometry_.end()) {
        robot::RobotState r = robot_dds::from_joint_state(*state);
        const msg::Odometry& od = it->second;
        r.base = robot::BasePose{od.position(), od.orientation(), od.linear_velocity(), od.angular_velocity()};
        r.time = od.sim_time();
        r.torso_contact = od.torso_contact();
        owner_ = state->source().to_string();
        latest_ = r;
        return r;
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  return std::nullopt;
}

sim::TrialResult run_lockstep_trial(DdsRobot& robot, ControllerCore& core, const sim::TrialParams& params) {
  std::optional<robot::RobotState> start;
  for (int attempt = 0; attempt < 50 && !start; ++attempt) {
    robot::JointTargets reset;
    reset.seq = 0;
    robot.write(reset);
    start = robot.wait_for(0, std::chrono::milliseconds(200));
  }
  if (!start) throw std::runtime_error("the lock-step simulator sent no settled state");
  sim::TrialScorer scorer(params, *start);
  const auto ticks = static_cast<long>(std::lround(params.duration * params.control_rate));
  for (long t = 0; t < ticks; ++t) {
    const robot::JointTargets targets = core.tick();
    std::optional<robot::RobotState> state;
    for (int attempt = 0; attempt < 10 && !state; ++attempt) {  // best effort: resend if lost
      robot.write(targets);
      state = robot.wait_for(targets.seq, std::chrono::milliseconds(500));
    }
    if (!state) throw std::runtime_error("the simulator did not answer command " + std::to_string(targets.seq));
    if (!scorer.tick(targets.position, *state)) break;
  }
  return scorer.finish();
}

bool DdsRobot::connect(std::chrono::milliseconds timeout) {
  return commands_.wait_for_readers(1, timeout) && states_.wait_for_writers(1, timeout) &&
         odometry_.wait_for_writers(1, timeout);
}

}  // namespace taugait::controller
