// The simulated Quadratot: a fresh Bullet world with the robot as one btMultiBody, built from
// the URDF model by hand (not Bullet's importer): URDF inertias diagonalised into principal
// frames, damping zeroed, self-collision as configured, friction from config (urdfdom ignores
// <contact>), spawned just above the ground, double precision. One write() applies the joint
// targets and advances one control period in `substeps` fixed physics steps (write -> step ->
// read, as gz_ros2_control orders it), applying each servo's torque before every step.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <taugait/robot/robot.hpp>
#include <taugait/sim/robot_model.hpp>
#include <taugait/sim/servo_model.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::sim {

// Constraint rows the solver built, summed over the physics steps taken so far.
struct SolverRows {
  std::uint64_t steps = 0;
  std::uint64_t normal = 0, friction = 0, limit = 0;  // contact normals, friction directions, joint limits
  std::uint64_t total() const { return normal + friction + limit; }
};

class BulletRobot : public robot::Robot {
 public:
  BulletRobot(const RobotModel& model, const ServoParams& servo, const PhysicsParams& physics, double control_rate);
  ~BulletRobot() override;
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  void write(const robot::JointTargets& targets) override;
  robot::RobotState read() override;

  double time() const { return time_; }
  double control_period() const { return period_; }
  // True when the torso (the root link, and any body segment that carries two or more joints, such
  // as the Quadratot's other half) touches the ground now.
  bool torso_on_ground() const;
  // Deepest penetration of a foot into the ground seen so far (m, >= 0).
  double max_foot_penetration() const { return max_penetration_; }
  // A hash of the full physical state (joint positions and velocities, base pose and twist),
  // bit-exact: equal hashes mean equal doubles.
  std::uint64_t state_hash() const;
  const SolverRows& solver_rows() const;
  // The servo of joint j (for tests: recover from overload, inspect goals).
  Ax12Model& servo(std::size_t j) { return servos_[j]; }

  // The robot's whole state: base pose and twist, joint positions and velocities, servos, clock.
  // Restoring it into a fresh robot of the same model continues from the same doubles; only
  // Bullet's contact cache is not carried (the next step finds the contacts anew).
  struct Snapshot {
    std::array<double, 7> base_pose{};  // COM position, then the world-to-base quaternion x y z w
    std::array<double, 6> base_twist{};
    std::vector<double> joint_position, joint_velocity;  // per btMultiBody link
    std::vector<Ax12Model> servos;
    double time = 0, max_penetration = 0;
    std::uint64_t command_seq = 0;
    robot::JointArray applied_torque{};
  };
  Snapshot save() const;
  // Only into a robot built from the same model, before it has stepped.
  void restore(const Snapshot& snapshot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Ax12Model> servos_;
  double period_, dt_;
  double time_ = 0;
  std::uint64_t command_seq_ = 0;
  robot::JointArray applied_torque_{};
  double max_penetration_ = 0;
};

}  // namespace taugait::sim
