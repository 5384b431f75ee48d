// The sim-to-real check's arithmetic: a champion's joint signals from the simulator (lock-step)
// against the same genome driven through controller -> bridge -> servos in real time. The servos'
// side has no ground and no odometry, so distance cannot be compared; what can is the joint
// trajectories (sim measured vs servo measured), the commands (the controller closes the loop on
// measured joints, so different feedback gives different commands), and each side's tracking error.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <taugait/robot/robot.hpp>

namespace taugait::experiment {

// The joint columns of a `taugait run --csv` file (sim/signals_csv.hpp).
struct JointSignals {
  std::vector<double> time;
  std::vector<robot::JointArray> command, position;
  std::vector<std::string> joint_names;  // servo order
};
// The columns of the joints `joint_names`; BadInput naming the file and line for a file that is not
// such a table.
JointSignals read_signals_csv(const std::string& path, const std::vector<std::string>& joint_names);

struct TransferComparison {
  std::size_t ticks = 0;                   // compared (from `from_time`, tick by tick)
  double position_rms = 0;                 // rad: sim measured vs servo measured, all joints
  robot::JointArray position_rms_joint{};  // rad, per joint
  std::vector<std::string> joint_names;    // of position_rms_joint
  double command_rms = 0;                  // rad: sim command vs servo-side command
  double sim_tracking_rms = 0;             // rad: command - measured, in simulation
  double servo_tracking_rms = 0;           // rad: command - measured, on the servos
};
// Tick k of one against tick k of the other (both at the control rate), from the first tick at or
// after `from_time` in either, up to the shorter; BadInput when nothing is left to compare.
TransferComparison compare_signals(const JointSignals& sim, const JointSignals& servos, double from_time);

}  // namespace taugait::experiment
