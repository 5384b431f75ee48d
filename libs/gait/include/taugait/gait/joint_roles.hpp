// The roles of a gait substrate's cells, for a robot of N joints: an input cell "joint j" carries
// joint j's last commanded value, an output cell "joint j" its next target, and "sin" and "cos"
// (inputs only) the gait phase. The substrate itself only knows that each role is there once.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include <taugait/evolution/substrate.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::gait {

// The joint a role "joint j" names (j a decimal without leading zeros, below `joints`), or -1.
int joint_of_role(const std::string& role, std::size_t joints);

// Every input is 'sin', 'cos' or a 'joint j', and every joint has one input and one output cell;
// BadInput naming `origin`, the cell and the role otherwise.
void check_joint_roles(const evolution::SubstrateLayout& layout, std::size_t joints, const std::string& origin);

// A substrate file, read and checked for a robot of `joints` joints (0: as many as it has outputs).
evolution::SubstrateLayout load_gait_substrate(const std::filesystem::path& file, std::size_t joints = 0);

}  // namespace taugait::gait
