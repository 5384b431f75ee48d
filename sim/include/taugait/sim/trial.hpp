// One gait trial: the robot at rest on the ground (zero pose held for settle_time), then the
// controller at the control rate with zero-order hold for `duration` seconds, recording
// commands, joint positions and body pose; scored with the paper's fitness.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <taugait/robot/robot.hpp>
#include <taugait/sim/bullet_robot.hpp>
#include <taugait/sim/fitness.hpp>
#include <taugait/sim/robot_model.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::sim {

// A controller: the next joint targets from the state after the previous tick.
using Controller = std::function<robot::JointArray(const robot::RobotState&)>;

struct TrialSignals {
  std::vector<double> time;
  std::vector<robot::JointArray> command, position;
  std::vector<std::array<double, 3>> base_position;
  std::vector<std::array<double, 4>> base_orientation;  // x, y, z, w; identity without a base pose
};

struct TrialResult {
  double fitness = 0;                 // F = min(F_d, F_m), or 0 after a fall with fall_policy fail
  double fitness_distance = 0;        // F_d
  double fitness_frequency = 0;       // F_m
  double distance = 0;                // m, planar, trial start to end
  std::vector<double> leg_frequency;  // phi_i, Hz
  bool fell = false;
  double fall_time = 0;             // s into the trial, when fell
  double max_foot_penetration = 0;  // m
  SolverRows solver_rows;           // constraint rows over the trial's own steps (not the settling)
  std::uint64_t state_hash = 0;     // of the final physical state
  std::optional<TrialSignals> signals;
};

struct SimSetup {
  RobotModel model;
  ServoParams servo;
  PhysicsParams physics;
  TrialParams trial;
};

// Loads the robot model, servo, physics and trial configs of the config set in `dir` ("": the
// default set, config::ConfigSet).
SimSetup load_sim_setup(const std::string& dir = "");

// Scores a trial tick by tick, wherever the robot is (in this process or across DDS): the
// same arithmetic for both, so a lock-step trial over DDS gives the in-process trial's result.
class TrialScorer {
 public:
  // `start`: the robot at rest just before the first tick (its base pose is needed).
  TrialScorer(const TrialParams& params, const robot::RobotState& start);
  // After each tick: the targets applied and the state that followed. False when the trial ends
  // here (a fall, with fall_policy fail or stop).
  bool tick(const robot::JointArray& targets, const robot::RobotState& state);
  TrialResult finish() const;

 private:
  const TrialParams& p_;
  double t0_;
  std::array<double, 3> start_;
  std::array<double, 3> end_{};
  double now_ = 0;
  long ticks_ = 0;
  long window_start_;
  long distance_start_;  // tick from which the distance is measured (0: from the start pose)
  std::vector<ReversalCounter> counters_;
  std::vector<std::vector<long>> reversal_ticks_;  // per joint, the sustained rule's halves
  TrialResult r_;
};

// A fresh robot at rest on the ground, as every trial starts: the zero pose held for
// settle_time. The settling is simulated once per (model, servo, physics, control rate, settle
// time) in a process and its end state restored into a fresh world for every call, so the result
// is the same whichever call settled first. Thread-safe.
std::unique_ptr<BulletRobot> settled_robot(const SimSetup& setup);
// The bytes that cache is keyed by: the control rate, the settle time, every servo and physics
// field (visit_fields) and the model.
std::string settle_key(const SimSetup& setup);

// Runs one trial in a fresh world. Deterministic: the same controller and setup give a
// bit-identical result on the same binary.
TrialResult run_trial(const SimSetup& setup, const Controller& controller);

}  // namespace taugait::sim
