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

TrialScorer::TrialScorer(const TrialParams& params, const robot::RobotState& start)
    : p_(params),
      t0_(start.time),
      start_(start.base ? start.base->position : std::array<double, 3>{}),
      end_(start_),
      now_(start.time),
      window_start_(std::lround(params.frequency_window_start * params.control_rate)),
      counters_(robot::kJointCount, ReversalCounter(params.frequency_hysteresis)) {
  if (p_.record_signals) r_.signals.emplace();
}

bool TrialScorer::tick(const robot::JointArray& targets, const robot::RobotState& state) {
  if (ticks_ >= window_start_) {
    const auto& signal = p_.frequency_signal == FrequencySignal::commanded ? targets : state.position;
    for (std::size_t j = 0; j < robot::kJointCount; ++j) counters_[j].add(signal[j]);
  }
  ++ticks_;
  now_ = state.time;
  if (state.base) end_ = state.base->position;
  if (r_.signals) {
    r_.signals->time.push_back(state.time - t0_);
    r_.signals->command.push_back(targets);
    r_.signals->position.push_back(state.position);
    r_.signals->base_position.push_back(end_);
  }
  if (!r_.fell && state.torso_contact) {
    r_.fell = true;
    r_.fall_time = state.time - t0_;
    if (p_.fall_policy != FallPolicy::ignore) return false;
  }
  return true;
}

TrialResult TrialScorer::finish() const {
  TrialResult r = r_;
  const double window = (now_ - t0_) - p_.frequency_window_start;
  for (const auto& leg : p_.legs) {
    double sum = 0;
    for (int j : leg) sum += window > 0 ? static_cast<double>(counters_[j].reversals()) / 2.0 / window : 0.0;
    r.leg_frequency.push_back(sum / static_cast<double>(leg.size()));
  }
  r.distance = std::hypot(end_[0] - start_[0], end_[1] - start_[1]);
  r.fitness_distance = distance_fitness(r.distance, p_);
  r.fitness_frequency = frequency_fitness(r.leg_frequency, p_);
  r.fitness = std::min(r.fitness_distance, r.fitness_frequency);
  if (r.fell && p_.fall_policy == FallPolicy::fail) r.fitness = 0;
  return r;
}

TrialResult run_trial(const SimSetup& setup, const Controller& controller) {
  const TrialParams& p = setup.trial;
  BulletRobot robot(setup.model, setup.servo, setup.physics, p.control_rate);
  robot::JointTargets targets;
  // Rest: the zero pose until the robot stands still on its feet.
  const auto settle_ticks = static_cast<long>(std::lround(p.settle_time * p.control_rate));
  for (long t = 0; t < settle_ticks; ++t) robot.write(targets);
  robot::RobotState state = robot.read();
  TrialScorer scorer(p, state);
  const auto ticks = static_cast<long>(std::lround(p.duration * p.control_rate));
  for (long t = 0; t < ticks; ++t) {
    targets.position = controller(state);
    targets.seq = static_cast<std::uint64_t>(t + 1);
    robot.write(targets);
    state = robot.read();
    if (!scorer.tick(targets.position, state)) break;
  }
  TrialResult r = scorer.finish();
  r.max_foot_penetration = robot.max_foot_penetration();
  r.solver_rows = robot.solver_rows();
  r.state_hash = robot.state_hash();
  return r;
}

}  // namespace taugait::sim
