// taugait messages as the page's JSON: the one place where they are converted. Strict JSON:
// a NaN or infinite value becomes null (JavaScript's JSON.parse refuses NaN).
#pragma once

#include <nlohmann/json.hpp>

#include <taugait/msg/joint.h>
#include <taugait/msg/odometry.h>
#include <taugait/msg/run.h>

namespace taugait::view {

// stamp: seconds since the epoch, as a double (the page plots differences).
nlohmann::json to_json(const msg::JointState& s);
nlohmann::json to_json(const msg::Odometry& o);
nlohmann::json to_json(const msg::JointCommand& c);
// One generation's point of the fitness plot.
nlohmann::json to_json(const msg::RunProgress& p);
// The champion's fitness parts (not its genome).
nlohmann::json to_json(const msg::Champion& c);

// The page's /api/config: "live" or "replay", the files it shows, the joint names in servo order.
std::string page_config(bool replay, const std::string& replay_file, const std::string& urdf_file, double max_rate_hz,
                        const std::vector<std::string>& joint_names);

// One line (no newline inside), non-finite numbers as null.
std::string dump_strict(const nlohmann::json& value);

}  // namespace taugait::view
