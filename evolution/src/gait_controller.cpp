#include <taugait/evolution/gait_controller.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

GaitController::GaitController(const SubstrateSpec& spec, const SubstrateLayout& layout,
                               const std::array<JointRange, kJoints>& joints)
    : net_(spec, layout.squash_inputs),
      joints_(joints),
      omega_(2 * std::numbers::pi * layout.gait_frequency / layout.tick_rate),
      oscillator_(layout.oscillator),
      inputs_(spec.num_inputs, 0.0),
      outputs_(spec.num_outputs, 0.0) {
  if (layout.inputs.size() != spec.num_inputs || layout.outputs.size() != spec.num_outputs) {
    throw InvalidInput("gait controller: substrate and layout sizes differ");
  }
  for (const auto& c : layout.inputs) {
    if (c.role == "sin")
      input_joint_.push_back(-1);
    else if (c.role == "cos")
      input_joint_.push_back(-2);
    else if (joint_of_role(c.role) >= 0)
      input_joint_.push_back(joint_of_role(c.role));
    else
      throw InvalidInput("substrate input cell role '" + c.role + "' is not 'joint N', 'sin' or 'cos'");
  }
  std::array<bool, kJoints> seen{};
  for (std::size_t o = 0; o < layout.outputs.size(); ++o) {
    const int j = joint_of_role(layout.outputs[o].role);
    if (j < 0 || seen[j])
      throw InvalidInput("substrate output cell role '" + layout.outputs[o].role + "' is not a new 'joint N'");
    seen[j] = true;
    output_of_joint_[j] = o;
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    if (!seen[j]) throw InvalidInput("substrate has no output for joint " + std::to_string(j));
  }
  reset();
}

void GaitController::reset() {
  net_.reset();
  previous_.fill(0.0);
  tick_ = 0;
  for (std::size_t j = 0; j < kJoints; ++j) targets_[j] = 0.5 * (joints_[j].lower + joints_[j].upper);
}

const std::array<double, kJoints>& GaitController::step() {
  const double phase = omega_ * static_cast<double>(tick_);
  for (std::size_t i = 0; i < input_joint_.size(); ++i) {
    const int r = input_joint_[i];
    inputs_[i] = r >= 0 ? previous_[r] : !oscillator_ ? 1.0 : r == -1 ? std::sin(phase) : std::cos(phase);
  }
  net_.step(inputs_, outputs_);
  for (std::size_t j = 0; j < kJoints; ++j) {
    const double o = outputs_[output_of_joint_[j]];
    previous_[j] = o;
    targets_[j] = joints_[j].lower + 0.5 * (o + 1.0) * (joints_[j].upper - joints_[j].lower);
  }
  ++tick_;
  return targets_;
}

}  // namespace taugait::evolution
