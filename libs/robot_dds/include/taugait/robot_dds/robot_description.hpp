// rt/taugait/robot_description: the robot behind the joint topics, its name and its joint names in
// the joint messages' order, published once (latched: a late reader gets it) by whoever owns
// joint_state. Tools name a joint message's values from it; a controller checks that the robot
// it drives is the one its configs describe.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <taugait/msg/joint.h>

namespace taugait::dds {
class Participant;
}

namespace taugait::robot_dds {

// `robot` (its URDF's name) with its joint names in servo order.
msg::RobotDescription describe_robot(const std::string& robot, const std::vector<std::string>& joint_names,
                                     const std::string& source);

// "" when `d` names `joint_names` in this order, else what differs ("'hexapod' from 'sim' has 18
// joints; this robot has 9", "joint 8 is 'tail' in 'quadratot' from 'sim'; here it is 'midline'").
std::string robot_description_problem(const msg::RobotDescription& d, const std::vector<std::string>& joint_names);

// The name attribute of the URDF at `path` (urdfdom). std::invalid_argument naming the file when
// it is unreadable or not a URDF.
std::string urdf_robot_name(const std::filesystem::path& path);

// Publishes `description` on the latched topic for as long as it lives.
class RobotDescriptionWriter {
 public:
  RobotDescriptionWriter(dds::Participant& participant, const msg::RobotDescription& description);
  ~RobotDescriptionWriter();
  RobotDescriptionWriter(const RobotDescriptionWriter&) = delete;
  RobotDescriptionWriter& operator=(const RobotDescriptionWriter&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taugait::robot_dds
