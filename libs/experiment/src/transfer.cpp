#include <taugait/experiment/transfer.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <taugait/errors/errors.hpp>
#include <taugait/sim/signals_csv.hpp>

namespace taugait::experiment {

JointSignals read_signals_csv(const std::string& path, const std::vector<std::string>& joint_names) {
  sim::SignalsFile file;
  try {
    file = sim::read_signals_csv(path, joint_names);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string(e.what()) + " (expected a `taugait run --csv` file)");
  }
  if (!file.has_command)
    throw BadInput("'" + path + "' has no command_<joint> columns (expected a `taugait run --csv` file)");
  return {std::move(file.signals.time), std::move(file.signals.command), std::move(file.signals.position), joint_names};
}

TransferComparison compare_signals(const JointSignals& sim, const JointSignals& servos, double from_time) {
  auto first = [&](const JointSignals& s) {
    return static_cast<std::size_t>(std::lower_bound(s.time.begin(), s.time.end(), from_time - 1e-9) - s.time.begin());
  };
  const std::size_t start = std::max(first(sim), first(servos));
  const std::size_t end = std::min(sim.time.size(), servos.time.size());
  if (start >= end)
    throw BadInput(fmt::format("no ticks to compare from {} s (the signals have {} and {} ticks)", from_time,
                               sim.time.size(), servos.time.size()));
  if (sim.joint_names != servos.joint_names)
    throw BadInput(fmt::format("the signals are of two robots ({} and {} joints, or joints named otherwise)",
                               sim.joint_names.size(), servos.joint_names.size()));
  const std::size_t joints = sim.joint_names.size();
  TransferComparison c;
  c.ticks = end - start;
  c.joint_names = sim.joint_names;
  robot::JointArray sum_joint(joints);
  double pos = 0, cmd = 0, sim_track = 0, servo_track = 0;
  for (std::size_t k = start; k < end; ++k) {
    for (std::size_t j = 0; j < joints; ++j) {
      const double d = sim.position[k][j] - servos.position[k][j];
      sum_joint[j] += d * d;
      pos += d * d;
      cmd += std::pow(sim.command[k][j] - servos.command[k][j], 2);
      sim_track += std::pow(sim.command[k][j] - sim.position[k][j], 2);
      servo_track += std::pow(servos.command[k][j] - servos.position[k][j], 2);
    }
  }
  const double n = static_cast<double>(c.ticks), nj = n * static_cast<double>(joints);
  c.position_rms_joint = robot::JointArray(joints);
  for (std::size_t j = 0; j < joints; ++j) c.position_rms_joint[j] = std::sqrt(sum_joint[j] / n);
  c.position_rms = std::sqrt(pos / nj);
  c.command_rms = std::sqrt(cmd / nj);
  c.sim_tracking_rms = std::sqrt(sim_track / nj);
  c.servo_tracking_rms = std::sqrt(servo_track / nj);
  return c;
}

}  // namespace taugait::experiment
