// The real robot behind the seam: nine Dynamixels on one bus (configs/hardware/quadratot.yaml),
// AX-12A on Protocol 1.0 or the X series on Protocol 2.0. The policy is here; what differs by
// protocol (how a servo is probed, held, read and recovered) is the ServoBus it drives.
//
// Safety first. start() reads every servo's position (retrying until startup_timeout) before any
// torque or goal: a servo it has read gets Goal Position = where it is, then torque on, and its
// first moves are capped at ramp_speed for ramp_time; a servo it could not read gets neither and
// stays "not started" until it answers (then it is started the same way). EEPROM (return delay,
// angle limits) is read, compared and only what differs is written. A servo found outside its
// limits is reported and brought to the limit at the ramp speed. (On the X series the EEPROM
// also gets position control mode, written with torque off.)
//
// write() sync-writes the goals of the started servos (out-of-range goals clamped and flagged).
// read() reads reads_per_cycle servos round-robin (all nine by default; fewer when a slow USB
// adapter makes nine Protocol 1.0 READs longer than a cycle; on Protocol 2.0 one Sync Read reads
// them all): position, speed, load, voltage, temperature.
// Alarms: a servo hotter than max_temperature, outside min/max_voltage, reporting the overheat or
// voltage bit, or overloading overload_alarm_count times within overload_alarm_window, is switched
// off and named in alarms(); a single overload is recovered (at most once a second): an AX-12A
// by rewriting Torque Limit, an X-series servo by a Reboot and a new start. A servo silent for rejoin_after is treated
// as not started again.
#pragma once

#include <array>
#include <chrono>
#include <deque>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <memory>

#include <taugait/hardware/ax12_bus.hpp>
#include <taugait/hardware/hardware_config.hpp>
#include <taugait/hardware/protocol2_bus.hpp>
#include <taugait/hardware/servo_bus.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::hardware {

enum class ServoPhase {
  not_started,  // position unknown: no goal, no torque from us
  running,      // started: follows the goals
  off,          // switched off by us (limp, shutdown): read, but no goals until restart_switched_off()
  alarm,        // switched off by an alarm, for good
};

struct StartReport {
  std::vector<std::size_t> missing;  // joints whose position could not be read in time
  std::vector<std::string> notes;    // what start-up found and did (out of limits, EEPROM rewritten)
  std::size_t eeprom_bytes = 0;      // EEPROM bytes written
  std::chrono::microseconds took{};
};

struct ServoAlarm {
  std::size_t joint;
  std::uint16_t flag;  // robot::flags::overheat, voltage or overload
  std::string why;
};

class ServoRobot : public robot::Robot {
 public:
  using Clock = std::chrono::steady_clock;
  using Now = std::function<Clock::time_point()>;
  using Sleep = std::function<void(std::chrono::microseconds)>;

  ServoRobot(std::unique_ptr<ServoBus> bus, HardwareConfig config, Now now = &Clock::now);
  // The usual buses: AX-12A on Protocol 1.0, the X series on Protocol 2.0 (`config` must name
  // servos of that protocol).
  ServoRobot(Ax12Bus& bus, HardwareConfig config, Now now = &Clock::now);
  ServoRobot(Protocol2Bus& bus, const HardwareConfig& config, Now now = &Clock::now);
  static void real_sleep(std::chrono::microseconds d) { std::this_thread::sleep_for(d); }
  StartReport start(const Sleep& sleep = &real_sleep);
  void write(const robot::JointTargets& targets) override;
  robot::RobotState read() override;
  void torque_off();            // every servo, one broadcast packet; the started ones become `off`
  void restart_switched_off();  // `off` servos are started again (goal = position, torque on, ramp)

  void set_reads_per_cycle(std::size_t n);
  std::size_t reads_per_cycle() const { return reads_per_cycle_; }
  ServoPhase phase(std::size_t joint) const { return phase_[joint]; }
  const std::vector<ServoAlarm>& alarms() const { return alarms_; }
  // Log lines of what happened since the last call (a servo started late, lost, switched off).
  std::vector<std::string> take_events();
  std::size_t eeprom_bytes_written() const { return eeprom_bytes_; }
  std::size_t recoveries() const { return recoveries_; }
  Clock::time_point last_answer() const;  // when any servo last answered
  const HardwareConfig& config() const { return c_; }
  int units_of(std::size_t joint, double rad) const;
  double rad_of(std::size_t joint, int units) const;
  std::string name(std::size_t joint) const;  // "joint 4 (lower_right_hip, servo 4)"
  ServoBus& bus() { return *bus_; }

 private:
  bool probe(std::size_t j);  // one READ of what start-up needs; true when the position is known
  bool bring_up(std::size_t j, std::vector<std::string>& notes);  // EEPROM check, goal = position, torque on
  void take_sample(std::size_t j, const std::optional<ServoSample>& sample);
  void raise_alarm(std::size_t j, std::uint16_t flag, std::string why);
  std::pair<int, int> limit_units(std::size_t j) const;
  std::uint16_t alarm_flag(std::size_t j) const;

  std::unique_ptr<ServoBus> bus_;
  HardwareConfig c_;
  Now now_;
  robot::RobotState last_;
  // Per joint, sized by the config.
  std::vector<ServoPhase> phase_;
  std::vector<int> present_units_;
  std::vector<ServoProbe> eeprom_;  // as probe() last read it
  std::vector<bool> clamped_;
  std::vector<Clock::time_point> ramp_until_, last_answer_, last_recovery_;
  std::vector<std::deque<Clock::time_point>> overloads_;
  std::vector<ServoAlarm> alarms_;
  std::vector<std::string> events_;
  std::size_t reads_per_cycle_ = 0, next_read_ = 0;
  std::size_t eeprom_bytes_ = 0, recoveries_ = 0;
};

}  // namespace taugait::hardware
