// The real robot behind the seam: nine AX-12A on an Ax12Bus (configs/hardware/quadratot.yaml).
//
// Safety first. start() reads every servo's position (retrying until startup_timeout) before any
// torque or goal: a servo it has read gets Goal Position = where it is, then torque on, and its
// first moves are capped at ramp_speed for ramp_time; a servo it could not read gets neither and
// stays "not started" until it answers (then it is started the same way). EEPROM (return delay,
// angle limits) is read, compared and only what differs is written. A servo found outside its
// limits is reported and brought to the limit at the ramp speed.
//
// write() sync-writes the goals of the started servos (out-of-range goals clamped and flagged).
// read() reads reads_per_cycle servos round-robin (all nine by default; fewer when a slow USB
// adapter makes nine READs longer than a cycle): position, speed, load, voltage, temperature.
// Alarms: a servo hotter than max_temperature, outside min/max_voltage, reporting the overheat or
// voltage bit, or overloading overload_alarm_count times within overload_alarm_window, is switched
// off and named in alarms(); a single overload is recovered by rewriting Torque Limit (at most once
// a second). A servo silent for rejoin_after is treated as not started again.
#pragma once

#include <array>
#include <chrono>
#include <deque>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <taugait/hardware/ax12_bus.hpp>
#include <taugait/hardware/hardware_config.hpp>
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

class Ax12Robot : public robot::Robot {
 public:
  using Clock = std::chrono::steady_clock;
  using Now = std::function<Clock::time_point()>;
  using Sleep = std::function<void(std::chrono::microseconds)>;

  Ax12Robot(Ax12Bus& bus, HardwareConfig config, Now now = &Clock::now);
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

 private:
  bool probe(std::size_t j);  // reads torque..temperature; true when the position is known
  bool bring_up(std::size_t j, std::vector<std::string>& notes);  // EEPROM check, goal = position, torque on
  void read_running(std::size_t j);
  void raise_alarm(std::size_t j, std::uint16_t flag, std::string why);
  std::pair<int, int> limit_units(std::size_t j) const;
  std::uint16_t alarm_flag(std::size_t j) const;

  Ax12Bus& bus_;
  HardwareConfig c_;
  Now now_;
  robot::RobotState last_;
  std::array<ServoPhase, robot::kJointCount> phase_{};
  std::array<int, robot::kJointCount> present_units_{};
  struct Eeprom {
    int return_delay = 0, cw_limit = 0, ccw_limit = 0;
  };
  std::array<Eeprom, robot::kJointCount> eeprom_{};  // as probe() last read it
  std::array<bool, robot::kJointCount> clamped_{};
  std::array<Clock::time_point, robot::kJointCount> ramp_until_{}, last_answer_{}, last_recovery_{};
  std::array<std::deque<Clock::time_point>, robot::kJointCount> overloads_;
  std::vector<ServoAlarm> alarms_;
  std::vector<std::string> events_;
  std::size_t reads_per_cycle_ = robot::kJointCount, next_read_ = 0;
  std::size_t eeprom_bytes_ = 0, recoveries_ = 0;
};

}  // namespace taugait::hardware
