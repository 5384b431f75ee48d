#include <taugait/robot_dds/robot_description.hpp>

#include <urdf_parser/urdf_parser.h>

#include <fmt/format.h>

#include <stdexcept>

#include <taugait/config/input_file.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/msg/topics.hpp>
#include <taugait/msg/type_support.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::robot_dds {

msg::RobotDescription describe_robot(const std::string& robot, const std::vector<std::string>& joint_names,
                                     const std::string& source) {
  msg::RobotDescription d;
  d.robot(robot);
  for (const auto& name : joint_names) d.joint_names().push_back(name);
  d.source(source);
  return d;
}

std::string robot_description_problem(const msg::RobotDescription& d, const std::vector<std::string>& joint_names) {
  const auto& names = d.joint_names();
  const std::string who = fmt::format("'{}' from '{}'", d.robot().to_string(), d.source().to_string());
  if (names.size() != joint_names.size())
    return fmt::format("{} has {} joints; this robot has {}", who, names.size(), joint_names.size());
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j].to_string() != joint_names[j])
      return fmt::format("joint {} is '{}' in {}; here it is '{}'", j, names[j].to_string(), who, joint_names[j]);
  return {};
}

std::string urdf_robot_name(const std::filesystem::path& path) {
  const std::string xml =
      config::read_input_file_or_throw<std::invalid_argument>(path, config::kMaxConfigBytes, "the robot's URDF");
  const auto model = urdf::parseURDF(xml);
  if (!model) throw std::invalid_argument(path.string() + " is not a URDF urdfdom can read");
  return model->getName();
}

struct RobotDescriptionWriter::Impl {
  dds::Writer<msg::RobotDescription> writer;  // QoS role from the topic table: latched
  explicit Impl(dds::Participant& p) : writer(p, msg::kRobotDescriptionTopic) {}
};

RobotDescriptionWriter::RobotDescriptionWriter(dds::Participant& participant, const msg::RobotDescription& d)
    : impl_(std::make_unique<Impl>(participant)) {
  impl_->writer.write(d);
}

RobotDescriptionWriter::~RobotDescriptionWriter() = default;

}  // namespace taugait::robot_dds
