#include <taugait/experiment/transfer.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <taugait/evolution/errors.hpp>

namespace taugait::experiment {

JointSignals read_signals_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw evolution::InvalidInput("cannot read joint signals '" + path + "'");
  std::string line;
  if (!std::getline(in, line) || line.rfind("time,command_", 0) != 0)
    throw evolution::InvalidInput("'" + path +
                                  "' is not a `taugait run --csv` file (its header should start time,command_)");
  JointSignals s;
  constexpr std::size_t kColumns = 1 + 2 * robot::kJointCount + 3;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(x))
        throw evolution::InvalidInput(fmt::format("{}:{}: '{}' is not a number", path, n, cell));
      v.push_back(x);
    }
    if (v.size() != kColumns)
      throw evolution::InvalidInput(fmt::format("{}:{}: {} columns, expected {}", path, n, v.size(), kColumns));
    robot::JointArray c{}, p{};
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
      c[j] = v[1 + j];
      p[j] = v[1 + robot::kJointCount + j];
    }
    s.time.push_back(v[0]);
    s.command.push_back(c);
    s.position.push_back(p);
  }
  return s;
}

TransferComparison compare_signals(const JointSignals& sim, const JointSignals& servos, double from_time) {
  auto first = [&](const JointSignals& s) {
    return static_cast<std::size_t>(std::lower_bound(s.time.begin(), s.time.end(), from_time - 1e-9) - s.time.begin());
  };
  const std::size_t start = std::max(first(sim), first(servos));
  const std::size_t end = std::min(sim.time.size(), servos.time.size());
  if (start >= end)
    throw evolution::InvalidInput(fmt::format("no ticks to compare from {} s (the signals have {} and {} ticks)",
                                              from_time, sim.time.size(), servos.time.size()));
  TransferComparison c;
  c.ticks = end - start;
  robot::JointArray sum_joint{};
  double pos = 0, cmd = 0, sim_track = 0, servo_track = 0;
  for (std::size_t k = start; k < end; ++k) {
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
      const double d = sim.position[k][j] - servos.position[k][j];
      sum_joint[j] += d * d;
      pos += d * d;
      cmd += std::pow(sim.command[k][j] - servos.command[k][j], 2);
      sim_track += std::pow(sim.command[k][j] - sim.position[k][j], 2);
      servo_track += std::pow(servos.command[k][j] - servos.position[k][j], 2);
    }
  }
  const double n = static_cast<double>(c.ticks), nj = n * robot::kJointCount;
  for (std::size_t j = 0; j < robot::kJointCount; ++j) c.position_rms_joint[j] = std::sqrt(sum_joint[j] / n);
  c.position_rms = std::sqrt(pos / nj);
  c.command_rms = std::sqrt(cmd / nj);
  c.sim_tracking_rms = std::sqrt(sim_track / nj);
  c.servo_tracking_rms = std::sqrt(servo_track / nj);
  return c;
}

}  // namespace taugait::experiment
