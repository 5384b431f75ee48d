// The substrate as a gait controller: each tick its inputs are its own previous outputs (the
// commanded joint values, as in the paper's code) plus sin and cos of the gait phase, and its
// outputs in [-1, 1] map linearly onto each joint's range.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <taugait/evolution/substrate_network.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::gait {

inline constexpr std::size_t kJoints = robot::kJointCount;

struct JointRange {
  double lower = 0, upper = 0;  // rad
};

class GaitController {
 public:
  // The layout's cell roles (joint_roles.hpp) say which input and output carries what; a layout
  // whose roles do not name every joint (check_joint_roles) is BadInput.
  GaitController(const evolution::SubstrateSpec& spec, const evolution::SubstrateLayout& layout,
                 const std::array<JointRange, kJoints>& joints);

  // Joint targets (rad) for the next tick; tick n is at time n / tick_rate.
  const std::array<double, kJoints>& step();
  void reset();
  std::uint64_t tick() const { return tick_; }

 private:
  evolution::SubstrateNetwork net_;
  std::array<JointRange, kJoints> joints_;
  double omega_;                  // rad per tick
  bool oscillator_;               // false: the sin/cos cells carry a constant 1
  std::vector<int> input_joint_;  // per input cell: joint index, -1 sin, -2 cos
  std::array<std::size_t, kJoints> output_of_joint_{};
  std::vector<double> inputs_, outputs_;
  std::array<double, kJoints> previous_{};  // last outputs per joint, in [-1, 1]
  std::array<double, kJoints> targets_{};
  std::uint64_t tick_ = 0;
};

}  // namespace taugait::gait
