#include <taugait/robot_dds/conversions.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <utility>
#include <vector>

namespace taugait::robot_dds {

// The seam's flags are the wire's flags.
static_assert(robot::flags::voltage == msg::JOINT_ERROR_VOLTAGE &&
              robot::flags::angle_limit == msg::JOINT_ERROR_ANGLE_LIMIT &&
              robot::flags::overheat == msg::JOINT_ERROR_OVERHEAT && robot::flags::range == msg::JOINT_ERROR_RANGE &&
              robot::flags::checksum == msg::JOINT_ERROR_CHECKSUM &&
              robot::flags::overload == msg::JOINT_ERROR_OVERLOAD &&
              robot::flags::instruction == msg::JOINT_ERROR_INSTRUCTION &&
              robot::flags::command_clamped == msg::JOINT_FLAG_COMMAND_CLAMPED &&
              robot::flags::no_response == msg::JOINT_FLAG_NO_RESPONSE &&
              robot::flags::torque_off == msg::JOINT_FLAG_TORQUE_OFF &&
              robot::flags::not_started == msg::JOINT_FLAG_NOT_STARTED &&
              robot::flags::safety_hold == msg::JOINT_FLAG_SAFETY_HOLD);
static_assert(robot::kMaxJoints == msg::JOINT_MAX);

namespace {

template <class T>
std::vector<T> sequence(const robot::JointValues<T>& values) {
  return std::vector<T>(values.begin(), values.end());
}

}  // namespace

std::string joint_count_problem(std::string_view field, std::size_t size, std::size_t joints) {
  if (size == joints) return {};
  return std::string(field) + " has " + std::to_string(size) + (size == 1 ? " value" : " values") + "; the robot has " +
         std::to_string(joints) + (joints == 1 ? " joint" : " joints");
}

void stamp_now(std::int32_t& sec, std::uint32_t& nanosec) {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  sec = static_cast<std::int32_t>(ts.tv_sec);
  nanosec = static_cast<std::uint32_t>(ts.tv_nsec);
}

CheckedCommand check_command(const msg::JointCommand& cmd, std::size_t joints) {
  CheckedCommand out;
  out.problem = joint_count_problem("position", cmd.position().size(), joints);
  if (out.problem.empty() && (cmd.has_speed() || !cmd.speed().empty()))
    out.problem = joint_count_problem("speed", cmd.speed().size(), joints);
  if (!out.problem.empty()) return out;
  robot::JointTargets t;
  t.seq = cmd.seq();
  t.position = robot::JointArray(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    if (!std::isfinite(cmd.position()[j])) {
      out.problem = "position[" + std::to_string(j) + "] is " + (std::isnan(cmd.position()[j]) ? "NaN" : "infinite");
      return out;
    }
    t.position[j] = cmd.position()[j];
  }
  if (cmd.has_speed()) {
    robot::JointArray speed(joints);
    for (std::size_t j = 0; j < joints; ++j) {
      if (!std::isfinite(cmd.speed()[j])) {
        out.problem = "speed[" + std::to_string(j) + "] is not finite";
        return out;
      }
      speed[j] = cmd.speed()[j];
    }
    t.speed = speed;
  }
  out.targets = t;
  return out;
}

msg::JointCommand to_command(const robot::JointTargets& targets, const std::string& source) {
  msg::JointCommand c;
  stamp_now(c.stamp_sec(), c.stamp_nanosec());
  c.seq(targets.seq);
  c.position(sequence(targets.position));
  c.has_speed(targets.speed.has_value());
  if (targets.speed) c.speed(sequence(*targets.speed));
  c.source(source);
  return c;
}

msg::JointState to_joint_state(const robot::RobotState& s, std::uint64_t seq, std::uint32_t rejected,
                               const std::string& source) {
  msg::JointState m;
  stamp_now(m.stamp_sec(), m.stamp_nanosec());
  m.seq(seq);
  m.command_seq(s.command_seq);
  m.position(sequence(s.position));
  m.velocity(sequence(s.velocity));
  m.load(sequence(s.load));
  m.temperature(sequence(s.temperature));
  m.voltage(sequence(s.voltage));
  m.error_flags(sequence(s.error_flags));
  m.rejected_commands(rejected);
  m.source(source);
  return m;
}

msg::Odometry to_odometry(const robot::RobotState& s, std::uint64_t seq, const std::string& source) {
  msg::Odometry o;
  stamp_now(o.stamp_sec(), o.stamp_nanosec());
  o.seq(seq);
  o.sim_time(s.time);
  if (s.base) {
    o.position(s.base->position);
    o.orientation(s.base->orientation);
    o.linear_velocity(s.base->linear_velocity);
    o.angular_velocity(s.base->angular_velocity);
  }
  o.torso_contact(s.torso_contact);
  o.source(source);
  return o;
}

CheckedState check_joint_state(const msg::JointState& m, std::size_t joints) {
  CheckedState out;
  const std::pair<std::string_view, std::size_t> sizes[] = {
      {"position", m.position().size()}, {"velocity", m.velocity().size()},
      {"load", m.load().size()},         {"temperature", m.temperature().size()},
      {"voltage", m.voltage().size()},   {"error_flags", m.error_flags().size()}};
  for (const auto& [field, size] : sizes) {
    out.problem = joint_count_problem(field, size, joints);
    if (!out.problem.empty()) return out;
  }
  robot::RobotState s;
  s.command_seq = m.command_seq();
  s.position = {m.position().begin(), m.position().end()};
  s.velocity = {m.velocity().begin(), m.velocity().end()};
  s.load = {m.load().begin(), m.load().end()};
  s.temperature = {m.temperature().begin(), m.temperature().end()};
  s.voltage = {m.voltage().begin(), m.voltage().end()};
  s.error_flags = {m.error_flags().begin(), m.error_flags().end()};
  out.state = s;
  return out;
}

}  // namespace taugait::robot_dds
