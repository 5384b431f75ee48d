#include <taugait/robot_dds/ros_mirror.hpp>

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <taugait/config/input_file.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/msg/topics.hpp>

namespace taugait::robot_dds {

namespace {

std_msgs::msg::Header header(const std::string& frame, std::int32_t sec, std::uint32_t nanosec) {
  std_msgs::msg::Header h;
  h.stamp().sec(sec);
  h.stamp().nanosec(nanosec);
  h.frame_id(frame);
  return h;
}

std::string read_text(const std::filesystem::path& path) {
  return config::read_input_file_or_throw<std::invalid_argument>(path, config::kMaxConfigBytes,
                                                                 "the URDF for rt/robot_description");
}

}  // namespace

sensor_msgs::msg::JointStateMessage to_ros_joint_state(const robot::RobotState& state,
                                                       const std::vector<std::string>& joint_names, std::int32_t sec,
                                                       std::uint32_t nanosec) {
  sensor_msgs::msg::JointStateMessage m;
  m.header(header("", sec, nanosec));  // joint states name their joints, not a frame
  m.name() = joint_names;
  m.position().assign(state.position.begin(), state.position.end());
  m.velocity().assign(state.velocity.begin(), state.velocity.end());
  m.effort().assign(state.load.begin(), state.load.end());
  return m;
}

std::optional<tf2_msgs::msg::TFMessage> to_ros_tf(const robot::RobotState& state, const std::string& odom_frame,
                                                  const std::string& base_frame, std::int32_t sec,
                                                  std::uint32_t nanosec) {
  if (!state.base) return std::nullopt;
  geometry_msgs::msg::TransformStamped t;
  t.header(header(odom_frame, sec, nanosec));
  t.child_frame_id(base_frame);
  const auto& p = state.base->position;
  const auto& q = state.base->orientation;  // x, y, z, w as in ROS
  t.transform().translation().x(p[0]);
  t.transform().translation().y(p[1]);
  t.transform().translation().z(p[2]);
  t.transform().rotation().x(q[0]);
  t.transform().rotation().y(q[1]);
  t.transform().rotation().z(q[2]);
  t.transform().rotation().w(q[3]);
  tf2_msgs::msg::TFMessage m;
  m.transforms().push_back(std::move(t));
  return m;
}

std::string urdf_root_link(const std::string& urdf_xml, const std::string& origin) {
  const auto model = urdf::parseURDF(urdf_xml);
  if (!model || !model->getRoot()) throw std::invalid_argument(origin + " is not a URDF urdfdom can read");
  return model->getRoot()->name;
}

struct RosMirror::Impl {
  dds::Writer<sensor_msgs::msg::JointStateMessage> joint_states;
  dds::Writer<tf2_msgs::msg::TFMessage> tf;
  dds::Writer<std_msgs::msg::StringMessage> description;
  std::string odom_frame, base_frame;
  std::vector<std::string> joint_names;

  // QoS roles from the topic table: ros_stream, ros_stream, latched.
  Impl(dds::Participant& p, const RosMirrorOptions& o, const std::string& urdf)
      : joint_states(p, msg::kRosJointStatesTopic),
        tf(p, msg::kRosTfTopic),
        description(p, msg::kRosRobotDescriptionTopic),
        odom_frame(o.odom_frame),
        base_frame(urdf_root_link(urdf, o.urdf.string())),
        joint_names(o.joint_names) {}
};

RosMirror::RosMirror(dds::Participant& participant, const RosMirrorOptions& options) {
  const std::string urdf = read_text(options.urdf);
  impl_ = std::make_unique<Impl>(participant, options, urdf);
  std_msgs::msg::StringMessage d;
  d.data(urdf);
  impl_->description.write(d);
}

RosMirror::~RosMirror() = default;

void RosMirror::publish(const robot::RobotState& state, std::int32_t sec, std::uint32_t nanosec) {
  impl_->joint_states.write(to_ros_joint_state(state, impl_->joint_names, sec, nanosec));
  if (auto tf = to_ros_tf(state, impl_->odom_frame, impl_->base_frame, sec, nanosec)) impl_->tf.write(*tf);
}

}  // namespace taugait::robot_dds
