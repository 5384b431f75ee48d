#include <taugait/sim/robot_model.hpp>

#include <Eigen/Eigenvalues>

#include <urdf_parser/urdf_parser.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <taugait/config/input_file.hpp>
#include <taugait/sim/kinematic_tree.hpp>

#include "urdf_pose.hpp"

namespace taugait::sim {

namespace {

constexpr double kServoHalfRange = 2.6180;  // rad: 150 degrees, half of the AX-12A's 300

}  // namespace

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> names;
  names.reserve(joints.size());
  for (const auto& j : joints) names.push_back(j.name);
  return names;
}

double RobotModel::total_mass() const {
  double m = 0;
  for (const auto& l : links) m += l.mass;
  return m;
}

double RobotModel::lowest_point() const {
  double lowest = 1e9;
  for (const auto& l : links) {
    for (const auto& s : l.shapes) {
      const Eigen::Isometry3d t = l.zero_pose * s.origin;
      if (s.kind == ShapeSpec::Kind::sphere) {
        lowest = std::min(lowest, t.translation().z() - s.radius);
        continue;
      }
      const Eigen::Vector3d half = s.kind == ShapeSpec::Kind::box ? Eigen::Vector3d(s.size / 2)
                                                                  : Eigen::Vector3d(s.radius, s.radius, s.length / 2);
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(),
                                     (c & 4 ? 1 : -1) * half.z());
        lowest = std::min(lowest, (t * corner).z());
      }
    }
  }
  return lowest;
}

namespace {

// The link's mass and inertia; a physical inertia tensor is positive definite (and its moments
// obey the triangle inequality), anything else makes the dynamics meaningless (NaN trials).
void read_inertia(const urdf::Link& link, LinkSpec& l, const std::string& origin) {
  if (!link.inertial || !(link.inertial->mass > 0) || !std::isfinite(link.inertial->mass))
    throw ModelError(origin + ": link '" + l.name + "' has no positive mass");
  const auto& in = *link.inertial;
  l.mass = in.mass;
  l.inertial = to_isometry(in.origin);
  l.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertia).eigenvalues();
  if (!l.inertia.allFinite() || !(m.minCoeff() > 0) || m[2] > m[0] + m[1] + 1e-12 * m[2]) {
    throw ModelError(origin + ": link '" + l.name + "' has an inertia that is not a physical one (principal moments " +
                     std::to_string(m[0]) + ", " + std::to_string(m[1]) + ", " + std::to_string(m[2]) + ")");
  }
}

// The link's collision shapes: boxes, spheres and cylinders of positive size.
void read_shapes(const urdf::Link& link, LinkSpec& l, const std::string& origin) {
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    ShapeSpec s;
    s.origin = to_isometry(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        s.kind = ShapeSpec::Kind::box;
        s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE:
        s.kind = ShapeSpec::Kind::sphere;
        s.radius = static_cast<const urdf::Sphere&>(*c->geometry).radius;
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        s.kind = ShapeSpec::Kind::cylinder;
        s.radius = cy.radius;
        s.length = cy.length;
        break;
      }
      default:
        throw ModelError(origin + ": link '" + l.name + "': only box, sphere and cylinder collisions are supported");
    }
    const bool sized = s.kind == ShapeSpec::Kind::box ? (s.size.array() > 0).all() && s.size.allFinite()
                       : s.kind == ShapeSpec::Kind::sphere
                           ? s.radius > 0 && std::isfinite(s.radius)
                           : s.radius > 0 && s.length > 0 && std::isfinite(s.radius) && std::isfinite(s.length);
    if (!sized) throw ModelError(origin + ": link '" + l.name + "' has a collision shape of zero or negative size");
    l.shapes.push_back(s);
  }
}

// A servo joint: revolute, with an axis and limits the AX-12A can reach.
void read_servo_joint(const urdf::Joint& j, JointSpec& js, const std::string& origin) {
  if (j.type != urdf::Joint::REVOLUTE) throw ModelError(origin + ": joint '" + j.name + "' must be revolute");
  if (!j.limits) throw ModelError(origin + ": joint '" + j.name + "' has no <limit>");
  js.name = j.name;
  js.origin = to_isometry(j.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!axis.allFinite() || !(axis.norm() > 1e-9)) {
    throw ModelError(origin + ": joint '" + j.name + "' has no axis (a zero or non-finite vector)");
  }
  js.axis = axis.normalized();
  js.lower = j.limits->lower;
  js.upper = j.limits->upper;
  js.effort = j.limits->effort;
  js.velocity = j.limits->velocity;
  if (!(js.lower < js.upper)) throw ModelError(origin + ": joint '" + j.name + "' has lower >= upper limit");
  // An AX-12A turns through 300 degrees: limits beyond +-150 degrees cannot be servo joints.
  if (js.lower < -kServoHalfRange || js.upper > kServoHalfRange) {
    throw ModelError(origin + ": joint '" + j.name + "' has limits beyond the servo's +-2.618 rad (+-150 deg)");
  }
}

}  // namespace

std::vector<std::string> servo_joint_order(const std::string& xml, const std::string& origin) {
  return servo_joint_order(parse_kinematic_tree(xml, origin));
}

RobotModel parse_robot_model(const std::string& xml, const std::string& origin,
                             const std::vector<std::string>& servo_joints_in) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf) throw ModelError(origin + ": not a valid URDF (urdfdom could not parse it)");
  const std::vector<std::string> servo_joints =
      servo_joints_in.empty() ? servo_joint_order(xml, origin) : servo_joints_in;
  if (servo_joints.empty() || servo_joints.size() > robot::kMaxJoints)
    throw ModelError(
        fmt::format("{}: {} servo joints; a robot has 1 to {}", origin, servo_joints.size(), robot::kMaxJoints));
  RobotModel model;
  model.name = urdf->getName();
  model.joints.resize(servo_joints.size());
  std::map<std::string, int> joint_slot;
  for (std::size_t i = 0; i < servo_joints.size(); ++i)
    if (!joint_slot.emplace(servo_joints[i], static_cast<int>(i)).second)
      throw ModelError(origin + ": servo joint '" + servo_joints[i] + "' is named twice");
  std::vector<bool> seen(servo_joints.size());

  // Depth-first from the root: parents get lower indices than their children (btMultiBody needs it).
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent;
    urdf::JointConstSharedPtr joint;
  };
  std::vector<Item> stack{{urdf->getRoot(), -1, nullptr}};
  while (!stack.empty()) {
    Item item = stack.back();
    stack.pop_back();
    LinkSpec l;
    l.name = item.link->name;
    l.parent = item.parent;
    read_inertia(*item.link, l, origin);
    read_shapes(*item.link, l, origin);
    const int index = static_cast<int>(model.links.size());
    if (item.joint) {
      const auto& j = *item.joint;
      auto slot = joint_slot.find(j.name);
      if (slot == joint_slot.end())
        throw ModelError(
            fmt::format("{}: joint '{}' is not one of the {} servo joints", origin, j.name, servo_joints.size()));
      JointSpec& js = model.joints[slot->second];
      read_servo_joint(j, js, origin);
      seen[slot->second] = true;
      js.parent_link = item.parent;
      js.child_link = index;
      l.joint = slot->second;
      l.zero_pose = model.links[item.parent].zero_pose * js.origin;
    }
    model.links.push_back(l);
    // Children in reverse so they pop in the order urdfdom lists them.
    for (auto it = item.link->child_joints.rbegin(); it != item.link->child_joints.rend(); ++it) {
      const urdf::LinkConstSharedPtr child = urdf->getLink((*it)->child_link_name);
      stack.push_back({child, index, *it});
    }
  }
  for (std::size_t i = 0; i < servo_joints.size(); ++i) {
    if (!seen[i]) throw ModelError(origin + ": servo joint '" + servo_joints[i] + "' is missing");
  }
  return model;
}

RobotModel load_robot_model(const std::filesystem::path& urdf, const std::vector<std::string>& servo_joints) {
  return parse_robot_model(config::read_input_file_or_throw<ModelError>(urdf, config::kMaxConfigBytes, "URDF"),
                           urdf.string(), servo_joints);
}

}  // namespace taugait::sim
