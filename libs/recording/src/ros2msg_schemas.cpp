#include <taugait/recording/ros2msg_schemas.hpp>

#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "taugait_msg_definitions.hpp"  // generated: kTaugaitMsgDefinitions

namespace taugait::recording {

namespace {

// ROS 2 Humble's definitions of the mirrors' types, fields only (constants and comments left out).
const std::map<std::string, std::string>& standard_definitions() {
  static const std::map<std::string, std::string> defs = {
      {"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
      {"std_msgs/String", "string data\n"},
      {"sensor_msgs/JointState",
       "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"},
      {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
      {"geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"},
      {"geometry_msgs/TransformStamped", "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"},
      {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
  };
  return defs;
}

// pkg/Name of every message type a definition's fields use (primitive types are not messages).
std::vector<std::string> used_types(const std::string& package, const std::string& body,
                                    const std::map<std::string, std::string>& known) {
  std::vector<std::string> out;
  std::istringstream in(body);
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type;
    if (!(words >> type)) continue;
    type = type.substr(0, type.find('['));
    if (type.find('=') != std::string::npos) continue;
    const std::string qualified = type.find('/') == std::string::npos ? package + "/" + type : type;
    if (known.count(qualified)) out.push_back(qualified);
  }
  return out;
}

}  // namespace

std::optional<std::string> ros_type_name(const std::string& dds) {
  static const std::regex ros2(R"(^([A-Za-z0-9_]+)::(msg|srv|action)::dds_::([A-Za-z0-9_]+)_$)");
  std::smatch m;
  if (!std::regex_match(dds, m, ros2)) return std::nullopt;
  return m[1].str() + "/" + m[2].str() + "/" + m[3].str();
}

std::optional<McapSchema> ros2msg_schema(const std::string& dds) {
  const auto ros = ros_type_name(dds);
  if (!ros) return std::nullopt;
  const auto first = ros->find('/'), last = ros->rfind('/');
  const std::string package = ros->substr(0, first), short_name = package + "/" + ros->substr(last + 1);
  std::map<std::string, std::string> known = standard_definitions();
  for (const auto& [name, text] : kTaugaitMsgDefinitions) known["taugait/" + std::string(name)] = text;
  const auto root = known.find(short_name);
  if (root == known.end()) return std::nullopt;
  McapSchema s{*ros, "ros2msg", root->second};
  std::vector<std::string> pending = used_types(package, root->second, known);
  std::vector<std::string> seen;
  while (!pending.empty()) {
    const std::string dep = pending.front();
    pending.erase(pending.begin());
    if (std::find(seen.begin(), seen.end(), dep) != seen.end()) continue;
    seen.push_back(dep);
    s.data += "\n" + std::string(80, '=') + "\nMSG: " + dep + "\n" + known.at(dep);
    const auto more = used_types(dep.substr(0, dep.find('/')), known.at(dep), known);
    pending.insert(pending.end(), more.begin(), more.end());
  }
  return s;
}

std::optional<std::string> retired_schema(const McapSchema& schema) {
  if (schema.name == "taugait/msg/EvaluationResult" &&
      schema.data.find("float64[5] leg_frequency") != std::string::npos)
    return "an EvaluationResult of the five-leg form (float64[5] leg_frequency), which today's participants "
           "cannot read and nothing converts; the run's generations.csv and champion files hold its scores";
  return std::nullopt;
}

}  // namespace taugait::recording
