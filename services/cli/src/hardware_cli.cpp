#include <taugait/cli/hardware_cli.hpp>

#include <taugait/cli/child.hpp>

#include <algorithm>

#include <spdlog/spdlog.h>

#include <iostream>

#include <taugait/bridge/bridge_node.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/hardware/emulator.hpp>

namespace taugait::cli {

void add_hardware_commands(CLI::App& app, CommonOptions& common, int& status) {
  auto bo = std::make_shared<bridge::BridgeOptions>();
  auto* b =
      app.add_subcommand("bridge", "The AX-12A robot (or `taugait emulator`) as a DDS participant owning joint_state");
  b->add_option("--port", bo->port, "Serial port, e.g. /dev/ttyUSB0 or the emulator's pty [default: the config's]");
  b->add_option("--config", bo->config, "Bus config [default: configs/hardware/quadratot.yaml]")
      ->check(CLI::ExistingFile);
  b->add_option("--strength", bo->ownership_strength, "Ownership strength of joint_state (the simulator's is 10)")
      ->capture_default_str()
      ->check(CLI::Range(0, 2147483647));
  b->add_option("--source", bo->source, "Name in the source field of the states")->capture_default_str();
  auto no_mirror = std::make_shared<bool>(false);
  b->add_flag("--no-ros-mirror", *no_mirror,
              "Do not publish the ROS 2 mirrors rt/joint_states and rt/robot_description");
  b->add_option("--urdf", bo->urdf,
                "URDF for rt/robot_description [default: robot/quadratot.urdf beside the config's "
                "hardware/ directory]")
      ->check(CLI::ExistingFile);
  auto record = std::make_shared<std::string>();
  b->add_option("--record", *record, "Record the session's topics to this MCAP file (as `taugait record`)");
  b->callback([&, bo, no_mirror, record] {
    bo->ros_mirror = !*no_mirror;
    SessionRecording recording(common.dds, *record);
    status = bridge::run_bridge(common.dds, *bo);
  });

  auto ids = std::make_shared<std::vector<int>>(std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  auto latency_ms = std::make_shared<double>(0.0);
  auto* e = app.add_subcommand("emulator", "Nine virtual AX-12A servos behind a pseudo-terminal (prints its path)");
  e->add_option("--ids", *ids, "Servo ids on the virtual bus")->check(CLI::Range(0, 253))->capture_default_str();
  e->add_option("--latency-ms", *latency_ms,
                "Emulated USB adapter latency: each reply is held this long (an FTDI chip's default is 16)")
      ->check(CLI::Range(0.0, 255.0))
      ->capture_default_str();
  e->callback([&status, ids, latency_ms] {
    std::vector<int> sorted = *ids;
    std::sort(sorted.begin(), sorted.end());
    if (auto d = std::adjacent_find(sorted.begin(), sorted.end()); d != sorted.end()) {
      throw CLI::ValidationError("--ids", "servo id " + std::to_string(*d) + " is given twice");
    }
    std::vector<std::uint8_t> bus_ids(ids->begin(), ids->end());
    hardware::Emulator emulator(bus_ids, std::chrono::microseconds(static_cast<long>(*latency_ms * 1000)));
    std::cout << emulator.port() << std::endl;  // for `taugait bridge --port` or any Dynamixel tool
    spdlog::info("virtual AX-12A bus with {} servos on {} (adapter latency {} ms)", bus_ids.size(), emulator.port(),
                 *latency_ms);
    auto* s = dds::Shutdown::instance();
    while (s && !s->wait_for(std::chrono::milliseconds(500))) {
    }
    status = 0;
  });
}

}  // namespace taugait::cli
