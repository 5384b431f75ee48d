// MCAP schemas in rosbag2's "ros2msg" encoding for every type taugait records: the type's .msg
// text followed by a "MSG: pkg/Name" section per type it uses, as rosbag2 and Foxglove expect.
// taugait's own types come from ros/taugait_msgs/msg (compiled in); the ROS 2 mirrors' from ROS 2
// Humble's standard definitions (fields only).
#pragma once

#include <optional>
#include <string>

#include <taugait/recording/mcap.hpp>

namespace taugait::recording {

// "taugait::msg::dds_::JointState_" -> "taugait/msg/JointState" (any DDS type named the ROS 2
// way); nullopt for a name that is not.
std::optional<std::string> ros_type_name(const std::string& dds_type_name);

// The schema of a DDS type, or nullopt when taugait has no definition for it.
std::optional<McapSchema> ros2msg_schema(const std::string& dds_type_name);

// Why a recorded schema is of a retired layout that nothing converts and today's participants
// would misread, or nullopt. Today: taugait/msg/EvaluationResult with `float64[5] leg_frequency`
// (before a score carried one phi_i per leg of any robot).
std::optional<std::string> retired_schema(const McapSchema& schema);

}  // namespace taugait::recording
