#include <taugait/sim/sim_config.hpp>

#include <algorithm>
#include <cstdlib>

#include <taugait/config/data_dir.hpp>
#include <taugait/config/field_reader.hpp>
#include <taugait/config/field_visitor.hpp>

namespace taugait::sim {

using config::FieldReader;

ServoParams load_servo_params(const std::string& path) {
  FieldReader r(config::load_file(path), path);
  ServoParams p;
  config::ReadFields read{r};
  visit_fields(read, p);
  r.finish();
  return p;
}

PhysicsParams load_physics_params(const std::string& path) {
  FieldReader r(config::load_file(path), path);
  PhysicsParams p;
  config::ReadFields read{r};
  visit_fields(read, p);
  r.finish();
  return p;
}

PhysicsParams at_substeps(const PhysicsParams& base, int substeps) {
  PhysicsParams p = base;
  p.substeps = substeps;
  const double k = static_cast<double>(base.substeps) / substeps;
  p.erp = std::min(1.0, base.erp * k);
  p.contact_erp = std::min(1.0, base.contact_erp * k);
  p.friction_erp = std::min(1.0, base.friction_erp * k);
  return p;
}

TrialParams parse_trial_params(const std::string& yaml, const std::string& origin) {
  FieldReader r(config::load_text(yaml, origin), origin);
  TrialParams p;
  p.control_rate = r.number("control_rate", p.control_rate, 1, 10000);
  p.duration = r.number("duration", p.duration, 0.01, 3600);
  p.settle_time = r.number("settle_time", p.settle_time, 0, 60);
  p.frequency_window_start = r.number("frequency_window_start", p.frequency_window_start, 0, 3600);
  p.frequency_hysteresis = r.number("frequency_hysteresis", p.frequency_hysteresis, 0, 1);
  p.frequency_signal =
      r.choice<FrequencySignal>("frequency_signal", p.frequency_signal,
                                {{"commanded", FrequencySignal::commanded}, {"measured", FrequencySignal::measured}});
  p.frequency_rule = r.choice<FrequencyRule>(
      "frequency_rule", p.frequency_rule, {{"window", FrequencyRule::window}, {"sustained", FrequencyRule::sustained}});
  if (auto legs = r.node("legs")) {
    if (!legs.IsSequence() || legs.size() == 0) r.fail("legs", "expected a list of joint lists");
    p.legs.clear();
    for (const auto& leg : legs) {
      if (!leg.IsSequence() || leg.size() == 0) r.fail("legs", "each leg is a non-empty list of joint indices");
      std::vector<int> joints;
      for (const auto& j : leg) {
        int v = -1;
        try {
          v = j.IsScalar() ? j.as<int>() : -1;
        } catch (const YAML::Exception&) {
          r.fail("legs", "joint index '" + j.Scalar() + "' is not an integer");
        }
        if (v < 0 || v > 8) r.fail("legs", "joint index " + std::to_string(v) + " is outside 0..8");
        joints.push_back(v);
      }
      p.legs.push_back(joints);
    }
  }
  p.target_distance = r.number("target_distance", p.target_distance, 1e-6, 1e6);
  p.distance_sigma = r.number("distance_sigma", p.distance_sigma, 1e-6, 1e6);
  p.target_frequency = r.number("target_frequency", p.target_frequency, 0, 1e3);
  p.frequency_sigma = r.number("frequency_sigma", p.frequency_sigma, 1e-6, 1e3);
  p.frequency_saturation = r.number("frequency_saturation", p.frequency_saturation, 0, 10);
  p.fall_policy =
      r.choice<FallPolicy>("fall_policy", p.fall_policy,
                           {{"fail", FallPolicy::fail}, {"stop", FallPolicy::stop}, {"ignore", FallPolicy::ignore}});
  p.record_signals = r.flag("record_signals", p.record_signals);
  p.frequency_unit = r.choice<FrequencyUnit>(
      "frequency_unit", p.frequency_unit, {{"cycles", FrequencyUnit::cycles}, {"reversals", FrequencyUnit::reversals}});
  p.command_averaging = r.integer("command_averaging", p.command_averaging, 1, 64);
  p.distance_window_start = r.number("distance_window_start", p.distance_window_start, 0, 3600);
  p.still_leg_fails = r.flag("still_leg_fails", p.still_leg_fails);
  p.distance_cap = r.flag("distance_cap", p.distance_cap);
  p.command_latency_ticks = r.integer("command_latency_ticks", p.command_latency_ticks, 0, 64);
  p.combine = r.choice<FitnessCombination>(
      "combine", p.combine, {{"min", FitnessCombination::min}, {"product", FitnessCombination::product}});
  r.finish();
  if (!p.distance_cap && p.combine == FitnessCombination::min)
    r.fail("distance_cap", "false needs 'combine: product' (with min, F stays capped at F_m <= 10)");
  if (p.frequency_window_start >= p.duration) r.fail("frequency_window_start", "must be before the end of the trial");
  if (p.distance_window_start >= p.duration) r.fail("distance_window_start", "must be before the end of the trial");
  return p;
}

double max_plausible_fitness(const TrialParams& p) {
  return p.distance_cap ? 10.0 : 10.0 * 100.0 / p.target_distance;
}

TrialParams load_trial_params(const std::string& path) {
  const YAML::Node n = config::load_file(path);
  return parse_trial_params(YAML::Dump(n), path);
}

std::string config_dir() {
  if (const char* d = std::getenv("TAUGAIT_CONFIG_DIR"); d && *d) return d;
  return (config::data_dir() / "configs").string();
}

}  // namespace taugait::sim
