// `taugait bridge --port DEV`: the real robot (or the virtual bus) as a DDS participant. It takes
// rt/taugait/joint_command, runs bus cycles at `cycle_rate` (sync write of the latest valid
// command, clamped to the limits; reads of every servo) and publishes rt/taugait/joint_state at
// 160 Hz with the hardware's ownership strength (20 > the simulator's 10), so it owns the topic
// while it lives and the simulator takes over again when it stops. Safety: a command watchdog
// (hold, then optionally limp), crouch-then-torque-off on SIGINT/SIGTERM, a silent servo reported
// by id while the others go on, and reconnection when the serial port vanishes and returns.
#pragma once

#include <cstdint>
#include <string>

#include <taugait/dds/options.hpp>

namespace taugait::bridge {

struct BridgeOptions {
  std::string port;    // overrides the config's
  std::string config;  // default configs/hardware/quadratot.yaml
  std::int32_t ownership_strength = 20;
  std::string source = "bridge";
  // The ROS 2 mirrors rt/joint_states and rt/robot_description (robot_dds/ros_mirror.hpp; no
  // rt/tf: a real robot's base pose is not known). The URDF defaults to the robot/ directory
  // beside the bus config's hardware/ directory.
  bool ros_mirror = true;
  std::string urdf;
  // Written (atomically, as JSON: port, cycle_rate, pid) once the bridge holds every servo and
  // publishes; removed when it stops. How a program waits for the bridge, instead of its log.
  std::string ready_file;
};

int run_bridge(const dds::DdsOptions& dds, const BridgeOptions& options);

}  // namespace taugait::bridge
