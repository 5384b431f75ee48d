#include <taugait/gait/gait.hpp>

#include <taugait/config/config_set.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/gait/joint_roles.hpp>

namespace taugait::gait {

namespace ev = evolution;

GaitSetup load_gait_setup(ev::Method method, const std::string& config_dir) {
  const config::ConfigSet configs(config_dir);
  GaitSetup s;
  s.method = method;
  s.sim = sim::load_sim_setup(configs.root().string());
  s.layout = load_gait_substrate(configs.substrate(), s.sim.model.joint_count());
  if (s.layout.tick_rate != s.sim.trial.control_rate) {
    throw BadInput("substrate tick_rate " + std::to_string(s.layout.tick_rate) +
                   " Hz differs from the trial's control_rate " + std::to_string(s.sim.trial.control_rate) + " Hz");
  }
  return s;
}

std::vector<JointRange> joint_ranges(const sim::RobotModel& model) {
  std::vector<JointRange> r;
  for (const auto& j : model.joints) r.push_back({j.lower, j.upper});
  return r;
}

robot::JointArray seam_targets(const std::vector<double>& targets, std::size_t joints) {
  if (targets.size() != joints)
    throw BadInput("the substrate drives " + std::to_string(targets.size()) + " joints; the robot has " +
                   std::to_string(joints));
  return {targets.begin(), targets.end()};
}

GaitController make_controller(const ev::Genome& genome, const GaitSetup& setup) {
  return GaitController(ev::decode(genome, setup.method, setup.layout), setup.layout, joint_ranges(setup.sim.model));
}

sim::TrialResult run_gait_trial(const ev::Genome& genome, const GaitSetup& setup, bool record_signals) {
  return run_substrate_trial(ev::decode(genome, setup.method, setup.layout), setup, record_signals);
}

sim::TrialResult run_substrate_trial(const ev::SubstrateSpec& spec, const GaitSetup& setup, bool record_signals) {
  auto controller = std::make_shared<GaitController>(spec, setup.layout, joint_ranges(setup.sim.model));
  sim::SimSetup s = setup.sim;
  s.trial.record_signals = s.trial.record_signals || record_signals;
  const std::size_t joints = setup.sim.model.joint_count();
  return sim::run_trial(
      s, [controller, joints](const robot::RobotState&) { return seam_targets(controller->step(), joints); });
}

ev::GenomeEvaluator gait_evaluator(GaitSetup setup) {
  auto shared = std::make_shared<const GaitSetup>(std::move(setup));
  return [shared](const ev::Genome& g) { return to_outcome(score_of(run_gait_trial(g, *shared))); };
}

}  // namespace taugait::gait
