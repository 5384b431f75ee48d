// `taugait bus`: the serial-only tools for setting up a bus of Dynamixels, AX-12A on Protocol 1.0 or the
// X series on Protocol 2.0 (no DDS participant).
#include <unistd.h>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include <taugait/cli/hardware_cli.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/hardware/bus_tools.hpp>
#include <taugait/hardware/control_table.hpp>
#include <taugait/robot/ax12_units.hpp>

namespace taugait::cli {

namespace hw = hardware;

namespace {

struct BusOptions {
  std::string port, config;
  unsigned baud = 0;  // 0 = the config's
  int protocol = 0;   // 0 = the config's servos'
  hw::HardwareConfig load() const {
    hw::HardwareConfig c = hw::load_hardware_config(config.empty() ? hw::default_hardware_config_path() : config);
    if (!port.empty()) c.port = port;
    if (baud) c.baud = baud;
    return c;
  }
  robot::DxlProtocol protocol_for(const hw::HardwareConfig& c) const {
    return protocol == 0 ? c.protocol() : static_cast<robot::DxlProtocol>(protocol);
  }
};

// The port and bus a tool talks through, in the protocol asked for: 25 ms reply timeouts, so an
// untuned USB adapter (16 ms) and a servo's factory return delay still answer in time.
struct ToolBus {
  hw::SerialPort port;
  std::optional<hw::Ax12Bus> ax;
  std::optional<hw::Protocol2Bus> x;
  ToolBus(const hw::HardwareConfig& c, robot::DxlProtocol protocol) : port(c.port, c.baud) {
    if (protocol == robot::DxlProtocol::v1)
      ax.emplace(port, std::chrono::milliseconds(25));
    else
      x.emplace(port, std::chrono::milliseconds(25));
  }
};

// --protocol 1|2, and for scan also auto (both, the default): stored as 1, 2 or 0.
void add_protocol_option(CLI::App* c, int& protocol, bool with_auto) {
  c->add_option_function<std::string>(
       "--protocol", [&protocol](const std::string& v) { protocol = v == "auto" ? 0 : std::stoi(v); },
       with_auto ? "Dynamixel protocol: 1 (AX-12A), 2 (X series) or auto (both) [default: auto]"
                 : "Dynamixel protocol: 1 (AX-12A) or 2 (X series) [default: the config's servos']")
      ->check(
          CLI::IsMember(with_auto ? std::vector<std::string>{"1", "2", "auto"} : std::vector<std::string>{"1", "2"}));
}

void add_bus_options(CLI::App* c, BusOptions& o) {
  c->add_option("--port", o.port, "Serial port [default: the config's]");
  c->add_option("--config", o.config, "Hardware config [default: configs/hardware/quadratot.yaml]")
      ->check(CLI::ExistingFile);
  c->add_option("--baud", o.baud, "Baud rate [default: the config's]");
  add_protocol_option(c, o.protocol, false);
}

bool stopping() {
  auto* s = dds::Shutdown::instance();
  return s && s->requested();
}

std::string now_text() {
  return fmt::format("{:%Y-%m-%d %H:%M:%S} UTC", fmt::gmtime(std::time(nullptr)));
}

// `taugait bus scan`
void add_scan_command(CLI::App* bus, int& status) {
  auto so = std::make_shared<BusOptions>();
  auto bauds = std::make_shared<std::vector<unsigned>>();
  auto all_bauds = std::make_shared<bool>(false);
  auto first = std::make_shared<int>(0), last = std::make_shared<int>(253);
  auto* scan =
      bus->add_subcommand("scan", "Ping servo ids at one or more baud rates; model, firmware, voltage, temperature");
  scan->add_option("--port", so->port, "Serial port [default: the config's]");
  scan->add_option("--config", so->config, "Hardware config [default: configs/hardware/quadratot.yaml]")
      ->check(CLI::ExistingFile);
  scan->add_option("--baud", *bauds, "Baud rate(s) to try [default: the config's]");
  scan->add_flag("--all-bauds", *all_bauds, "Try every rate an AX-12A and this serial port share");
  scan->add_option("--first", *first, "First id")->check(CLI::Range(0, 253))->capture_default_str();
  scan->add_option("--last", *last, "Last id")->check(CLI::Range(0, 253))->capture_default_str();
  add_protocol_option(scan, so->protocol, true);
  scan->callback([so, bauds, all_bauds, first, last, &status] {
    const hw::HardwareConfig c = so->load();
    std::vector<robot::DxlProtocol> protocols;
    if (so->protocol != 2) protocols.push_back(robot::DxlProtocol::v1);
    if (so->protocol != 1) protocols.push_back(robot::DxlProtocol::v2);
    auto some_servo_has = [&](unsigned b) {
      for (auto p : protocols) {
        try {
          hw::baud_register(b, p);
          return true;
        } catch (const hw::BusToolError&) {
        }
      }
      return false;
    };
    std::vector<unsigned> rates = *bauds;
    if (*all_bauds) {
      rates.clear();
      for (unsigned b : hw::supported_bauds())
        if (some_servo_has(b)) rates.push_back(b);
    }
    if (rates.empty()) rates.push_back(c.baud);
    for (unsigned b : rates) {  // refuse a rate no servo has before scanning
      if (!some_servo_has(b)) hw::baud_register(b, protocols.back());
    }
    if (*first > *last) throw CLI::ValidationError("--first", "is above --last");
    std::vector<std::uint8_t> ids;
    for (int id = *first; id <= *last; ++id) ids.push_back(static_cast<std::uint8_t>(id));
    const bool tty = ::isatty(STDERR_FILENO);
    const auto found = hw::scan_bus(
        c.port, rates, ids,
        [&](unsigned baud, std::uint8_t id) {
          if (tty && id % 16 == 0) std::cerr << fmt::format("\rscanning {} bps, id {:3}", baud, int(id)) << std::flush;
        },
        protocols);
    if (tty) std::cerr << "\r" << std::string(40, ' ') << "\r";
    std::cout << fmt::format("{:>4} {:>8} {:>8} {:>6} {:<11} {:>8} {:>8} {:>6}\n", "id", "baud", "protocol", "model",
                             "name", "firmware", "voltage", "temp");
    for (const auto& s : found)
      std::cout << fmt::format("{:>4} {:>8} {:>8} {:>6} {:<11} {:>8} {:>7.1f}V {:>5}C\n", int(s.id), s.baud,
                               int(s.protocol), s.model, s.model_name, s.firmware, s.voltage, s.temperature);
    std::cout << found.size() << " servo(s) on " << c.port << "\n";
    status = found.empty() ? 1 : 0;
  });
}

// `taugait bus set-id`
void add_set_id_command(CLI::App* bus, int& status) {
  auto io = std::make_shared<BusOptions>();
  auto from = std::make_shared<int>(1), to = std::make_shared<int>(-1);
  auto* set_id = bus->add_subcommand("set-id", "Renumber one servo (new servos ship as id 1: connect one at a time)");
  add_bus_options(set_id, *io);
  set_id->add_option("--id", *from, "The servo's id now")->check(CLI::Range(0, 253))->capture_default_str();
  set_id->add_option("--new-id", *to, "Its new id")->required()->check(CLI::Range(0, 253));
  set_id->callback([io, from, to, &status] {
    const hw::HardwareConfig c = io->load();
    ToolBus tool(c, io->protocol_for(c));
    if (tool.ax)
      hw::set_servo_id(*tool.ax, static_cast<std::uint8_t>(*from), static_cast<std::uint8_t>(*to));
    else
      hw::set_servo_id(*tool.x, static_cast<std::uint8_t>(*from), static_cast<std::uint8_t>(*to));
    std::cout << "servo " << *from << " is now id " << *to << "\n";
    status = 0;
  });
}

// `taugait bus set-baud`
void add_set_baud_command(CLI::App* bus, int& status) {
  auto bo = std::make_shared<BusOptions>();
  auto id = std::make_shared<int>(1);
  auto new_baud = std::make_shared<unsigned>(0);
  auto* set_baud = bus->add_subcommand("set-baud", "Change one servo's baud rate (checked at the new rate)");
  add_bus_options(set_baud, *bo);
  set_baud->add_option("--id", *id, "The servo")->check(CLI::Range(0, 253))->capture_default_str();
  set_baud->add_option("--new-baud", *new_baud, "Its new rate, e.g. 1000000")->required();
  set_baud->callback([bo, id, new_baud, &status] {
    const hw::HardwareConfig c = bo->load();
    hw::set_servo_baud(c.port, c.baud, static_cast<std::uint8_t>(*id), *new_baud, bo->protocol_for(c));
    std::cout << "servo " << *id << " now talks at " << *new_baud << " bps\n";
    status = 0;
  });
}

// `taugait bus calibrate`
void add_calibrate_command(CLI::App* bus, int& status) {
  auto co = std::make_shared<BusOptions>();
  auto out = std::make_shared<std::string>();
  auto yes = std::make_shared<bool>(false);
  auto* cal = bus->add_subcommand("calibrate",
                                  "Record each joint's offset in the zero pose into a copy of the hardware config");
  add_bus_options(cal, *co);
  cal->add_option("--out", *out, "Where to write the calibrated copy")->required();
  cal->add_flag("--yes", *yes, "The robot is already in its zero pose: do not switch torque off or wait for Enter");
  cal->callback([co, out, yes, &status] {
    const std::string source = co->config.empty() ? hw::default_hardware_config_path() : co->config;
    const hw::HardwareConfig c = co->load();
    if (co->protocol_for(c) != c.protocol())
      throw hw::BusToolError(
          fmt::format("--protocol {} disagrees with the config's {} servos: calibrate converts "
                      "positions with the config's servo models",
                      co->protocol, c.joints[0].model->name));
    ToolBus tool(c, c.protocol());
    if (!*yes) {
      // End of input means "no": nothing is switched off, nothing calibrated (a closed stdin
      // would otherwise calibrate whatever pose the limp robot fell into).
      if (!isatty(0) && std::cin.peek() == std::char_traits<char>::eof()) {
        std::cerr << "taugait bus calibrate: standard input is at its end, so nobody can press Enter: nothing "
                     "changed (give --yes when the robot is already in its zero pose)\n";
        status = 1;
        return;
      }
      if (tool.ax) {
        std::vector<hw::protocol1::SyncEntry> off;
        for (const auto& j : c.joints) off.push_back({j.id, {0}});
        tool.ax->sync_write(hw::ax12_address::torque_enable, 1, off);
      } else {
        std::vector<hw::protocol2::SyncWriteEntry> off;
        for (const auto& j : c.joints) off.push_back({j.id, {0}});
        tool.x->sync_write(c.joints[0].model->torque_enable.address, 1, off);
      }
      std::cerr << "torque is off: put the robot in its zero pose (every joint at 0 rad, legs straight out), "
                   "then press Enter\n";
      std::string line;
      if (!std::getline(std::cin, line)) {
        std::cerr << "taugait bus calibrate: end of input before Enter: no calibration written (torque stays off)\n";
        status = 1;
        return;
      }
    }
    hw::HardwareConfig calibrated = tool.ax ? hw::calibrate_offsets(*tool.ax, c) : hw::calibrate_offsets(*tool.x, c);
    calibrated.port = hw::load_hardware_config(source).port;  // --port / --baud were for this session only
    calibrated.baud = hw::load_hardware_config(source).baud;
    hw::save_hardware_config(calibrated, *out,
                             "calibrated by `taugait bus calibrate` on " + now_text() + " from " + source);
    for (std::size_t j = 0; j < c.joint_count(); ++j)
      std::cout << fmt::format("{:<17} servo {:>3}  offset {:+.4f} rad ({:+.1f} deg)\n", c.joint_name(j),
                               int(c.joints[j].id), calibrated.joints[j].offset,
                               calibrated.joints[j].offset * 180 / 3.14159265358979323846);
    std::cout << "written to " << *out << "\n";
    status = 0;
  });
}

// `taugait bus monitor`
void add_monitor_command(CLI::App* bus, int& status) {
  auto mo = std::make_shared<BusOptions>();
  auto rate = std::make_shared<double>(5.0);
  auto count = std::make_shared<int>(0);
  auto* mon = bus->add_subcommand("monitor", "A live table of the robot's servos (Ctrl-C ends it)");
  add_bus_options(mon, *mo);
  mon->add_option("--rate", *rate, "Refreshes per second")->check(CLI::Range(0.1, 50.0))->capture_default_str();
  mon->add_option("--count", *count, "Stop after this many refreshes (0 = never)")->check(CLI::NonNegativeNumber);
  mon->callback([mo, rate, count, &status] {
    const hw::HardwareConfig c = mo->load();
    ToolBus tool(c, mo->protocol_for(c));
    const bool tty = ::isatty(STDOUT_FILENO);
    for (int n = 0; (*count == 0 || n < *count) && !stopping(); ++n) {
      std::string table =
          fmt::format("{} at {} bps, Protocol {}, {}\n{:<17} {:>3} {:>6} {:>8} {:>6} {:>{}} {:>6} {:>5}  {}\n", c.port,
                      c.baud, int(mo->protocol_for(c)), now_text(), "joint", "id", "torque", "pos rad", "units", "load",
                      tool.ax ? 6 : 8, "volt", "temp", "errors");
      for (std::size_t j = 0; j < c.joint_count(); ++j) {
        const auto& joint = c.joints[j];
        std::string row;
        if (tool.ax) {
          if (const auto r = hw::read_servo(*tool.ax, joint.id)) {
            const double rad = joint.direction * robot::ax12::position_rad(r->position) + joint.offset;
            const double load = ((r->load & 1024) ? -1.0 : 1.0) * (r->load & 1023) / 10.23;
            row = fmt::format("{:>6} {:>+8.3f} {:>6} {:>5.0f}% {:>5.1f}V {:>4}C  {}", r->torque ? "on" : "off", rad,
                              r->position, load, r->voltage, r->temperature, hw::error_names(r->error));
          }
        } else if (const auto r = hw::read_servo(*tool.x, joint.id)) {
          const robot::ServoModel& m =
              joint.model->protocol == robot::DxlProtocol::v2 ? *joint.model : robot::servo_model("XL430-W250");
          const double rad = joint.direction * m.position_rad(static_cast<int>(r->position)) + joint.offset;
          const std::string load = m.load_kind == robot::LoadKind::current_signed
                                       ? fmt::format("{:>6.0f}mA", static_cast<double>(r->load) * m.load_unit * 1000)
                                       : fmt::format("{:>7.1f}%", static_cast<double>(r->load) * m.load_unit * 100);
          row = fmt::format("{:>6} {:>+8.3f} {:>6} {:>8} {:>5.1f}V {:>4}C  {}", r->torque ? "on" : "off", rad,
                            r->position, load, r->voltage, r->temperature, hw::hardware_error_names(r->hardware_error));
        }
        table += fmt::format("{:<17} {:>3} {}\n", c.joint_name(j), int(joint.id), row.empty() ? " (no answer)" : row);
      }
      std::cout << (tty ? "\x1b[H\x1b[2J" : "") << table << std::flush;
      if (*count == 0 || n + 1 < *count)
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(1e6 / *rate)));
    }
    status = 0;
  });
}

}  // namespace

void add_bus_commands(CLI::App& app, int& status) {
  auto* bus = app.add_subcommand(
      "bus", "Set up a Dynamixel bus (AX-12A or X series): scan, set-id, set-baud, calibrate, monitor (serial only)");
  bus->require_subcommand(1);

  add_scan_command(bus, status);
  add_set_id_command(bus, status);
  add_set_baud_command(bus, status);
  add_calibrate_command(bus, status);
  add_monitor_command(bus, status);
}

}  // namespace taugait::cli
