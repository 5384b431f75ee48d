// The robot's structure as read from its URDF through urdfdom: links in tree order (root
// first, every parent before its children), the servo joints in servo-ID order, inertias,
// collision shapes and every frame at the zero pose. Bullet-independent, so tests can check the
// model against the config before any physics runs.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <taugait/robot/robot.hpp>

#include <taugait/errors/errors.hpp>

namespace taugait::sim {

struct ShapeSpec {
  enum class Kind { box, sphere, cylinder } kind = Kind::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();            // box: full extents
  double radius = 0, length = 0;                             // sphere, cylinder (along local z)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

struct LinkSpec {
  std::string name;
  int parent = -1;  // index into links, -1 for the root
  int joint = -1;   // index into RobotModel::joints of the joint into this link, -1 for the root
  double mass = 0;
  Eigen::Isometry3d inertial = Eigen::Isometry3d::Identity();  // COM frame in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();           // about the COM, inertial-frame axes
  std::vector<ShapeSpec> shapes;
  Eigen::Isometry3d zero_pose = Eigen::Isometry3d::Identity();  // link frame in the model frame
};

struct JointSpec {
  std::string name;
  int parent_link = -1, child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  double lower = 0, upper = 0, effort = 0, velocity = 0;
};

struct RobotModel {
  std::string name;
  std::vector<LinkSpec> links;
  std::vector<JointSpec> joints;  // the servo joints, in servo order (1..robot::kMaxJoints)
  std::size_t joint_count() const { return joints.size(); }
  std::vector<std::string> joint_names() const;
  double total_mass() const;
  // Lowest point of any collision shape at the zero pose, in the model frame (z).
  double lowest_point() const;
};

// Parses and checks the URDF: every servo joint present and revolute with limits, positive
// masses, a tree with one root, no joint types besides revolute (fixed joints are not merged).
// `servo_joints` names the servo joints in servo order; empty means servo_joint_order's.
// Throws ModelError naming the problem.
RobotModel load_robot_model(const std::filesystem::path& urdf, const std::vector<std::string>& servo_joints = {});
RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& origin = "(string)",
                             const std::vector<std::string>& servo_joints = {});

// The servo order a URDF implies when nobody names it (sim/kinematic_tree.hpp).
std::vector<std::string> servo_joint_order(const std::string& urdf_xml, const std::string& origin = "(string)");

struct ModelError : BadInput {
  using BadInput::BadInput;
};

}  // namespace taugait::sim
