#include <taugait/sim/trial.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <type_traits>

#include <taugait/config/config_set.hpp>
#include <taugait/sim/bullet_robot.hpp>
#include <taugait/sim/fitness.hpp>
#include <taugait/sim/trial_loop.hpp>

namespace taugait::sim {

SimSetup load_sim_setup(const std::string& dir_in) {
  const config::ConfigSet configs(dir_in);
  SimSetup s;
  s.model = load_robot_model(configs.robot_urdf().string());
  s.servo = load_servo_params(configs.servo().string());
  s.physics = load_physics_params(configs.physics().string());
  s.trial = load_trial_params(configs.trial().string());
  // A robot with its own legs file brings its legs; trial.yaml's are the Quadratot's.
  const std::filesystem::path robot_legs = configs.legs();
  if (!robot_legs.empty()) s.trial.legs = load_legs(robot_legs.string());
  const std::filesystem::path legs_file = robot_legs.empty() ? configs.trial() : robot_legs;
  for (const auto& leg : s.trial.legs)
    for (int j : leg)
      if (static_cast<std::size_t>(j) >= s.model.joint_count())
        throw BadInput(fmt::format("{}: legs: joint {} is not one of the robot's {} joints ({})", legs_file.string(), j,
                                   s.model.joint_count(), configs.robot_urdf().string()));
  return s;
}

TrialScorer::TrialScorer(const TrialParams& params, const robot::RobotState& start)
    : p_(params),
      t0_(start.time),
      start_(start.base ? start.base->position : std::array<double, 3>{}),
      end_(start_),
      now_(start.time),
      window_start_(std::lround(params.frequency_window_start * params.control_rate)),
      distance_start_(std::lround(params.distance_window_start * params.control_rate)),
      counters_(start.position.size(), ReversalCounter(params.frequency_hysteresis)),
      reversal_ticks_(start.position.size()) {
  if (p_.record_signals) r_.signals.emplace();
}

bool TrialScorer::tick(const robot::JointArray& targets, const robot::RobotState& state) {
  if (ticks_ >= window_start_) {
    const auto& signal = p_.frequency_signal == FrequencySignal::commanded ? targets : state.position;
    for (std::size_t j = 0; j < counters_.size(); ++j) {
      const std::size_t before = counters_[j].reversals();
      counters_[j].add(signal[j]);
      // Only the sustained rule needs to know when: the window rule counts.
      if (p_.frequency_rule == FrequencyRule::sustained && counters_[j].reversals() != before)
        reversal_ticks_[j].push_back(ticks_);
    }
  }
  ++ticks_;
  now_ = state.time;
  if (state.base) end_ = state.base->position;
  if (distance_start_ > 0 && ticks_ == distance_start_) start_ = end_;  // the code measures from 1 s
  if (r_.signals) {
    r_.signals->time.push_back(state.time - t0_);
    r_.signals->command.push_back(targets);
    r_.signals->position.push_back(state.position);
    r_.signals->base_position.push_back(end_);
    r_.signals->base_orientation.push_back(state.base ? state.base->orientation : std::array<double, 4>{0, 0, 0, 1});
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
  // Cycles: two reversals make one; the code counts reversals themselves.
  const double per_cycle = p_.frequency_unit == FrequencyUnit::cycles ? 2.0 : 1.0;
  // The sustained rule splits the window's ticks in two halves. A steady rhythm, split anywhere,
  // puts the same number of reversals in both, give or take one: it keeps the whole window's rate
  // (and its resolution). Otherwise the rhythm changed, and the quieter half's rate counts.
  const long window_ticks = std::max(0L, ticks_ - window_start_);
  const long first_ticks = window_ticks / 2;  // the first half is the shorter one of an odd window
  const long mid = window_start_ + first_ticks;
  const double first = static_cast<double>(first_ticks) / p_.control_rate;
  const double second = static_cast<double>(window_ticks - first_ticks) / p_.control_rate;
  auto joint_frequency = [&](int j) {
    if (p_.frequency_rule == FrequencyRule::window)
      return window > 0 ? static_cast<double>(counters_[j].reversals()) / per_cycle / window : 0.0;
    if (first <= 0) return 0.0;
    const auto& at = reversal_ticks_[j];
    const auto early = static_cast<double>(std::lower_bound(at.begin(), at.end(), mid) - at.begin());
    const auto late = static_cast<double>(at.size()) - early;
    if (std::fabs(early - late) <= 1) return window > 0 ? static_cast<double>(at.size()) / per_cycle / window : 0.0;
    return std::min(early / first, late / second) / per_cycle;
  };
  bool still_leg = false;
  for (const auto& leg : p_.legs) {
    double sum = 0;
    bool still = true;
    for (int j : leg) {
      const double phi = joint_frequency(j);
      still = still && phi == 0;
      sum += phi;
    }
    still_leg = still_leg || still;
    r.leg_frequency.push_back(sum / static_cast<double>(leg.size()));
  }
  r.distance = std::hypot(end_[0] - start_[0], end_[1] - start_[1]);
  r.fitness_distance = distance_fitness(r.distance, p_);
  r.fitness_frequency = frequency_fitness(r.leg_frequency, p_);
  r.fitness = p_.combine == FitnessCombination::min ? std::min(r.fitness_distance, r.fitness_frequency)
                                                    : r.fitness_distance * r.fitness_frequency / 10.0;
  if (r.fell && p_.fall_policy == FallPolicy::fail) r.fitness = 0;
  if (still_leg && p_.still_leg_fails) r.fitness = 0;  // the code's FAILED_FITNESS (1e-5)
  return r;
}

namespace {

// Everything the settling depends on, as bytes: the key of the settled-state cache. The servo and
// physics fields are their visit_fields lists, so a field added there joins the key.
class SettleKey {
 public:
  explicit SettleKey(const SimSetup& s) {
    add(s.trial.control_rate), add(s.trial.settle_time);
    visit_fields(*this, s.servo);
    visit_fields(*this, s.physics);
    for (const LinkSpec& l : s.model.links) {
      bytes_ += l.name + '\0';
      add(l.parent), add(l.joint), add(l.mass), add(l.inertial.matrix()), add(l.inertia), add(l.zero_pose.matrix());
      for (const ShapeSpec& sh : l.shapes) {
        add(static_cast<int>(sh.kind)), add(sh.size), add(sh.radius), add(sh.length), add(sh.origin.matrix());
      }
    }
    for (const JointSpec& j : s.model.joints) {
      add(j.parent_link), add(j.child_link), add(j.origin.matrix()), add(j.axis), add(j.lower), add(j.upper);
    }
  }
  const std::string& bytes() const { return bytes_; }

  // The field visitor's calls (visit_fields): each field's value, its name and range left out.
  void number(const char*, double v, double, double) { add(v); }
  void integer(const char*, int v, int, int) { add(v); }
  void flag(const char*, bool v) { add(v); }

 private:
  template <class T>
  void add(const T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    } else {
      for (Eigen::Index i = 0; i < v.size(); ++i) add(static_cast<double>(v.data()[i]));
    }
  }
  std::string bytes_;
};

}  // namespace

std::string settle_key(const SimSetup& setup) {
  return SettleKey(setup).bytes();
}

std::unique_ptr<BulletRobot> settled_robot(const SimSetup& setup) {
  static std::mutex mutex;
  static std::map<std::string, BulletRobot::Snapshot> cache;
  const TrialParams& p = setup.trial;
  auto robot = std::make_unique<BulletRobot>(setup.model, setup.servo, setup.physics, p.control_rate);
  const std::string key = settle_key(setup);
  {
    std::lock_guard lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) {
      robot->restore(it->second);
      return robot;
    }
  }
  // Rest: the zero pose until the robot stands still on its feet; then, like every later call,
  // continue from the restored state so that the first call is no different.
  BulletRobot settler(setup.model, setup.servo, setup.physics, p.control_rate);
  const auto settle_ticks = static_cast<long>(std::lround(p.settle_time * p.control_rate));
  const robot::JointTargets zero_pose = robot::zero_targets(setup.model.joint_count());
  for (long t = 0; t < settle_ticks; ++t) settler.write(zero_pose);
  const BulletRobot::Snapshot settled = settler.save();
  robot->restore(settled);
  std::lock_guard lock(mutex);
  if (cache.size() >= 16) cache.clear();  // a process rarely sees more than a few setups
  cache.emplace(key, settled);
  return robot;
}

TrialResult run_trial(const SimSetup& setup, const Controller& controller) {
  const std::unique_ptr<BulletRobot> robot = settled_robot(setup);
  InProcessRobot in_process(*robot, setup.trial.control_rate);
  TrialResult r = run_trial(in_process, setup.trial, controller);
  r.max_foot_penetration = robot->max_foot_penetration();
  r.solver_rows = robot->solver_rows();
  r.state_hash = robot->state_hash();
  return r;
}

}  // namespace taugait::sim
