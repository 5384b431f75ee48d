#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <taugait/bridge/bridge_node.hpp>
#include <taugait/config/config_set.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include <taugait/config/output_file.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/hardware/adapter_latency.hpp>
#include <taugait/hardware/bus_supervisor.hpp>
#include <taugait/robot/periodic_clock.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/robot_dds/robot_description.hpp>
#include <taugait/robot_dds/ros_mirror.hpp>

namespace taugait::bridge {

namespace hw = hardware;
using Clock = std::chrono::steady_clock;

namespace {

bool stopping() {
  auto* s = dds::Shutdown::instance();
  return s && s->requested();
}

void log(const std::vector<hw::BusSupervisor::Event>& events) {
  for (const auto& e : events) {
    if (e.warning)
      spdlog::warn("{}", e.text);
    else
      spdlog::info("{}", e.text);
  }
}

struct Hardware {  // port, bus, robot and supervisor, rebuilt when the port comes back
  std::unique_ptr<hw::SerialPort> port;
  std::unique_ptr<hw::Ax12Bus> ax_bus;  // one of the two, as the config's servos speak
  std::unique_ptr<hw::Protocol2Bus> x_bus;
  std::unique_ptr<hw::ServoRobot> robot;
  std::unique_ptr<hw::BusSupervisor> supervisor;
  // Reopen attempts: the first failure is logged, then one line per 10 s, and the return.
  int failures = 0;
  Clock::time_point last_note{};
  std::atomic<bool> refused{false};  // missing_servo: refuse, and a servo was missing: do not retry
  void close() {
    supervisor.reset();
    robot.reset();
    ax_bus.reset();
    x_bus.reset();
    port.reset();
  }
  bool open(const hw::HardwareConfig& c) {
    try {
      port = std::make_unique<hw::SerialPort>(c.port, c.baud);
      const hw::AdapterLatency latency = hw::tune_adapter_latency(c.port, port->fd(), c.adapter_latency_ms);
      if (failures == 0) {
        spdlog::info(
            "{}: {}; {}", c.port,
            latency.sysfs_file.empty() ? std::string("no USB latency timer")
                                       : fmt::format("latency timer {} ms{}", latency.now_ms ? *latency.now_ms : -1,
                                                     latency.found_ms != latency.now_ms
                                                         ? fmt::format(" (was {} ms)", latency.found_ms.value_or(-1))
                                                         : ""),
            latency.low_latency ? "low-latency mode on" : "no low-latency mode: " + latency.low_latency_problem);
        if (!latency.advice.empty()) spdlog::warn("{}", latency.advice);
      }
      // What the bus really adds, whatever sysfs says: plan with the larger of the two.
      std::vector<std::uint8_t> ids;
      for (const auto& j : c.joints) ids.push_back(j.id);
      const std::optional<double> measured = hw::measure_reply_latency(*port, c.baud, ids, c.protocol());
      if (!measured) throw hw::SerialError("no servo answers on " + c.port);
      hw::BusTiming timing;
      timing.baud = c.baud;
      timing.adapter_latency_ms =
          c.adapter_latency_ms ? *c.adapter_latency_ms : std::max(latency.planned_ms, *measured);
      if (failures == 0)
        spdlog::info("reply latency measured {:.2f} ms; planning with {:.2f} ms", *measured, timing.adapter_latency_ms);
      timing.margin_ms = c.read_margin_ms;
      // Until start-up has set Return Delay Time to 0, a servo may wait its factory 500 us.
      timing.return_delay_us = 500;
      if (c.protocol() == robot::DxlProtocol::v1) {
        ax_bus = std::make_unique<hw::Ax12Bus>(*port, timing);
        robot = std::make_unique<hw::ServoRobot>(*ax_bus, c);
      } else {
        x_bus = std::make_unique<hw::Protocol2Bus>(*port, timing);
        robot = std::make_unique<hw::ServoRobot>(*x_bus, c);
      }
      // Not one answer, three times over: whatever is on the port is not a robot we can drive
      // (or it has hung). One silent attempt may be a busy host.
      hw::StartReport report = robot->start();
      for (int attempt = 1; attempt < 3 && report.missing.size() == c.joint_count(); ++attempt) report = robot->start();
      if (report.missing.size() == c.joint_count()) throw hw::SerialError("no servo answers on " + c.port);
      timing.return_delay_us = 0;
      robot->bus().set_timing(timing);
      for (const auto& n : report.notes) spdlog::info("{}", n);
      for (auto j : report.missing)
        spdlog::warn("{}: position unknown after {:.1f} s: no goal and no torque{}", robot->name(j), c.startup_timeout,
                     c.missing_servo == hw::MissingServo::wait ? "; it is started when it answers" : "");
      if (!report.missing.empty() && c.missing_servo == hw::MissingServo::refuse) {
        refused = true;
        robot->torque_off();
        throw hw::SerialError(fmt::format("{} of {} servos did not answer and missing_servo is refuse",
                                          report.missing.size(), c.joint_count()));
      }
      spdlog::info("start-up: {} servos held where they are in {:.0f} ms, {} EEPROM bytes written",
                   c.joint_count() - report.missing.size(),
                   std::chrono::duration<double, std::milli>(report.took).count(), report.eeprom_bytes);
      supervisor = std::make_unique<hw::BusSupervisor>(*robot, Clock::now());
      if (failures) spdlog::info("serial port {} is back after {} failed attempt(s)", c.port, failures);
      failures = 0;
      return true;
    } catch (const hw::SerialError& e) {
      close();
      if (refused) {
        spdlog::error("{}", e.what());
        return false;
      }
      if (failures++ == 0 || Clock::now() - last_note > std::chrono::seconds(10)) {
        spdlog::warn("{}{}", e.what(), failures > 1 ? fmt::format(" ({} attempts so far)", failures) : "");
        last_note = Clock::now();
      }
      return false;
    }
  }
};

// What the 160 Hz DDS thread and the bus thread share: the newest valid command (and when it
// came) one way, the newest reading (or that the robot is unreachable) the other.
class BusMailbox {
 public:
  explicit BusMailbox(const robot::RobotState& first) : reading_(first), connected_(true) {
    commanded_.position = first.position;  // hold where the robot is until commanded
  }
  void command(const robot::JointTargets& targets) {
    std::lock_guard lock(mutex_);
    commanded_ = targets;
    commanded_at_ = Clock::now();
  }
  std::pair<robot::JointTargets, Clock::time_point> command() const {
    std::lock_guard lock(mutex_);
    return {commanded_, commanded_at_};
  }
  void reading(const robot::RobotState& s) {
    std::lock_guard lock(mutex_);
    reading_ = s;
    connected_ = true;
  }
  // No states while the robot is unreachable: the simulator then owns joint_state.
  void unreachable() {
    std::lock_guard lock(mutex_);
    connected_ = false;
  }
  std::optional<robot::RobotState> reading() const {
    std::lock_guard lock(mutex_);
    if (!connected_) return std::nullopt;
    return reading_;
  }
  robot::RobotState last_reading() const {
    std::lock_guard lock(mutex_);
    return reading_;
  }

 private:
  mutable std::mutex mutex_;
  robot::JointTargets commanded_;
  Clock::time_point commanded_at_ = Clock::now();
  robot::RobotState reading_;
  bool connected_;
};

// The bus thread: one supervised cycle per period at cycle_rate with the newest command; a lost
// port is reopened (every 200 ms) until `done` or a refusal.
void run_bus(Hardware& h, const hw::HardwareConfig& config, BusMailbox& mailbox, const std::atomic<bool>& done) {
  robot::PeriodicClock cycle_clock(config.cycle_rate, 1);  // a late cycle skips, never bursts on the bus
  while (!done) {
    const auto [held, commanded_at] = mailbox.command();
    try {
      if (!h.supervisor && !h.open(config)) throw hw::SerialError("port still gone");
      const robot::RobotState fresh = h.supervisor->cycle(Clock::now(), held, commanded_at);
      log(h.supervisor->take_events());
      mailbox.reading(fresh);
    } catch (const hw::SerialError& e) {
      if (h.supervisor) {
        log(h.supervisor->take_events());
        spdlog::warn("serial port lost ({}); reconnecting", e.what());
      }
      h.close();
      mailbox.unreachable();
      if (h.refused) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      continue;
    }
    cycle_clock.sleep();
  }
}

// --urdf, or the URDF beside the hardware config: robots/<name>/robot.urdf beside
// robots/<name>/hardware.yaml, else its config dir's robot/quadratot.urdf.
std::filesystem::path bridge_urdf(const BridgeOptions& o) {
  if (!o.urdf.empty()) return o.urdf;
  const std::filesystem::path bus_config = o.config.empty() ? hw::default_hardware_config_path() : o.config;
  if (bus_config.filename() == config::robot_file::hardware) return bus_config.parent_path() / config::robot_file::urdf;
  return config::ConfigSet(bus_config.parent_path().parent_path(), std::string(config::kDefaultRobot)).robot_urdf();
}

// The robot's name from its URDF; a bridge without one still names the joints.
std::string robot_name_of(const std::filesystem::path& urdf) {
  try {
    return robot_dds::urdf_robot_name(urdf);
  } catch (const std::invalid_argument& e) {
    spdlog::warn("{}: rt/taugait/robot_description names no robot", e.what());
    return {};
  }
}

}  // namespace

int run_bridge(const dds::DdsOptions& dds_in, const BridgeOptions& o) {
  hw::HardwareConfig config =
      hw::load_hardware_config(o.config.empty() ? hw::default_hardware_config_path() : o.config);
  if (!o.port.empty()) config.port = o.port;
  // The readiness file's directory, before the servos are touched: a bad path is an error now,
  // not after the bridge has taken the robot.
  if (!o.ready_file.empty()) {
    const auto dir = std::filesystem::absolute(o.ready_file).parent_path();
    if (!std::filesystem::is_directory(dir))
      throw std::runtime_error("--ready-file '" + o.ready_file + "': no directory '" + dir.string() + "'");
  }
  Hardware h;
  // Where the robot is, read before any DDS entity exists: joint_state is offered only by a bridge
  // that has read its robot (and a port that vanishes right after start-up is met by the bus
  // thread's reconnect, not by an exception here).
  if (!h.open(config)) return 1;
  robot::RobotState state = h.robot->read();
  const dds::DdsOptions dds_options = dds::for_component(dds_in, "taugait bridge", "bridge");
  dds::Participant participant(dds_options);
  dds::Reader<msg::JointCommand> commands(participant, msg::kJointCommandTopic);
  dds::WriterOptions wo;
  wo.ownership_strength = o.ownership_strength;
  dds::Writer<msg::JointState> states(participant, msg::kJointStateTopic, wo);
  const std::filesystem::path urdf = bridge_urdf(o);
  std::unique_ptr<robot_dds::RosMirror> mirror;
  const std::vector<std::string> joint_names = config.joint_names();
  if (o.ros_mirror) {
    robot_dds::RosMirrorOptions mirror_options;
    mirror_options.urdf = urdf;
    mirror_options.joint_names = joint_names;
    mirror = std::make_unique<robot_dds::RosMirror>(participant, mirror_options);
  }
  const robot_dds::RobotDescriptionWriter description(
      participant, robot_dds::describe_robot(robot_name_of(urdf), joint_names, o.source));

  // The bus runs in its own thread at cycle_rate; this thread publishes the newest reading at
  // 160 Hz, so a slow bus cycle never delays joint_state past its deadline (which would hand the
  // topic back to the simulator).
  BusMailbox mailbox(state);
  std::uint32_t rejected = 0;
  std::atomic<bool> done{false};
  std::thread bus([&] { run_bus(h, config, mailbox, done); });
  spdlog::info("bridge up on {} ({} Hz bus cycles), ownership strength {}", config.port, config.cycle_rate,
               o.ownership_strength);
  // Removed however this function ends, so a stale file never says a dead bridge is up.
  struct ReadyFile {
    std::string path;
    ~ReadyFile() {
      std::error_code ignored;
      if (!path.empty()) std::filesystem::remove(path, ignored);
    }
  } ready;
  // Not thrown: the bus thread runs, and the robot must still be crouched and switched off.
  bool ready_failed = false;
  if (!o.ready_file.empty()) {
    const nlohmann::json j{{"port", config.port}, {"cycle_rate", config.cycle_rate}, {"pid", ::getpid()}};
    if (const std::string error = config::write_file_atomically(o.ready_file, j.dump() + "\n"); !error.empty()) {
      spdlog::error("{}: stopping (whoever waits for the readiness file would wait in vain)", error);
      ready_failed = true;
    } else {
      ready.path = o.ready_file;
    }
  }

  std::uint64_t seq = 0;
  robot::PeriodicClock clock(160.0);  // the state role's deadline is two of these periods
  while (!stopping() && !h.refused && !ready_failed) {
    msg::JointCommand cmd;
    while (commands.take(cmd)) {
      auto checked = robot_dds::check_command(cmd, config.joint_count());
      if (checked.targets)
        mailbox.command(*checked.targets);
      else if (rejected++ % 100 == 0)
        spdlog::warn("rejected joint command {}: {}", cmd.seq(), checked.problem);
    }
    if (const auto reading = mailbox.reading()) {
      const msg::JointState joints = robot_dds::to_joint_state(*reading, ++seq, rejected, o.source);
      states.write(joints);
      if (mirror) mirror->publish(*reading, joints.stamp_sec(), joints.stamp_nanosec());
    }
    clock.sleep();
  }
  done = true;
  bus.join();
  state = mailbox.last_reading();
  // Shutdown: crouch, then torque off (a servo without a brake drops the robot; crouch first).
  if (h.supervisor) {
    try {
      h.supervisor->crouch_and_stop(state.position, &hw::ServoRobot::real_sleep);
      spdlog::info("crouched, torque off");
    } catch (const hw::SerialError& e) {
      spdlog::warn("could not crouch: {}", e.what());
    }
  } else {
    spdlog::warn("the robot is unreachable: it was neither crouched nor switched off by the bridge");
  }
  spdlog::info("bridge down after {} states ({} commands rejected)", seq, rejected);
  return h.refused || ready_failed ? 1 : 0;
}

}  // namespace taugait::bridge
