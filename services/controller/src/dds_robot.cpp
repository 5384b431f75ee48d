#include <taugait/controller/dds_robot.hpp>

#include <cmath>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include <taugait/controller/controller_core.hpp>
#include <taugait/robot/periodic_clock.hpp>

#include <taugait/robot_dds/conversions.hpp>

namespace taugait::controller {

namespace {

dds::WriterOptions writer_role(Loop loop) {
  dds::WriterOptions w;
  if (loop == Loop::lockstep) w.role = msg::QosRole::lockstep;
  return w;
}
dds::ReaderOptions reader_role(dds::ReaderOptions r, Loop loop) {
  if (loop == Loop::lockstep) r.role = msg::QosRole::lockstep;
  return r;
}

}  // namespace

DdsRobot::DdsRobot(dds::Participant& participant, std::string source, dds::ReaderOptions state_options, Loop loop)
    : commands_(participant, msg::kJointCommandTopic, writer_role(loop)),
      states_(participant, msg::kJointStateTopic, reader_role(state_options, loop)),
      odometry_(participant, msg::kOdometryTopic, reader_role({}, loop)),
      source_(std::move(source)) {
  states_.data_condition().set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available());
  odometry_.data_condition().set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available());
  arrivals_.attach_condition(states_.data_condition());
  arrivals_.attach_condition(odometry_.data_condition());
}

void DdsRobot::write(const robot::JointTargets& targets) {
  commands_.write(robot_dds::to_command(targets, source_));
}

bool DdsRobot::poll() {
  bool fresh = false;
  msg::JointState s;
  while (states_.take(s)) {
    const auto base = latest_.base;
    const bool contact = latest_.torso_contact;
    const double time = latest_.time;
    latest_ = robot_dds::from_joint_state(s);
    latest_.base = base;
    latest_.torso_contact = contact;
    latest_.time = has_odometry_ ? time : stamp_time(s);  // a robot without odometry: its own clock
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
  for (;;) {
    msg::JointState s;
    while (states_.take(s)) {
      if (s.command_seq() == command_seq) state = s;
    }
    msg::Odometry o;
    while (odometry_.take(o)) {
      pending_odometry_[o.seq()] = o;
      while (pending_odometry_.size() > 64) pending_odometry_.erase(pending_odometry_.begin());
    }
    if (state && !has_odometry_) {  // a robot without odometry (the hardware bridge)
      latest_ = robot_dds::from_joint_state(*state);
      latest_.time = stamp_time(*state);
      owner_ = state->source().to_string();
      return latest_;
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
    const auto left = end - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return std::nullopt;
    // Everything available was taken above, so the wait returns on the next sample (or times out).
    eprosima::fastdds::dds::ConditionSeq active;
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    arrivals_.wait(active, eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                                          static_cast<std::uint32_t>(ns % 1000000000)));
  }
}

sim::TrialResult run_lockstep_trial(DdsRobot& robot, ControllerCore& core, const sim::TrialParams& params) {
  // The reset is sent again until answered: our reader may have matched the simulator's writer
  // before that writer matched our reader, and a reply written in between never reaches us. A
  // repeated reset is harmless (the same settled world; its extra reply answers seq 0, not 1).
  robot::JointTargets reset;
  reset.seq = 0;
  std::optional<robot::RobotState> start;
  for (int attempt = 0; attempt < 20 && !start; ++attempt) {
    robot.write(reset);
    start = robot.wait_for(0, std::chrono::milliseconds(500));
  }
  if (!start) throw std::runtime_error("the lock-step simulator sent no settled state within 10 s");
  sim::TrialScorer scorer(params, *start);
  const auto ticks = static_cast<long>(std::lround(params.duration * params.control_rate));
  for (long t = 0; t < ticks; ++t) {
    const robot::JointTargets targets = core.tick();
    robot.write(targets);
    const std::optional<robot::RobotState> state = robot.wait_for(targets.seq, std::chrono::seconds(5));
    if (!state) {
      throw std::runtime_error("the lock-step simulator did not answer command " + std::to_string(targets.seq) +
                               " within 5 s");
    }
    if (!scorer.tick(targets.position, *state)) break;
  }
  return scorer.finish();
}

sim::TrialResult run_realtime_trial(DdsRobot& robot, ControllerCore& core, const sim::TrialParams& params,
                                    bool (*stop)()) {
  std::optional<robot::RobotState> start = robot.wait_for(0, std::chrono::seconds(10));
  if (!start) throw std::runtime_error("the simulator sent no state");
  sim::TrialScorer scorer(params, *start);
  const auto ticks = static_cast<long>(std::lround(params.duration * params.control_rate));
  robot::PeriodicClock ticker(params.control_rate);
  for (long t = 0; t < ticks && !stop(); ++t) {
    const robot::JointTargets targets = core.tick();
    robot.write(targets);
    ticker.sleep();
    if (!scorer.tick(targets.position, robot.read())) break;
  }
  if (ticker.skipped())
    spdlog::warn(
        "the controller fell behind real time: {} control periods skipped; a stalled real-time trial is not the "
        "trial the simulator scores in lock-step",
        ticker.skipped());
  return scorer.finish();
}

bool DdsRobot::connect(std::chrono::milliseconds timeout, std::chrono::milliseconds odometry_timeout) {
  if (!commands_.wait_for_readers(1, timeout) || !states_.wait_for_writers(1, timeout)) return false;
  has_odometry_ = odometry_.wait_for_writers(1, odometry_timeout);
  return true;
}

double DdsRobot::stamp_time(const msg::JointState& s) {
  return s.stamp_sec() + 1e-9 * s.stamp_nanosec();
}

}  // namespace taugait::controller
