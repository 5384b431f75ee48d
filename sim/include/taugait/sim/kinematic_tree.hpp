// Any robot's joint tree as its URDF gives it (through urdfdom): every link, every joint with
// its place at the zero pose. Unlike RobotModel it asks nothing of the robot (no servo names, no
// masses, no joint count), so tools that work for any robot, such as the substrate generator,
// can read a URDF that the simulator cannot run yet.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include <taugait/sim/robot_model.hpp>  // ModelError

namespace taugait::sim {

struct TreeJoint {
  std::string name;
  bool movable = false;                   // revolute, continuous, prismatic (fixed and floating/planar are not)
  int parent_link = -1, child_link = -1;  // indices into KinematicTree::links
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // joint frame origin at the zero pose, model frame
};

struct KinematicTree {
  std::vector<std::string> links;  // depth first from the root, each parent before its children
  std::vector<int> parent_joint;   // per link, index into joints of the joint into it; -1 for the root
  std::vector<TreeJoint> joints;   // in the order the depth-first walk meets them (a link's in urdfdom's order)
  // The joints below a link, as indices into joints.
  std::vector<int> child_joints(int link) const;
  // Index of the joint named `name`, or -1.
  int find_joint(const std::string& name) const;
};

// The servo order a robot's joints take when nobody names it: the Quadratot's own order when the
// movable joints are its nine, else the movable joints in the tree's depth-first order (urdfdom
// lists a link's joints by name), so a hexapod's legs come out leg by leg, each from the body out.
std::vector<std::string> servo_joint_order(const KinematicTree& tree);

// Throws ModelError (sim/robot_model.hpp) on XML that urdfdom cannot parse.
KinematicTree parse_kinematic_tree(const std::string& urdf_xml, const std::string& origin = "(string)");
KinematicTree load_kinematic_tree(const std::filesystem::path& urdf);

}  // namespace taugait::sim
