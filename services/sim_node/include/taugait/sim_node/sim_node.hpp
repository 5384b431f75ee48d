// `taugait sim`: the simulated Quadratot as a DDS participant, a drop-in stand-in for the real
// robot. It takes rt/taugait/joint_command and publishes rt/taugait/joint_state and
// rt/taugait/odometry with the simulator's (lower) ownership strength, so a hardware bridge
// that appears takes over joint_state and the simulator hands it back when the bridge goes.
//
// Clocks: realtime steps one control period per 1/160 s of wall time (absolute schedule, the
// last valid command held when commands stop); lockstep steps one control period per command
// received, as fast as the peer goes (deterministic networked trials: the same commands give the
// same states as an in-process trial). In lockstep a command with seq 0 asks for a new trial: a
// fresh world, settled, answered with its state (command_seq 0) and no step; before the first
// command that settled state is re-published every 0.1 s. A command with a NaN or infinite value is refused and
// counted (JointState.rejected_commands) and the last valid one holds; out-of-range values are
// clamped by the servos and flagged (JOINT_FLAG_COMMAND_CLAMPED).
#pragma once

#include <cstdint>
#include <string>

#include <taugait/dds/options.hpp>

namespace taugait::sim_node {

enum class Clock { realtime, lockstep };

struct SimNodeOptions {
  Clock clock = Clock::realtime;
  std::int32_t ownership_strength = 10;  // the bridge uses 20
  std::string source = "sim";            // JointState.source / Odometry.source
  std::string config_dir;                // default: config::ConfigSet()'s
  std::uint64_t ticks = 0;               // stop after this many control ticks (0 = until signalled)
  bool settle = true;                    // rest at the zero pose for trial.settle_time first
  // The ROS 2 mirrors rt/joint_states, rt/tf, rt/robot_description (robot_dds/ros_mirror.hpp),
  // published while no stronger writer owns joint_state. The CLI turns them on for the realtime
  // clock only: a lock-step sim runs trials as fast as it can, for an evaluator, not a viewer.
  bool ros_mirror = false;
};

// Runs until SIGINT/SIGTERM (or `ticks`); returns the exit status.
int run_sim_node(const dds::DdsOptions& dds, const SimNodeOptions& options);

}  // namespace taugait::sim_node
