#include <taugait/view/replay_timeline.hpp>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <taugait/config/input_file.hpp>
#include <taugait/msg/topics.hpp>
#include <taugait/msg/type_support.hpp>
#include <taugait/recording/mcap.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/robot_dds/legacy_joint_messages.hpp>
#include <taugait/sim/signals_csv.hpp>
#include <taugait/view/view_json.hpp>

namespace taugait::view {

namespace {

bool is_mcap(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  return in && std::memcmp(magic, "\x89MCAP0\r\n", 8) == 0;
}

// A file named .mcap that lacks the magic is a damaged recording, not a CSV without columns.
bool named_mcap(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".mcap";
}

std::uint8_t source_index(ReplayTimeline& t, const std::string& name) {
  auto it = std::find(t.sources.begin(), t.sources.end(), name);
  if (it != t.sources.end()) return static_cast<std::uint8_t>(it - t.sources.begin());
  if (t.sources.size() == 255) return 254;  // more writers than anyone plays back: the last slot
  t.sources.push_back(name);
  return static_cast<std::uint8_t>(t.sources.size() - 1);
}

ReplayTimeline from_signals(const sim::TrialSignals& s, std::string label, bool has_command, bool has_base,
                            bool has_orientation) {
  if (s.time.empty()) throw std::invalid_argument(label + " has no rows");
  ReplayTimeline t;
  t.file = std::move(label);
  const double t0 = s.time.front();
  for (double v : s.time) t.time.push_back(v - t0);
  t.position = s.position;
  if (has_command) t.command = s.command;
  t.base_position = s.base_position;
  t.base_orientation = s.base_orientation;
  t.base_orientation.resize(t.time.size(), {0, 0, 0, 1});
  t.has_base = has_base;
  t.has_orientation = has_orientation;
  t.sources = {"sim"};  // a lock-step simulated trial
  t.source.assign(t.time.size(), 0);
  return t;
}

ReplayTimeline from_csv(const std::filesystem::path& file, const std::vector<std::string>& joint_names) {
  const sim::SignalsFile f = sim::read_signals_csv(file, joint_names);
  ReplayTimeline t = from_signals(f.signals, file.string(), f.has_command, f.has_base, f.has_orientation);
  t.joint_names = joint_names;
  return t;
}

template <class T>
bool decode(const recording::McapMessage& m, T& out) {
  typename msg::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
  std::memcpy(payload.data, m.data.data(), m.data.size());
  payload.length = static_cast<std::uint32_t>(m.data.size());
  return type.deserialize(&payload, &out);
}

ReplayTimeline from_mcap(const std::filesystem::path& file, const std::vector<std::string>& joint_names) {
  recording::McapContents contents;
  try {
    contents = recording::read_mcap(file);
  } catch (const recording::McapError& e) {
    throw std::invalid_argument(std::string(e.what()) + " (taugait record --recover saves the readable part)");
  }
  robot_dds::upgrade_nine_array_recording(contents);  // a recording of the nine-array joint messages
  std::optional<std::uint16_t> state_ch, odom_ch, command_ch;
  for (const auto& [id, ch] : contents.channels) {
    if (ch.topic == msg::kJointStateTopic) state_ch = id;
    if (ch.topic == msg::kOdometryTopic) odom_ch = id;
    if (ch.topic == msg::kJointCommandTopic) command_ch = id;
  }
  if (!state_ch)
    throw std::invalid_argument(file.string() + " has no " + std::string(msg::kJointStateTopic) +
                                " channel: nothing to pose the robot from");
  std::vector<const recording::McapMessage*> messages;
  for (const auto& m : contents.messages) messages.push_back(&m);
  std::stable_sort(messages.begin(), messages.end(),
                   [](const auto* a, const auto* b) { return a->log_time < b->log_time; });

  ReplayTimeline t;
  t.file = file.string();
  t.joint_names = joint_names;
  const std::size_t joints = joint_names.size();
  std::optional<msg::Odometry> odom;
  std::optional<robot::JointArray> command;
  std::optional<std::uint64_t> t0;
  for (const auto* m : messages) {
    if (m->channel_id == odom_ch) {
      msg::Odometry o;
      if (decode(*m, o))
        odom = o, t.has_base = t.has_orientation = true;
      else
        ++t.undecodable;
    } else if (m->channel_id == command_ch) {
      msg::JointCommand c;
      if (decode(*m, c) && robot_dds::joint_count_problem("position", c.position().size(), joints).empty()) {
        command.emplace(c.position().begin(), c.position().end());  // as sent, NaN included
      } else
        ++t.undecodable;
    } else if (m->channel_id == state_ch) {
      msg::JointState s;
      std::optional<robot::RobotState> state;
      if (!decode(*m, s) || !(state = robot_dds::check_joint_state(s, joints).state)) {
        ++t.undecodable;  // another robot's joint count counts here too
        continue;
      }
      if (!t0) t0 = m->log_time;
      t.time.push_back(static_cast<double>(m->log_time - *t0) * 1e-9);
      t.position.push_back(state->position);
      if (command_ch) {
        if (!t.command) t.command.emplace();
        t.command->push_back(command.value_or(robot::JointArray(joints)));
      }
      t.base_position.push_back(odom ? odom->position() : std::array<double, 3>{});
      t.base_orientation.push_back(odom ? odom->orientation() : std::array<double, 4>{0, 0, 0, 1});
      t.source.push_back(source_index(t, s.source().to_string()));
    }
  }
  if (t.time.empty())
    throw std::invalid_argument(file.string() + ": its " + std::string(msg::kJointStateTopic) +
                                " channel has no message that decodes as taugait/msg/JointState");
  return t;
}

template <class Row>
nlohmann::json rows(const std::vector<Row>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : values) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : row) r.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

ReplayTimeline load_replay(const std::filesystem::path& file, const std::vector<std::string>& joint_names) {
  if (const std::string problem = config::regular_file_problem(file, "the replay"); !problem.empty())
    throw std::invalid_argument("cannot replay: " + problem);
  if (is_mcap(file)) return from_mcap(file, joint_names);
  if (named_mcap(file))
    throw std::invalid_argument(file.string() +
                                " is not an MCAP recording (no MCAP magic at its start: damaged or not MCAP)");
  return from_csv(file, joint_names);
}

ReplayTimeline timeline_of_trial(const sim::TrialSignals& signals, const std::string& label,
                                 const std::vector<std::string>& joint_names) {
  ReplayTimeline t = from_signals(signals, label, true, true, true);
  t.joint_names = joint_names;
  return t;
}

std::string replay_json(const ReplayTimeline& t) {
  nlohmann::json doc = {{"file", t.file},
                        {"time", t.time},
                        {"position", rows(t.position)},
                        {"command", t.command ? rows(*t.command) : nlohmann::json(nullptr)},
                        {"base_position", t.has_base ? rows(t.base_position) : nlohmann::json(nullptr)},
                        {"base_orientation", t.has_orientation ? rows(t.base_orientation) : nlohmann::json(nullptr)},
                        {"sources", t.sources},
                        {"source", t.source}};
  return dump_strict(doc);
}

}  // namespace taugait::view
