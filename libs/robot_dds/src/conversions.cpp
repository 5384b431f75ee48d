#include <taugait/robot_dds/conversions.hpp>

#include <cmath>
#include <ctime>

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
static_assert(msg::JOINT_COUNT == robot::kJointCount);

void stamp_now(std::int32_t& sec, std::uint32_t& nanosec) {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  sec = static_cast<std::int32_t>(ts.tv_sec);
  nanosec = static_cast<std::uint32_t>(ts.tv_nsec);
}

CheckedCommand check_command(const msg::JointCommand& cmd) {
  CheckedCommand out;
  robot::JointTargets t;
  t.seq = cmd.seq();
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    if (!std::isfinite(cmd.position()[j])) {
      out.problem = "position[" + std::to_string(j) + "] is " + (std::isnan(cmd.position()[j]) ? "NaN" : "infinite");
      return out;
    }
    t.position[j] = cmd.position()[j];
  }
  if (cmd.has_speed()) {
    robot::JointArray speed;
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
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
  c.position(targets.position);
  c.has_speed(targets.speed.has_value());
  if (targets.speed) c.speed(*targets.speed);
  c.source(source);
  return c;
}

msg::JointState to_joint_state(const robot::RobotState& s, std::uint64_t seq, std::uint32_t rejected,
                               const std::string& source) {
  msg::JointState m;
  stamp_now(m.stamp_sec(), m.stamp_nanosec());
  m.seq(seq);
  m.command_seq(s.command_seq);
  m.position(s.position);
  m.velocity(s.velocity);
  m.load(s.load);
  m.temperature(s.temperature);
  m.voltage(s.voltage);
  m.error_flags(s.error_flags);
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

robot::RobotState from_joint_state(const msg::JointState& m) {
  robot::RobotState s;
  s.command_seq = m.command_seq();
  s.position = m.position();
  s.velocity = m.velocity();
  s.load = m.load();
  s.temperature = m.temperature();
  s.voltage = m.voltage();
  s.error_flags = m.error_flags();
  return s;
}

}  // namespace taugait::robot_dds
