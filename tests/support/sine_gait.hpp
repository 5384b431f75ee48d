// An open-loop pace for simulator tests: legs on each side in phase, the sides half a period
// apart, knees a quarter period ahead of the hips. (Measured at 0.5 rad, 1.32 Hz: 6.8 cm in 6 s,
// about the 1.09 cm/s of the real QuadraTot's hand-coded gait, from the QuadraTot papers.)
#pragma once

#include <cmath>
#include <memory>
#include <numbers>

#include <taugait/sim/trial.hpp>

namespace taugait::test {

inline sim::Controller sine_gait(double amplitude, double frequency) {
  auto tick = std::make_shared<long>(0);
  return [=](const robot::RobotState&) {
    robot::JointArray q(robot::kQuadratotJoints);
    const double t = static_cast<double>((*tick)++) / 160.0, w = 2 * std::numbers::pi * frequency;
    const double phase[4] = {0, 0, std::numbers::pi, std::numbers::pi};
    for (int l = 0; l < 4; ++l) {
      q[2 * l] = amplitude * std::sin(w * t + phase[l]);
      q[2 * l + 1] = amplitude * std::sin(w * t + phase[l] + std::numbers::pi / 2);
    }
    return q;
  };
}

}  // namespace taugait::test
