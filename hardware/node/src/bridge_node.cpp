#include <taugait/bridge/bridge_node.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <memory>
#include <mutex>
#include <thread>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/hardware/ax12_robot.hpp>
#include <taugait/robot/periodic_clock.hpp>
#include <taugait/robot_dds/conversions.hpp>

namespace taugait::bridge {

namespace hw = hardware;
using Clock = std::chrono::steady_clock;

namespace {

bool stopping() {
  auto* s = dds::Shutdown::instance();
  return s && s->requested();
}

struct Hardware {  // port, bus and robot, rebuilt when the port comes back
  std::unique_ptr<hw::SerialPort> port;
  std::unique_ptr<hw::Ax12Bus> bus;
  std::unique_ptr<hw::Ax12Robot> robot;
  // Reopen attempts: the first failure is logged, then one line per 10 s, and the return.
  int failures = 0;
  Clock::time_point last_note{};
  void close() {
    robot.reset();
    bus.reset();
    port.reset();
  }
  bool open(const hw::HardwareConfig& c) {
    try {
      port = std::make_unique<hw::SerialPort>(c.port, c.baud);
      bus =
          std::make_unique<hw::Ax12Bus>(*port, std::chrono::microseconds(static_cast<long>(c.read_timeout_ms * 1000)));
      robot = std::make_unique<hw::Ax12Robot>(*bus, c);
      // Not one answer, three times over a few hundred ms: whatever is on the port is not a robot
      // we can drive (or it has hung). One silent attempt may be a busy host.
      auto silent = robot->configure();
      for (int attempt = 1; attempt < 3 && silent.size() == robot::kJointCount; ++attempt) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        silent = robot->configure();
      }
      if (silent.size() == robot::kJointCount) throw hw::SerialError("no servo answers on " + c.port);
      for (auto id : silent) spdlog::warn("servo {} does not answer; the others go on", id);
      if (failures) spdlog::info("serial port {} is back after {} failed attempt(s)", c.port, failures);
      failures = 0;
      return true;
    } catch (const hw::SerialError& e) {
      close();
      if (failures++ == 0 || Clock::now() - last_note > std::chrono::seconds(10)) {
        spdlog::warn("{}{}", e.what(), failures > 1 ? fmt::format(" ({} attempts so far)", failures) : "");
        last_note = Clock::now();
      }
      return false;
    }
  }
};

}  // namespace

int run_bridge(const dds::DdsOptions& dds_in, const BridgeOptions& o) {
  hw::HardwareConfig config = hw::load_hardware_config(
      o.config.empty() ? std::string(TAUGAIT_DEFAULT_CONFIG_DIR) + "/hardware/quadratot.yaml" : o.config);
  if (!o.port.empty()) config.port = o.port;
  Hardware h;
  if (!h.open(config)) return 1;
  // Where the robot is, read before any DDS entity exists: joint_state is offered only by a bridge
  // that has read its robot (and a port that vanishes right after start-up is met by the bus
  // thread's reconnect, not by an exception here).
  robot::RobotState state;
  try {
    state = h.robot->read();
  } catch (const hw::SerialError& e) {
    spdlog::error("cannot read the robot: {}", e.what());
    return 1;
  }
  const dds::DdsOptions dds_options = dds::for_component(dds_in, "taugait bridge", "bridge");
  dds::Participant participant(dds_options);
  dds::Reader<msg::JointCommand> commands(participant, msg::kJointCommandTopic);
  dds::WriterOptions wo;
  wo.ownership_strength = o.ownership_strength;
  dds::Writer<msg::JointState> states(participant, msg::kJointStateTopic, wo);

  // The bus runs in its own thread at cycle_rate; this thread publishes the newest reading at
  // 160 Hz, so a slow bus cycle never delays joint_state past its deadline (which would hand the
  // topic back to the simulator).
  std::mutex mutex;
  bool connected = true;
  std::atomic<std::uint32_t> rejected{0};
  std::atomic<bool> done{false};
  // The newest valid command, taken by the 160 Hz thread, executed by the bus thread.
  robot::JointTargets commanded;
  commanded.position = state.position;  // hold where the robot is until commanded
  auto last_command = Clock::now();
  auto take_commands = [&] {
    msg::JointCommand cmd;
    while (commands.take(cmd)) {
      auto checked = robot_dds::check_command(cmd);
      if (!checked.targets) {
        if (rejected.fetch_add(1) % 100 == 0) spdlog::warn("rejected joint command {}: {}", cmd.seq(), checked.problem);
        continue;
      }
      std::lock_guard lock(mutex);
      commanded = *checked.targets;
      last_command = Clock::now();
    }
  };
  std::thread bus([&] {
    robot::JointTargets held;
    bool watchdog = false, limp = false;
    int all_silent = 0;  // consecutive cycles in which no servo answered
    const auto period = std::chrono::microseconds(static_cast<long>(1e6 / config.cycle_rate));
    auto next = Clock::now();
    while (!done) {
      double silence = 0;
      {
        std::lock_guard lock(mutex);
        held = commanded;
        silence = std::chrono::duration<double>(Clock::now() - last_command).count();
      }
      if (watchdog && silence < config.command_timeout) {
        spdlog::info("commands are back");
        watchdog = limp = false;
      }
      if (!watchdog && silence > config.command_timeout) {
        spdlog::warn("no command for {:.2f} s: holding position", silence);
        watchdog = true;
      }
      try {
        if (!h.robot && !h.open(config)) throw hw::SerialError("port still gone");
        if (watchdog && config.limp_after > 0 && silence > config.command_timeout + config.limp_after) {
          if (!limp) {
            spdlog::warn("still no command: torque off");
            h.robot->torque_off();
            limp = true;
          }
        } else {
          h.robot->write(held);
        }
        const robot::RobotState fresh = h.robot->read();
        const bool none = std::all_of(fresh.error_flags.begin(), fresh.error_flags.end(),
                                      [](std::uint16_t f) { return (f & robot::flags::no_response) != 0; });
        all_silent = none ? all_silent + 1 : 0;
        // A few silent cycles can be a loaded host; a quarter of a second is an unreachable bus.
        if (all_silent >= std::max(3, static_cast<int>(config.cycle_rate / 4)))
          throw hw::SerialError("no servo answered for " + std::to_string(all_silent) + " bus cycles on " +
                                config.port);
        std::lock_guard lock(mutex);
        state = fresh;
        connected = true;
      } catch (const hw::SerialError& e) {
        if (h.robot) spdlog::warn("serial port lost ({}); reconnecting", e.what());
        h.close();
        all_silent = 0;
        {
          std::lock_guard lock(mutex);
          connected = false;  // no states while the robot is unreachable: the simulator owns joint_state
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        continue;
      }
      next += period;
      std::this_thread::sleep_until(next);
      if (Clock::now() > next + period) next = Clock::now();  // fell behind: do not try to catch up
    }
  });
  spdlog::info("bridge up on {} ({} Hz bus cycles), ownership strength {}", config.port, config.cycle_rate,
               o.ownership_strength);

  std::uint64_t seq = 0;
  robot::PeriodicClock clock(160.0);  // the state role's deadline is two of these periods
  while (!stopping()) {
    take_commands();
    {
      std::lock_guard lock(mutex);
      if (connected) states.write(robot_dds::to_joint_state(state, ++seq, rejected.load(), o.source));
    }
    clock.sleep();
  }
  done = true;
  bus.join();
  // Shutdown: crouch, then torque off (a servo without a brake drops the robot; crouch first).
  if (h.robot) {
    try {
      const int steps = std::max(1, static_cast<int>(config.crouch_time * config.cycle_rate));
      const robot::JointArray from = state.position;
      for (int s = 1; s <= steps; ++s) {
        robot::JointTargets t;
        for (std::size_t j = 0; j < robot::kJointCount; ++j)
          t.position[j] = from[j] + (config.crouch[j] - from[j]) * s / steps;
        h.robot->write(t);
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(1e6 / config.cycle_rate)));
      }
      h.robot->torque_off();
      spdlog::info("crouched, torque off");
    } catch (const hw::SerialError& e) {
      spdlog::warn("could not crouch: {}", e.what());
    }
  } else {
    spdlog::warn("the robot is unreachable: it was neither crouched nor switched off by the bridge");
  }
  spdlog::info("bridge down after {} states ({} commands rejected)", seq, rejected.load());
  return 0;
}

}  // namespace taugait::bridge
