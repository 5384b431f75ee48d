// What it takes to turn a CPPN genome into a walking attempt: the method (HyperNEAT or
// tau-HyperNEAT), the substrate layout, the simulator set-up and the joint ranges from the URDF.
// The evaluation is a pure function of (genome, setup): it can run in any process, in any order.
#pragma once

#include <string>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/gait/gait_controller.hpp>
#include <taugait/gait/score.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::gait {

struct GaitSetup {
  evolution::Method method = evolution::Method::tau_hyperneat;
  evolution::SubstrateLayout layout;
  sim::SimSetup sim;
};

// Loads configs/substrate/quadratot.yaml and the simulator configs from `config_dir`
// (default: the built-in configs/, or $TAUGAIT_CONFIG_DIR).
GaitSetup load_gait_setup(evolution::Method method, const std::string& config_dir = "");

// The URDF's joint limits, in the robot's joint order.
std::vector<JointRange> joint_ranges(const sim::RobotModel& model);

// A controller's targets as the robot seam's values; BadInput when their count is not the robot's
// `joints` ("the substrate drives 18 joints; the robot has 9").
robot::JointArray seam_targets(const std::vector<double>& targets, std::size_t joints);

// The substrate controller a genome decodes into (BadInput for a malformed genome).
GaitController make_controller(const evolution::Genome& genome, const GaitSetup& setup);

// One trial of the genome's gait in a fresh simulated world.
sim::TrialResult run_gait_trial(const evolution::Genome& genome, const GaitSetup& setup, bool record_signals = false);
// The same for a decoded substrate (run_gait_trial decodes, then runs this): for substrates
// changed after decoding, such as a delay ablation's.
sim::TrialResult run_substrate_trial(const evolution::SubstrateSpec& spec, const GaitSetup& setup,
                                     bool record_signals = false);

// The evaluator the evolution core sees: each genome's trial as an Outcome of its Score
// (score.hpp: F and the parts in score_parts() order).
evolution::GenomeEvaluator gait_evaluator(GaitSetup setup);

}  // namespace taugait::gait
