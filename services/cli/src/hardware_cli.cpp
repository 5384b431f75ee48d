#include <taugait/cli/hardware_cli.hpp>

#include <taugait/cli/child.hpp>

#include <algorithm>

#include <spdlog/spdlog.h>

#include <iostream>

#include <taugait/bridge/bridge_node.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/hardware/bus_tools.hpp>
#include <taugait/hardware/emulator.hpp>

namespace taugait::cli {

namespace {
constexpr int protocol_max_id = 252;  // Protocol 2.0: 0xFD is reserved, 0xFE is broadcast
}  // namespace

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
  b->add_option("--ready-file", bo->ready_file,
                "Write this file (JSON: port, cycle_rate, pid) once the servos are held and states published; "
                "removed on exit");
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
  auto model = std::make_shared<std::string>("AX-12A");
  auto wire_time = std::make_shared<bool>(false);
  auto baud = std::make_shared<unsigned>(0);
  auto* e = app.add_subcommand("emulator",
                               "Virtual Dynamixel servos behind a pseudo-terminal (prints its path): AX-12A on "
                               "Protocol 1.0, or XL430-W250 / XM430-W350 on Protocol 2.0");
  e->add_option("--ids", *ids, "Servo ids on the virtual bus")->check(CLI::Range(0, 253))->capture_default_str();
  e->add_option("--model", *model, "Servo model: " + robot::servo_model_names() + " (or ax12a, xl430, xm430)")
      ->capture_default_str();
  e->add_option("--latency-ms", *latency_ms,
                "Emulated USB adapter latency: each reply is held this long (an FTDI chip's default is 16)")
      ->check(CLI::Range(0.0, 255.0))
      ->capture_default_str();
  e->add_option("--baud", *baud,
                "Every servo's baud rate at power-on [default: the model's factory rate: AX-12A 1000000, X series "
                "57600]");
  e->add_flag("--wire-time", *wire_time,
              "Also hold each reply for the time instruction and reply take on a real line at the port's baud "
              "rate, plus the servos' Return Delay Times");
  e->callback([&status, ids, latency_ms, model, wire_time, baud] {
    std::vector<int> sorted = *ids;
    std::sort(sorted.begin(), sorted.end());
    if (auto d = std::adjacent_find(sorted.begin(), sorted.end()); d != sorted.end()) {
      throw CLI::ValidationError("--ids", "servo id " + std::to_string(*d) + " is given twice");
    }
    const robot::ServoModel* m = robot::find_servo_model(*model);
    if (!m) throw CLI::ValidationError("--model", "'" + *model + "' is not one of " + robot::servo_model_names());
    if (m->protocol == robot::DxlProtocol::v2 && !sorted.empty() && sorted.back() > protocol_max_id)
      throw CLI::ValidationError("--ids", "an X-series servo's id is at most 252");
    hardware::EmulatorOptions options;
    options.model = m;
    options.ids.assign(ids->begin(), ids->end());
    options.adapter_latency = std::chrono::microseconds(static_cast<long>(*latency_ms * 1000));
    options.wire_time = *wire_time;
    options.baud = *baud;
    if (*baud) {
      try {
        hardware::baud_register(*baud, m->protocol);
      } catch (const hardware::BusToolError& error) {
        throw CLI::ValidationError("--baud", error.what());
      }
    }
    hardware::Emulator emulator(options);
    std::cout << emulator.port() << std::endl;  // for `taugait bridge --port` or any Dynamixel tool
    spdlog::info("virtual {} bus (Protocol {}) with {} servos on {} (adapter latency {} ms{})", m->name,
                 int(m->protocol), options.ids.size(), emulator.port(), *latency_ms,
                 *wire_time ? ", wire time emulated" : "");
    auto* s = dds::Shutdown::instance();
    while (s && !s->wait_for(std::chrono::milliseconds(500))) {
    }
    status = 0;
  });
}

}  // namespace taugait::cli
