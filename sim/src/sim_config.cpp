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
  config::ReadFields read{r};
  visit_fields(read, p);
  r.finish();
  if (!p.distance_cap && p.combine == FitnessCombination::min)
    r.fail("distance_cap", "false needs 'combine: product' (with min, F stays capped at F_m <= 10)");
  if (p.frequency_window_start >= p.duration) r.fail("frequency_window_start", "must be before the end of the trial");
  if (p.distance_window_start >= p.duration) r.fail("distance_window_start", "must be before the end of the trial");
  return p;
}

std::vector<std::vector<int>> load_legs(const std::string& path) {
  FieldReader r(config::load_file(path), path);
  std::vector<std::vector<int>> legs;
  config::ReadFields read{r};
  read.index_lists("legs", legs, 31);  // as trial.yaml's; load_sim_setup checks the robot's joints
  r.finish();
  if (legs.empty()) r.fail("legs", "is missing or empty: the robot's legs for F_m, e.g. [[0, 1, 2], [3, 4, 5]]");
  return legs;
}

double max_plausible_fitness(const TrialParams& p) {
  return p.distance_cap ? 10.0 : 10.0 * 100.0 / p.target_distance;
}

TrialParams load_trial_params(const std::string& path) {
  const YAML::Node n = config::load_file(path);
  return parse_trial_params(YAML::Dump(n), path);
}

}  // namespace taugait::sim
