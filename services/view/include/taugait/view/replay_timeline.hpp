// What `taugait view --replay` plays: a trial as rows of joint positions and base pose, read from
// a `taugait run --csv` file or from an MCAP recording (`taugait record`, `bridge --record`).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <taugait/robot/robot.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::view {

struct ReplayTimeline {
  std::string file;                                       // as given
  std::vector<std::string> joint_names;                   // servo order
  std::vector<double> time;                               // s since the first row, non-decreasing
  std::vector<robot::JointArray> position;                // measured, rad, servo order
  std::optional<std::vector<robot::JointArray>> command;  // commanded, when the file has it
  std::vector<std::array<double, 3>> base_position;       // root link in the world, m ({0,0,0} unknown)
  std::vector<std::array<double, 4>> base_orientation;    // x, y, z, w ({0,0,0,1} unknown)
  bool has_base = false, has_orientation = false;
  std::vector<std::string> sources;  // who published the joint states, in order of appearance
  std::vector<std::uint8_t> source;  // per row: index into sources
  std::size_t undecodable = 0;       // recorded messages of those topics that did not decode
};

// A CSV by its header, an MCAP file by its magic. MCAP: one row per rt/taugait/joint_state
// message (time = its reception time), posed by the newest odometry and command received up to
// it. Throws std::invalid_argument naming the file and what is wrong (no rows, no joint states,
// a bad cell, a broken recording).
// `joint_names`: the robot's, in servo order (a joint state of another count is undecodable).
ReplayTimeline load_replay(const std::filesystem::path& file, const std::vector<std::string>& joint_names);

// A trial recorded in this process (sim::TrialResult::signals), named `label`.
ReplayTimeline timeline_of_trial(const sim::TrialSignals& signals, const std::string& label,
                                 const std::vector<std::string>& joint_names);

// The page's /api/replay document (strict JSON: a non-finite number is null).
std::string replay_json(const ReplayTimeline& timeline);

}  // namespace taugait::view
