#include <taugait/hardware/hardware_config.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <taugait/config/config_set.hpp>
#include <taugait/config/data_dir.hpp>
#include <taugait/config/field_reader.hpp>
#include <taugait/hardware/serial_port.hpp>

namespace taugait::hardware {

std::string default_hardware_config_path() {
  // The installed or source tree's, not TAUGAIT_CONFIG_DIR's: a bus config is per robot, not per
  // simulated set-up. The robot: --robot / TAUGAIT_ROBOT (robots/<name>/hardware.yaml).
  return config::ConfigSet(config::data_dir() / "configs").hardware().string();
}

HardwareConfig load_hardware_config(const std::string& path) {
  config::FieldReader r(config::load_file(path), path);
  HardwareConfig c;
  c.port = r.text("port", c.port);
  c.baud = static_cast<unsigned>(r.integer("baud", static_cast<int>(c.baud), 9600, 4000000));
  if (std::find(supported_bauds().begin(), supported_bauds().end(), c.baud) == supported_bauds().end())
    r.fail("baud",
           std::to_string(c.baud) + " is not a rate the serial port can be set to (" + supported_bauds_text() + ")");
  if (r.has("read_timeout_ms"))
    r.fail("read_timeout_ms",
           "reply timeouts are now derived from the baud rate, packet lengths and the adapter's latency; "
           "use read_margin_ms for the host's share (and adapter_latency_ms to override the latency)");
  if (const YAML::Node n = r.node("adapter_latency_ms"); n && !(n.IsScalar() && n.Scalar() == "auto")) {
    double v = NAN;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
    }
    if (!(v >= 0 && v <= 255)) r.fail("adapter_latency_ms", "'" + n.Scalar() + "' is neither auto nor 0..255 ms");
    c.adapter_latency_ms = v;
  }
  c.read_margin_ms = r.number("read_margin_ms", c.read_margin_ms, 0, 100);
  c.cycle_rate = r.number("cycle_rate", c.cycle_rate, 1, 500);
  c.command_timeout = r.number("command_timeout", c.command_timeout, 0.01, 60);
  c.limp_after = r.number("limp_after", c.limp_after, 0, 3600);
  c.torque_limit = r.integer("torque_limit", c.torque_limit, 0, 1023);
  c.compliance_margin = r.integer("compliance_margin", c.compliance_margin, 0, 255);
  c.compliance_slope = r.integer("compliance_slope", c.compliance_slope, 1, 254);
  c.leg_limit = r.number("leg_limit", c.leg_limit, 0, 2.6);
  c.midline_limit = r.number("midline_limit", c.midline_limit, 0, 2.6);
  c.crouch_time = r.number("crouch_time", c.crouch_time, 0, 10);
  c.startup_timeout = r.number("startup_timeout", c.startup_timeout, 0.01, 60);
  c.missing_servo = r.choice<MissingServo>("missing_servo", c.missing_servo,
                                           {{"wait", MissingServo::wait}, {"refuse", MissingServo::refuse}});
  c.ramp_time = r.number("ramp_time", c.ramp_time, 0, 60);
  c.ramp_speed = r.number("ramp_speed", c.ramp_speed, 0.02, 11.9);  // 1..1023 speed units
  c.rejoin_after = r.number("rejoin_after", c.rejoin_after, 0.01, 60);
  c.max_temperature = r.number("max_temperature", c.max_temperature, 20, 99);
  c.min_voltage = r.number("min_voltage", c.min_voltage, 5, 25);
  c.max_voltage = r.number("max_voltage", c.max_voltage, 5, 25);
  if (c.min_voltage >= c.max_voltage)
    r.fail("min_voltage", fmt::format("{} V is not below max_voltage ({} V)", c.min_voltage, c.max_voltage));
  c.overload_alarm_count = r.integer("overload_alarm_count", c.overload_alarm_count, 1, 1000);
  c.overload_alarm_window = r.number("overload_alarm_window", c.overload_alarm_window, 0.1, 3600);
  const YAML::Node joints = r.node("joints");
  if (!joints || !joints.IsSequence() || joints.size() < 1 || joints.size() > robot::kMaxJoints)
    r.fail("joints", fmt::format("expected 1 to {} joints in the robot's joint order", robot::kMaxJoints));
  c.joints = HardwareConfig::numbered_joints(joints.size());
  c.crouch = robot::JointArray(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    config::FieldReader jr(joints[j], path + ": joints[" + std::to_string(j) + "]");
    c.joints[j].name = jr.text("name", "");
    c.joints[j].id = static_cast<std::uint8_t>(jr.integer("id", static_cast<int>(j), 0, 253));
    c.joints[j].offset = jr.number("offset", 0, -3.2, 3.2);
    c.joints[j].limit = jr.number("limit", 0, 0, 3.2);  // 0 = leg_limit
    c.joints[j].direction = jr.integer("direction", 1, -1, 1);
    if (c.joints[j].direction == 0) jr.fail("direction", "must be 1 or -1");
    const std::string model = jr.text("model", std::string(c.joints[j].model->name));
    c.joints[j].model = robot::find_servo_model(model);
    if (!c.joints[j].model)
      jr.fail("model", "'" + model + "' is not a servo model taugait knows (" + robot::servo_model_names() + ")");
    if (c.joints[j].model->protocol != c.joints[0].model->protocol)
      jr.fail("model", fmt::format("{} speaks Protocol {} but joints[0]'s {} speaks Protocol {}: one bus runs one "
                                   "protocol",
                                   c.joints[j].model->name, int(c.joints[j].model->protocol), c.joints[0].model->name,
                                   int(c.joints[0].model->protocol)));
    for (std::size_t k = 0; k < j; ++k) {
      if (c.joints[k].id == c.joints[j].id) {
        jr.fail("id", "servo id " + std::to_string(c.joints[j].id) + " is joint " + std::to_string(k) + "'s too");
      }
    }
    jr.finish();
  }
  if (const YAML::Node crouch = r.node("crouch")) {
    if (!crouch.IsSequence() || crouch.size() != c.joints.size())
      r.fail("crouch", fmt::format("expected {} angles, one per joint", c.joints.size()));
    for (std::size_t j = 0; j < c.joints.size(); ++j) {
      // The pose every servo is sent to on shutdown: a NaN here would become goal 0 (-150 deg).
      const double limit = c.limit(j);
      double v = NAN;
      try {
        v = crouch[j].as<double>();
      } catch (const YAML::Exception&) {
        r.fail("crouch", "angle " + std::to_string(j) + " is not a number");
      }
      if (!std::isfinite(v) || std::fabs(v) > limit) {
        r.fail("crouch", "angle " + std::to_string(j) + " is " + crouch[j].Scalar() + ", not within +-" +
                             std::to_string(limit) + " rad");
      }
      c.crouch[j] = v;
    }
  }
  r.finish();
  return c;
}

void save_hardware_config(const HardwareConfig& c, const std::string& path, const std::string& header) {
  // {:.17g} round-trips every double exactly, so load(save(c)) == c.
  auto num = [](double v) { return fmt::format("{:.17g}", v); };
  std::string out;
  if (!header.empty()) out += "# " + header + "\n";
  out += c.protocol() == robot::DxlProtocol::v1
             ? "# An AX-series bus. Angle = direction * (units - 512) * 0.2933 deg + offset.\n"
             : "# An X-series bus. Angle = direction * (counts - 2048) * 0.0879 deg + offset.\n";
  out += fmt::format("port: {}\nbaud: {}\n", c.port, c.baud);
  out += "adapter_latency_ms: " + (c.adapter_latency_ms ? num(*c.adapter_latency_ms) : std::string("auto")) +
         "   # auto = the USB adapter's latency_timer\n";
  out += "read_margin_ms: " + num(c.read_margin_ms) + "\ncycle_rate: " + num(c.cycle_rate) + "\n";
  out += "command_timeout: " + num(c.command_timeout) + "\nlimp_after: " + num(c.limp_after) + "\n";
  out += fmt::format("torque_limit: {}\ncompliance_margin: {}\ncompliance_slope: {}\n", c.torque_limit,
                     c.compliance_margin, c.compliance_slope);
  out += "joints:\n";
  for (std::size_t j = 0; j < c.joints.size(); ++j) {
    const std::string name = c.joints[j].name.empty() ? "" : ", name: " + c.joints[j].name;
    const std::string limit = c.joints[j].limit > 0 ? ", limit: " + num(c.joints[j].limit) : "";
    out += fmt::format("  - {{id: {}, model: {}, offset: {}, direction: {}{}{}}}   # {}\n", int(c.joints[j].id),
                       c.joints[j].model->name, num(c.joints[j].offset), c.joints[j].direction, name, limit,
                       c.joint_name(j));
  }
  out += "leg_limit: " + num(c.leg_limit) + "\nmidline_limit: " + num(c.midline_limit) + "\ncrouch: [";
  for (std::size_t j = 0; j < c.crouch.size(); ++j) out += (j ? ", " : "") + num(c.crouch[j]);
  out += "]\ncrouch_time: " + num(c.crouch_time) + "\n";
  out += "startup_timeout: " + num(c.startup_timeout) + "\n";
  out += std::string("missing_servo: ") + (c.missing_servo == MissingServo::wait ? "wait" : "refuse") + "\n";
  out += "ramp_time: " + num(c.ramp_time) + "\nramp_speed: " + num(c.ramp_speed) + "\n";
  out += "rejoin_after: " + num(c.rejoin_after) + "\n";
  out += "max_temperature: " + num(c.max_temperature) + "\nmin_voltage: " + num(c.min_voltage) +
         "\nmax_voltage: " + num(c.max_voltage) + "\n";
  out += fmt::format("overload_alarm_count: {}\n", c.overload_alarm_count);
  out += "overload_alarm_window: " + num(c.overload_alarm_window) + "\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << out;
    if (!f.flush()) throw config::ConfigError("cannot write '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw config::ConfigError("cannot write '" + path + "'");
}

}  // namespace taugait::hardware
