// Settings of the simulator: the AX-12A model (configs/robot/ax12a.yaml), Bullet
// (configs/sim/bullet.yaml) and the trial with its fitness (configs/sim/trial.yaml). Every
// loader refuses unknown keys and out-of-range values, naming them (config::ConfigError).
#pragma once

#include <concepts>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace taugait::sim {

struct ServoParams {
  double stall_torque = 1.5;    // N m
  double no_load_speed = 6.18;  // rad/s
  int compliance_margin = 1;    // units
  int compliance_slope = 32;    // units
  int punch = 32;               // of 1023
  int torque_limit = 1023;      // of 1023
  bool overload_shutdown = false;
  double overload_torque = 1.2, overload_time = 1.0;
  double ambient_temperature = 30, heating = 6.0, cooling_time = 60;
};

struct PhysicsParams {
  int substeps = 3;
  int solver_iterations = 10;
  double erp = 0.2, contact_erp = 0.1, friction_erp = 0.2;
  double linear_slop = 1e-5, residual_threshold = 1e-7;
  double gravity = 9.81;
  double ground_friction = 1.0, foot_friction = 0.7, link_friction = 0.5, restitution = 0;
  double link_damping = 0;
  bool self_collision = false;
  double collision_margin = 0.001;
  double spawn_clearance = 0.002;
  double max_joint_velocity = 20;
};

// The fields of ServoParams and PhysicsParams, each listed once (config/field_visitor.hpp): the
// loaders, the settled-state cache key and writers visit these lists.
template <class Visitor, class P>
requires std::same_as<std::remove_const_t<P>, ServoParams>
void visit_fields(Visitor& v, P& p) {
  v.number("stall_torque", p.stall_torque, 0.01, 100);
  v.number("no_load_speed", p.no_load_speed, 0.01, 100);
  v.integer("compliance_margin", p.compliance_margin, 0, 255);
  v.integer("compliance_slope", p.compliance_slope, 1, 254);
  v.integer("punch", p.punch, 0, 1023);
  v.integer("torque_limit", p.torque_limit, 0, 1023);
  v.flag("overload_shutdown", p.overload_shutdown);
  v.number("overload_torque", p.overload_torque, 0, 100);
  v.number("overload_time", p.overload_time, 0, 1000);
  v.number("ambient_temperature", p.ambient_temperature, -40, 100);
  v.number("heating", p.heating, 0, 1000);
  v.number("cooling_time", p.cooling_time, 0.001, 1e6);
}

template <class Visitor, class P>
requires std::same_as<std::remove_const_t<P>, PhysicsParams>
void visit_fields(Visitor& v, P& p) {
  v.integer("substeps", p.substeps, 1, 100);
  v.integer("solver_iterations", p.solver_iterations, 1, 1000);
  v.number("erp", p.erp, 0, 1);
  v.number("contact_erp", p.contact_erp, 0, 1);
  v.number("friction_erp", p.friction_erp, 0, 1);
  v.number("linear_slop", p.linear_slop, 0, 0.1);
  v.number("residual_threshold", p.residual_threshold, 0, 1);
  v.number("gravity", p.gravity, 0, 100);
  v.number("ground_friction", p.ground_friction, 0, 10);
  v.number("foot_friction", p.foot_friction, 0, 10);
  v.number("link_friction", p.link_friction, 0, 10);
  v.number("restitution", p.restitution, 0, 1);
  v.number("link_damping", p.link_damping, 0, 10);
  v.flag("self_collision", p.self_collision);
  v.number("collision_margin", p.collision_margin, 0, 0.1);
  v.number("spawn_clearance", p.spawn_clearance, 0, 1);
  v.number("max_joint_velocity", p.max_joint_velocity, 0.1, 1000);
}

// A member added to ServoParams or PhysicsParams must join its list above: their sizes (x86-64)
// with the fields listed.
static_assert(sizeof(ServoParams) == 80 && sizeof(PhysicsParams) == 128,
              "ServoParams or PhysicsParams changed: list the new field in its visit_fields");

enum class FallPolicy { fail, stop, ignore };
enum class FrequencySignal { commanded, measured };
// phi_i in cycles per second (the paper's text: 1.32 Hz) or in direction changes per second (the
// paper's code: target 2.64, twice the cycles, with the same sigma, so half as wide in cycles).
enum class FrequencyUnit { cycles, reversals };
// How a joint's reversals make its frequency: over the whole window (the paper), or sustained:
// the whole window's rate when its two halves hold the same number of reversals give or take one
// (a steady rhythm), else the lower half's rate, so a rhythm that rings down within the trial
// scores as its quieter half and an early transient cannot stand in for a gait.
enum class FrequencyRule { window, sustained };
// How F_d and F_m make F: the paper's min(F_d, F_m), or F_d * F_m / 10 (an uncapped F_d then
// keeps paying for distance, in proportion to how well the rhythm scores).
enum class FitnessCombination { min, product };

struct TrialParams {
  double control_rate = 160, duration = 6, settle_time = 0.5;
  double frequency_window_start = 1.0, frequency_hysteresis = 0.005118;
  FrequencySignal frequency_signal = FrequencySignal::commanded;
  FrequencyRule frequency_rule = FrequencyRule::window;
  std::vector<std::vector<int>> legs{{0, 1}, {2, 3}, {4, 5}, {6, 7}, {8}};
  double target_distance = 1.0, distance_sigma = 0.4;
  double target_frequency = 1.32, frequency_sigma = 0.7, frequency_saturation = 6.5;
  FallPolicy fall_policy = FallPolicy::fail;
  bool record_signals = false;
  // Where the paper's code differs from its text (configs/sim/trial-paper-code.yaml sets these):
  FrequencyUnit frequency_unit = FrequencyUnit::cycles;
  int command_averaging = 1;         // motors get the mean of this many ticks, held as long (code: 4 = 40 Hz)
  double distance_window_start = 0;  // s: distance measured from here (code: 1 s)
  bool still_leg_fails = false;      // a leg whose joints never reverse scores F = 0 (code: yes)
  // Beyond the paper (the `uncapped` experiment): F_d = 10 d / target_distance past the target
  // instead of saturating at 10, combined by product (min would still cap F at F_m <= 10).
  bool distance_cap = true;
  FitnessCombination combine = FitnessCombination::min;
  // Ticks between the controller's command and the motors (a slower link; experiment robustness).
  int command_latency_ticks = 0;
};

// TrialParams' fields, listed once (config/field_visitor.hpp; visitors also call choice and
// index_lists). The loader checks what spans fields (windows before the trial's end, distance_cap
// with combine) after the visit.
template <class Visitor, class P>
requires std::same_as<std::remove_const_t<P>, TrialParams>
void visit_fields(Visitor& v, P& p) {
  static const std::map<std::string, FrequencySignal> signals{{"commanded", FrequencySignal::commanded},
                                                              {"measured", FrequencySignal::measured}};
  static const std::map<std::string, FrequencyRule> rules{{"window", FrequencyRule::window},
                                                          {"sustained", FrequencyRule::sustained}};
  static const std::map<std::string, FallPolicy> falls{
      {"fail", FallPolicy::fail}, {"stop", FallPolicy::stop}, {"ignore", FallPolicy::ignore}};
  static const std::map<std::string, FrequencyUnit> units{{"cycles", FrequencyUnit::cycles},
                                                          {"reversals", FrequencyUnit::reversals}};
  static const std::map<std::string, FitnessCombination> combinations{{"min", FitnessCombination::min},
                                                                      {"product", FitnessCombination::product}};
  v.number("control_rate", p.control_rate, 1, 10000);
  v.number("duration", p.duration, 0.01, 3600);
  v.number("settle_time", p.settle_time, 0, 60);
  v.number("frequency_window_start", p.frequency_window_start, 0, 3600);
  v.number("frequency_hysteresis", p.frequency_hysteresis, 0, 1);
  v.choice("frequency_signal", p.frequency_signal, signals);
  v.choice("frequency_rule", p.frequency_rule, rules);
  v.index_lists("legs", p.legs, 31);  // joint indices 0..31 (robot::kMaxJoints); load_sim_setup checks the robot's
  v.number("target_distance", p.target_distance, 1e-6, 1e6);
  v.number("distance_sigma", p.distance_sigma, 1e-6, 1e6);
  v.number("target_frequency", p.target_frequency, 0, 1e3);
  v.number("frequency_sigma", p.frequency_sigma, 1e-6, 1e3);
  v.number("frequency_saturation", p.frequency_saturation, 0, 10);
  v.choice("fall_policy", p.fall_policy, falls);
  v.flag("record_signals", p.record_signals);
  v.choice("frequency_unit", p.frequency_unit, units);
  v.integer("command_averaging", p.command_averaging, 1, 64);
  v.number("distance_window_start", p.distance_window_start, 0, 3600);
  v.flag("still_leg_fails", p.still_leg_fails);
  v.flag("distance_cap", p.distance_cap);
  v.integer("command_latency_ticks", p.command_latency_ticks, 0, 64);
  v.choice("combine", p.combine, combinations);
}

// The largest F a trial can honestly score: 10, or for an uncapped distance the F of 100 m (no
// Quadratot walks that far in a trial); a worker's result above it is implausible.
double max_plausible_fitness(const TrialParams& p);

ServoParams load_servo_params(const std::string& path);
PhysicsParams load_physics_params(const std::string& path);
// `p` stepped `substeps` times per tick with the same contact law: Baumgarte correction removes
// `erp` of an error per step, so the error-reduction parameters are scaled by old/new substeps
// (capped at 1) to keep erp/dt. A finer integration of the same physics, not another physics.
PhysicsParams at_substeps(const PhysicsParams& p, int substeps);
TrialParams load_trial_params(const std::string& path);
TrialParams parse_trial_params(const std::string& yaml, const std::string& origin);
// A robot's legs file (robots/<name>/legs.yaml): `legs`, the joints of each leg for F_m, and
// nothing else. BadInput naming the file when it is missing or empty.
std::vector<std::vector<int>> load_legs(const std::string& path);

}  // namespace taugait::sim
