#include <taugait/controller/dds_robot.hpp>

#include <cmath>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include <taugait/robot_dds/conversions.hpp>
#include <taugait/robot_dds/robot_description.hpp>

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

DdsRobot::DdsRobot(dds::Participant& participant, std::string source, std::vector<std::string> joint_names,
                   dds::ReaderOptions state_options, Loop loop)
    : commands_(participant, msg::kJointCommandTopic, writer_role(loop)),
      states_(participant, msg::kJointStateTopic, reader_role(std::move(state_options), loop)),
      odometry_(participant, msg::kOdometryTopic, reader_role({}, loop)),
      description_(participant, msg::kRobotDescriptionTopic),
      source_(std::move(source)),
      joint_names_(std::move(joint_names)),
      latest_(robot::sized_state(joint_names_.size())) {
  states_.data_condition().set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available());
  odometry_.data_condition().set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available());
  arrivals_.attach_condition(states_.data_condition());
  arrivals_.attach_condition(odometry_.data_condition());
}

void DdsRobot::write(const robot::JointTargets& targets) {
  commands_.write(robot_dds::to_command(targets, source_));
}

void DdsRobot::expect_robot(std::vector<std::string> joint_names) {
  if (joint_names == joint_names_) return;
  joint_names_ = std::move(joint_names);
  latest_ = robot::sized_state(joint_names_.size());
  if (description_heard_) robot_mismatch_ = robot_dds::robot_description_problem(*description_heard_, joint_names_);
}

void DdsRobot::check_description() {
  for (msg::RobotDescription d; description_.take(d);) {
    description_heard_ = d;
    robot_mismatch_ = robot_dds::robot_description_problem(d, joint_names_);
    if (!robot_mismatch_.empty()) spdlog::error("the robot on the joint topics is not this one: {}", robot_mismatch_);
  }
}

bool DdsRobot::poll() {
  check_description();
  bool fresh = false;
  msg::JointState s;
  while (states_.take(s)) {
    auto checked = check(s);
    if (!checked) continue;
    const auto base = latest_.base;
    const bool contact = latest_.torso_contact;
    const double time = latest_.time;
    latest_ = *checked;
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

std::optional<robot::RobotState> DdsRobot::check(const msg::JointState& s) {
  auto checked = robot_dds::check_joint_state(s, joint_names_.size());
  if (checked.state) return checked.state;
  if (refused_states_++ == 0)  // once: a robot of another joint count would flood the log
    spdlog::error("joint_state from '{}' refused: {} (further refusals are counted, not logged)",
                  s.source().to_string(), checked.problem);
  last_refusal_ = checked.problem;
  return std::nullopt;
}

robot::RobotState DdsRobot::read() {
  poll();
  return latest_;
}

std::optional<robot::RobotState> DdsRobot::wait_for(std::uint64_t command_seq, std::chrono::milliseconds timeout) {
  // The simulator numbers a tick's joint state and odometry alike; either may arrive first.
  const auto end = std::chrono::steady_clock::now() + timeout;
  check_description();
  std::optional<msg::JointState> state;
  std::optional<robot::RobotState> converted;  // `state` through the seam, converted once
  for (;;) {
    msg::JointState s;
    while (states_.take(s)) {
      if (s.command_seq() != command_seq) continue;
      if (auto checked = check(s)) state = s, converted = checked;
    }
    msg::Odometry o;
    while (odometry_.take(o)) {
      pending_odometry_[o.seq()] = o;
      while (pending_odometry_.size() > 64) pending_odometry_.erase(pending_odometry_.begin());
    }
    if (state && !has_odometry_) {  // a robot without odometry (the hardware bridge)
      latest_ = *converted;
      latest_.time = stamp_time(*state);
      owner_ = state->source().to_string();
      return latest_;
    }
    if (state) {
      auto it = pending_odometry_.find(state->seq());
      if (it != pending_odometry_.end()) {
        robot::RobotState r = *converted;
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

bool DdsRobot::connect(std::chrono::milliseconds timeout, std::chrono::milliseconds odometry_timeout) {
  if (!commands_.wait_for_readers(1, timeout) || !states_.wait_for_writers(1, timeout)) return false;
  has_odometry_ = odometry_.wait_for_writers(1, odometry_timeout);
  return true;
}

double DdsRobot::stamp_time(const msg::JointState& s) {
  return s.stamp_sec() + 1e-9 * s.stamp_nanosec();
}

}  // namespace taugait::controller
