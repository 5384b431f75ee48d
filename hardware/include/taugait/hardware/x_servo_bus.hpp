// ServoBus for the X series on Protocol 2.0 (over Protocol2Bus): one Sync Read of Present Load ..
// Present Temperature for every servo, Sync Write of Profile Velocity and Goal Position, position
// control mode set in the EEPROM with torque off, alarms from Hardware Error Status (read when a
// status packet carries the alert bit), an overload recovered by a Reboot and a new start.
#pragma once

#include <array>

#include <taugait/hardware/protocol2_bus.hpp>
#include <taugait/hardware/servo_bus.hpp>

namespace taugait::hardware {

class XServoBus : public ServoBusOver<Protocol2Bus> {
 public:
  // `c` names each joint's model (all Protocol 2.0).
  XServoBus(Protocol2Bus& bus, const HardwareConfig& c);
  robot::DxlProtocol protocol() const override { return robot::DxlProtocol::v2; }
  int count_of(std::size_t joint, double servo_rad) const override;
  double rad_of(std::size_t joint, int count) const override;
  std::optional<ServoProbe> probe(std::uint8_t id) override;
  std::optional<std::size_t> settle_eeprom(std::uint8_t id, const ServoProbe& was, int min_limit,
                                           int max_limit) override;
  bool hold_and_enable(std::uint8_t id, int goal, double speed, const HardwareConfig& c) override;
  void write_goals(std::span<const ServoGoal> goals) override;
  std::vector<std::optional<ServoSample>> read(std::span<const std::uint8_t> ids) override;
  void torque_off(std::uint8_t id) override;
  void torque_off_all(std::span<const std::uint8_t> ids) override;
  Recovery recover_overload(std::uint8_t id, const HardwareConfig& c) override;
  bool reads_all_at_once() const override { return true; }
  std::chrono::microseconds expected_read(std::size_t servos) const override;
  std::chrono::microseconds expected_goal_write(std::size_t servos) const override;

 private:
  const robot::ServoModel& model_of(std::uint8_t id) const;
  std::vector<const robot::ServoModel*> models_;  // per joint
  std::vector<std::uint8_t> ids_;
};

}  // namespace taugait::hardware
