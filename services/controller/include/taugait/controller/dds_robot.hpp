// The robot on the other side of the DDS topics: write() publishes rt/taugait/joint_command,
// read() returns the latest rt/taugait/joint_state plus the body pose from rt/taugait/odometry.
// Whoever owns joint_state (simulator or hardware bridge) is the robot. A robot that publishes
// no odometry (the bridge: a real robot has no tracker) has no base pose, and its time is the
// joint states' stamps.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/robot/robot.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::controller {

enum class Loop {
  realtime,  // the 160 Hz topics: best effort, keep last 1, deadline (a real robot or `sim --clock realtime`)
  lockstep,  // request/reply with `taugait sim --clock lockstep`: reliable, no deadline (QosRole::lockstep)
};

class DdsRobot : public robot::Robot {
 public:
  // `joint_names`: the robot this controller drives, in servo order; states of another joint count
  // are refused, and a robot description naming other joints is reported.
  DdsRobot(dds::Participant& participant, std::string source, std::vector<std::string> joint_names,
           dds::ReaderOptions state_options = {}, Loop loop = Loop::realtime);
  // Another robot from now on (a worker's next trial may run another set-up).
  void expect_robot(std::vector<std::string> joint_names);
  std::size_t joint_count() const { return joint_names_.size(); }
  void write(const robot::JointTargets& targets) override;
  // The newest state heard (default-constructed before any).
  robot::RobotState read() override;
  // Takes everything waiting; true when a new state arrived.
  bool poll();
  // Waits (on a WaitSet: woken by the sample, not polled) for the state answering command `seq`
  // and its odometry; nullopt after `timeout`.
  std::optional<robot::RobotState> wait_for(std::uint64_t command_seq, std::chrono::milliseconds timeout);
  // Matched both ways on the joint topics within `timeout`; odometry is waited for
  // `odometry_timeout` more, and has_odometry() says whether it came.
  bool connect(std::chrono::milliseconds timeout,
               std::chrono::milliseconds odometry_timeout = std::chrono::milliseconds(20000));
  bool has_odometry() const { return has_odometry_; }
  dds::ReaderEndpoint& state_reader() { return states_; }
  std::string owner() const { return owner_; }  // JointState.source of the newest state
  // States refused (robot_dds::check_joint_state: e.g. another robot's joint count) and why the
  // last one was; such a state is never read.
  std::uint64_t refused_states() const { return refused_states_; }
  const std::string& last_refusal() const { return last_refusal_; }
  // What differs between the robot on the topics (rt/taugait/robot_description) and this build's
  // ("" while none differs or none was heard); logged as an error when it is heard.
  const std::string& robot_mismatch() const { return robot_mismatch_; }

 private:
  dds::Writer<msg::JointCommand> commands_;
  dds::Reader<msg::JointState> states_;
  dds::Reader<msg::Odometry> odometry_;
  dds::Reader<msg::RobotDescription> description_;  // latched: checked as it arrives
  std::string source_;
  std::vector<std::string> joint_names_;
  std::optional<msg::RobotDescription> description_heard_;
  robot::RobotState latest_;
  std::string owner_;
  bool has_odometry_ = true;
  std::uint64_t refused_states_ = 0;
  std::string last_refusal_;
  std::string robot_mismatch_;
  void check_description();
  static double stamp_time(const msg::JointState& s);
  std::optional<robot::RobotState> check(const msg::JointState& s);  // counts and logs a refusal
  std::map<std::uint64_t, msg::Odometry> pending_odometry_;          // by seq, for wait_for()
  eprosima::fastdds::dds::WaitSet arrivals_;                         // states_ and odometry_ have data
};

}  // namespace taugait::controller
