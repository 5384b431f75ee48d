#include <taugait/sim/kinematic_tree.hpp>

#include <Eigen/Geometry>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>

#include <taugait/config/input_file.hpp>
#include <taugait/robot/robot.hpp>

#include "urdf_pose.hpp"

namespace taugait::sim {

namespace {

bool is_movable(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC;
}

}  // namespace

std::vector<int> KinematicTree::child_joints(int link) const {
  std::vector<int> out;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].parent_link == link) out.push_back(static_cast<int>(j));
  return out;
}

int KinematicTree::find_joint(const std::string& name) const {
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return static_cast<int>(j);
  return -1;
}

KinematicTree parse_kinematic_tree(const std::string& xml, const std::string& origin) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf || !urdf->getRoot()) throw ModelError(origin + ": not a valid URDF (urdfdom could not parse it)");
  KinematicTree tree;
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent_joint;
    Eigen::Isometry3d pose;  // the link frame at the zero pose, in the model frame
  };
  std::vector<Item> stack{{urdf->getRoot(), -1, Eigen::Isometry3d::Identity()}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(tree.links.size());
    tree.links.push_back(item.link->name);
    tree.parent_joint.push_back(item.parent_joint);
    if (item.parent_joint >= 0) tree.joints[static_cast<std::size_t>(item.parent_joint)].child_link = index;
    std::vector<Item> children;
    for (const auto& j : item.link->child_joints) {
      const Eigen::Isometry3d frame = item.pose * to_isometry(j->parent_to_joint_origin_transform);
      TreeJoint t;
      t.name = j->name;
      t.movable = is_movable(j->type);
      t.parent_link = index;
      t.position = frame.translation();
      tree.joints.push_back(t);
      children.push_back({urdf->getLink(j->child_link_name), static_cast<int>(tree.joints.size()) - 1, frame});
    }
    // Reversed, so that a link's children are walked in the order urdfdom lists them.
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return tree;
}

KinematicTree load_kinematic_tree(const std::filesystem::path& urdf) {
  return parse_kinematic_tree(config::read_input_file_or_throw<ModelError>(urdf, config::kMaxConfigBytes, "URDF"),
                              urdf.string());
}

std::vector<std::string> servo_joint_order(const KinematicTree& tree) {
  // Depth first, pre-order: a joint, then everything below it, then its next sibling.
  std::vector<std::string> order;
  std::vector<int> stack;
  if (!tree.links.empty()) {
    const std::vector<int> root = tree.child_joints(0);
    stack.assign(root.rbegin(), root.rend());
  }
  while (!stack.empty()) {
    const TreeJoint& j = tree.joints[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    if (j.movable) order.push_back(j.name);
    const std::vector<int> below = tree.child_joints(j.child_link);
    stack.insert(stack.end(), below.rbegin(), below.rend());
  }
  std::vector<std::string> sorted = order, quadratot = robot::quadratot_joint_names();
  std::sort(sorted.begin(), sorted.end());
  std::sort(quadratot.begin(), quadratot.end());
  return sorted == quadratot ? robot::quadratot_joint_names() : order;
}

}  // namespace taugait::sim
