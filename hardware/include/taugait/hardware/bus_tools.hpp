// What a user needs to get a bus of AX-12A working before the bridge can drive it (`taugait bus`):
// find the servos (ping every id at one or more baud rates), renumber them (a new servo ships as
// id 1 at 1 Mbps), change their baud rate, record the zero pose's offsets into a hardware config,
// and watch the nine servos live. Works on any Protocol 1.0 bus, the emulator's included.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <taugait/hardware/ax12_bus.hpp>
#include <taugait/hardware/hardware_config.hpp>

namespace taugait::hardware {

// A tool could not do what was asked; the message says what and why.
struct BusToolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The Baud Rate register value for `bps` (bps = 2 000 000 / (value + 1)), or BusToolError when
// no value is within 3 % of it (a UART's tolerance) or the serial port cannot be set to it.
std::uint8_t baud_register(unsigned bps);

struct ServoInfo {
  std::uint8_t id = 0;
  unsigned baud = 0;
  int model = 0, firmware = 0;
  double voltage = 0;   // V
  int temperature = 0;  // deg C
};

// Pings `ids` at each of `bauds` (the port reopened at each rate); for each servo that answers,
// reads model number, firmware, voltage and temperature. `progress(baud, id)` is called per ping.
std::vector<ServoInfo> scan_bus(const std::string& port, std::span<const unsigned> bauds,
                                std::span<const std::uint8_t> ids,
                                const std::function<void(unsigned, std::uint8_t)>& progress = {});

// Renumbers servo `from` to `to`: refused when `from` does not answer or `to` already does;
// checked afterwards (`to` answers, `from` no longer does).
void set_servo_id(Ax12Bus& bus, std::uint8_t from, std::uint8_t to);

// Sets servo `id` (on `port` at `baud`) to `new_baud` and checks it answers at the new rate.
void set_servo_baud(const std::string& port, unsigned baud, std::uint8_t id, unsigned new_baud);

// One servo's live readings (READ of Torque Enable .. Present Temperature), or nullopt if silent.
struct ServoReading {
  bool torque = false;
  int goal = 0, position = 0, speed = 0, load = 0;  // raw units (speed, load: bit 10 = CW)
  double voltage = 0;
  int temperature = 0;
  std::uint8_t error = 0;  // status error bits
};
std::optional<ServoReading> read_servo(Ax12Bus& bus, std::uint8_t id);
std::string error_names(std::uint16_t bits);  // "overheat, overload" or "-"

// The zero pose's offsets: reads every joint's servo and returns `c` with each offset set so the
// present position reads 0 rad. BusToolError naming the servos that do not answer, or a joint
// whose offset would exceed the config's +-3.2 rad.
HardwareConfig calibrate_offsets(Ax12Bus& bus, const HardwareConfig& c);

}  // namespace taugait::hardware
