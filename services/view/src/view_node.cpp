#include <taugait/view/view_node.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <functional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <taugait/config/config_set.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/msg/topics.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/sim/robot_model.hpp>
#include <taugait/view/replay_timeline.hpp>
#include <taugait/view/view_json.hpp>
#include <taugait/view/view_model.hpp>
#include <taugait/view/view_server.hpp>

namespace taugait::view {

namespace {

// Calls `poll` every `period` until SIGINT/SIGTERM or the --duration deadline.
void serve(const ViewOptions& o, std::chrono::milliseconds period, const std::function<void()>& poll) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                               std::chrono::duration<double>(o.duration_s));
  auto* shutdown = dds::Shutdown::instance();
  period = std::max(period, std::chrono::milliseconds(1));
  while (!(o.duration_s > 0 && std::chrono::steady_clock::now() >= deadline)) {
    poll();
    if (shutdown ? shutdown->wait_for(period) : (std::this_thread::sleep_for(period), false)) break;
  }
}

}  // namespace

std::string read_urdf(const std::string& path) {
  std::string text =
      config::read_input_file_or_throw<std::invalid_argument>(path, config::kMaxConfigBytes, "the view's URDF");
  if (text.find("<robot") == std::string::npos)
    throw std::invalid_argument(path + " is not a URDF (no <robot> element)");
  return text;
}

bool loopback_address(const std::string& address) {
  return address == "localhost" || address == "::1" || address == "[::1]" || address.rfind("127.", 0) == 0;
}

int run_view(const dds::DdsOptions& dds_options, const ViewOptions& o, std::ostream& out) {
  if (!loopback_address(o.bind)) {
    if (!o.allow_remote)
      throw std::invalid_argument("--bind " + o.bind +
                                  " is not a loopback address: the page has no access control, so anyone who "
                                  "reaches it reads the robot's telemetry; add --allow-remote to mean it");
    spdlog::warn("view: listening on {}, not loopback: anyone who reaches {}:{} reads the robot's telemetry", o.bind,
                 o.bind, o.port);
  }
  const std::string urdf_path = o.urdf.empty() ? config::ConfigSet().robot_urdf().string() : o.urdf;
  PageData page;
  page.urdf = read_urdf(urdf_path);
  const std::vector<std::string> joint_names = sim::servo_joint_order(page.urdf, urdf_path);
  page.config_json = page_config(!o.replay.empty(), o.replay, urdf_path, o.max_rate_hz, joint_names);
  ServerOptions server_options;
  server_options.bind = o.bind;
  server_options.port = o.port;
  server_options.max_rate_hz = o.max_rate_hz;
  server_options.keepalive_ms = 1000;
  for (const auto& h : o.allowed_hosts) {
    std::string name = h;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    server_options.allowed_hosts.push_back(name);
  }
  ViewModel model;

  if (!o.replay.empty()) {
    const ReplayTimeline timeline = load_replay(o.replay, joint_names);
    if (timeline.undecodable > 0)
      spdlog::warn("view: {} recorded messages of {} did not decode and are left out", timeline.undecodable, o.replay);
    page.replay_json = replay_json(timeline);
    ViewServer server(model, std::move(page), server_options);
    out << "view: " << server.url() << " (replay of " << o.replay << ": " << timeline.time.size() << " rows, "
        << (timeline.time.empty() ? 0.0 : timeline.time.back()) << " s)" << std::endl;
    serve(o, std::chrono::milliseconds(100), [] {});
    return 0;
  }

  dds::Participant participant(dds_options);
  dds::Reader<msg::JointState> states(participant, msg::kJointStateTopic);
  dds::Reader<msg::Odometry> odometry(participant, msg::kOdometryTopic);
  dds::Reader<msg::JointCommand> commands(participant, msg::kJointCommandTopic);
  dds::Reader<msg::RunProgress> progress(participant, msg::kRunProgressTopic);
  dds::Reader<msg::Champion> champions(participant, msg::kChampionTopic);
  // Polled, not woken per sample: a page wants the newest state at most max_rate times a second,
  // so waking for each of 480 samples a second would only cost CPU (the readers keep the newest).
  // A joint message of another robot's joint count is not shown (the page draws this robot); the
  // first one is logged.
  std::uint64_t refused = 0;
  auto fits = [&refused, joints = joint_names.size()](const auto& s, const char* topic) {
    const std::string problem = robot_dds::joint_count_problem("position", s.position().size(), joints);
    if (problem.empty()) return true;
    if (refused++ == 0) spdlog::error("view: {} from '{}' not shown: {}", topic, s.source().to_string(), problem);
    return false;
  };
  auto drain = [&] {
    for (msg::JointState s; states.take(s);)
      if (fits(s, "joint_state")) model.set_joint_state(s);
    for (msg::Odometry s; odometry.take(s);) model.set_odometry(s);
    for (msg::JointCommand s; commands.take(s);)
      if (fits(s, "joint_command")) model.set_command(s);
    for (msg::RunProgress s; progress.take(s);) model.add_progress(s);
    for (msg::Champion s; champions.take(s);) model.set_champion(s);
  };
  const auto poll =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(0.5 / o.max_rate_hz));
  ViewServer server(model, std::move(page), server_options);
  out << "view: " << server.url() << " (live, domain " << dds_options.domain << ")" << std::endl;
  serve(o, poll, drain);
  const auto& c = server.counters();
  spdlog::info("view: {} requests ({} refused), {} streams, {} events sent, {} state updates", c.requests.load(),
               c.refused.load(), c.streams_opened.load(), c.events_sent.load(), model.state_updates());
  return 0;
}

}  // namespace taugait::view
