#include <taugait/sim/trial.hpp>

#include <cmath>

#include <taugait/sim/bullet_robot.hpp>
#include <taugait/sim/fitness.hpp>

namespace taugait::sim {

SimSetup load_sim_setup(const std::string& dir_in) {
  const std::string dir = dir_in.empty() ? config_dir() : dir_in;
  SimSetup s;
  s.model = load_robot_model(dir + "/robot/quadratot.urdf");
  s.servo = load_servo_params(dir + "/robot/ax12a.yaml");
  s.physics = load_physics_params(dir + "/sim/bullet.yaml");
  s.trial = load_trial_params(dir + "/sim/trial.yaml");
  return s;
}

TrialResult run_trial(const SimSetup& setup, const Controller& controller) {
  const TrialParams& p = setup.trial;
  BulletRobot robot(setup.model, setup.servo, setup.physics, p.control_rate);
  robot::JointTargets targets;
  // Rest: the zero pose until the robot stands still on its feet.
  const auto settle_ticks = static_cast<long>(std::lround(p.settle_time * p.control_rate));
  for (long t = 0; t < settle_ticks; ++t) robot.write(targets);
  robot::RobotState state = robot.read();
  const double t0 = state.time;
  const auto start = state.base->position;

  const auto ticks = static_cast<long>(std::lround(p.duration * p.control_rate));
  const auto window_start = static_cast<long>(std::lround(p.frequency_window_start * p.control_rate));
  std::vector<ReversalCounter> counters(robot::kJointCount, ReversalCounter(p.frequency_hysteresis));
  TrialResult r;
  if (p.record_signals) r.signals.emplace();
  for (long t = 0; t < ticks; ++t) {
    targets.position = controller(state);
    targets.seq = static_cast<std::uint64_t>(t + 1);
    robot.write(targets);
    state = robot.read();
    if (t >= window_start) {
      const auto& signal = p.frequency_signal == FrequencySignal::commanded ? targets.position : state.position;
      for (std::size_t j = 0; j < robot::kJointCount; ++j) counters[j].add(signal[j]);
    }
    if (r.signals) {
      r.signals->time.push_back(state.time - t0);
      r.signals->command.push_back(targets.position);
      r.signals->position.push_back(state.position);
      r.signals->base_position.push_back(state.base->position);
    }
    if (!r.fell && robot.torso_on_ground()) {
      r.fell = true;
      r.fall_time = state.time - t0;
      if (p.fall_policy != FallPolicy::ignore) break;
    }
  }
  const double window = (state.time - t0) - p.frequency_window_start;
  for (const auto& leg : p.legs) {
    double sum = 0;
    for (int j : leg) sum += window > 0 ? static_cast<double>(counters[j].reversals()) / 2.0 / window : 0.0;
    r.leg_frequency.push_back(sum / static_cast<double>(leg.size()));
  }
  const auto end = state.base->position;
  r.distance = std::hypot(end[0] - start[0], end[1] - start[1]);
  r.fitness_distance = distance_fitness(r.distance, p);
  r.fitness_frequency = frequency_fitness(r.leg_frequency, p);
  r.fitness = std::min(r.fitness_distance, r.fitness_frequency);
  if (r.fell && p.fall_policy == FallPolicy::fail) r.fitness = 0;
  r.max_foot_penetration = robot.max_foot_penetration();
  r.state_hash = robot.state_hash();
  return r;
}

}  // namespace taugait::sim
