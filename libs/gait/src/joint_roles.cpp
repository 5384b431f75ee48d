#include <taugait/gait/joint_roles.hpp>

#include <vector>

#include <taugait/errors/errors.hpp>

namespace taugait::gait {

namespace ev = evolution;

int joint_of_role(const std::string& role, std::size_t joints) {
  constexpr std::size_t kPrefix = 6;  // "joint "
  if (role.size() <= kPrefix || role.size() > kPrefix + 4 || role.rfind("joint ", 0) != 0) return -1;
  if (role[kPrefix] == '0' && role.size() > kPrefix + 1) return -1;  // "joint 01" names no joint
  std::size_t j = 0;
  for (std::size_t i = kPrefix; i < role.size(); ++i) {
    if (role[i] < '0' || role[i] > '9') return -1;
    j = 10 * j + static_cast<std::size_t>(role[i] - '0');
  }
  return j < joints ? static_cast<int>(j) : -1;
}

void check_joint_roles(const ev::SubstrateLayout& l, std::size_t joints, const std::string& origin) {
  const std::string range = "(N in 0.." + std::to_string(joints - 1) + ")";
  std::vector<bool> input(joints, false), output(joints, false);
  for (std::size_t i = 0; i < l.inputs.size(); ++i) {
    const auto& role = l.inputs[i].role;
    if (role == "sin" || role == "cos") continue;
    const int j = joint_of_role(role, joints);
    if (j < 0)
      throw BadInput(origin + ": inputs[" + std::to_string(i) + "]: role '" + role + "' is not 'joint N' " + range +
                     ", 'sin' or 'cos'");
    if (input[static_cast<std::size_t>(j)])
      throw BadInput(origin + ": inputs[" + std::to_string(i) + "]: role '" + role +
                     "' appears twice in the input layer");
    input[static_cast<std::size_t>(j)] = true;
  }
  for (std::size_t i = 0; i < l.outputs.size(); ++i) {
    const auto& role = l.outputs[i].role;
    const int j = joint_of_role(role, joints);
    if (j < 0)
      throw BadInput(origin + ": outputs[" + std::to_string(i) + "]: role '" + role + "' is not 'joint N' " + range);
    if (output[static_cast<std::size_t>(j)])
      throw BadInput(origin + ": outputs[" + std::to_string(i) + "]: role '" + role +
                     "' appears twice in the output layer");
    output[static_cast<std::size_t>(j)] = true;
  }
  for (std::size_t j = 0; j < joints; ++j) {
    if (!input[j]) throw BadInput(origin + ": the input layer has no cell for 'joint " + std::to_string(j) + "'");
    if (!output[j]) throw BadInput(origin + ": the output layer has no cell for 'joint " + std::to_string(j) + "'");
  }
}

ev::SubstrateLayout load_gait_substrate(const std::filesystem::path& file, std::size_t joints) {
  ev::SubstrateLayout l = ev::load_substrate_layout(file);
  check_joint_roles(l, joints == 0 ? l.outputs.size() : joints, file.string());
  return l;
}

}  // namespace taugait::gait
