// What it takes to turn a CPPN genome into a walking attempt: the method (HyperNEAT or
// tau-HyperNEAT), the substrate layout, the simulator set-up and the joint ranges from the URDF.
// The evaluation is a pure function of (genome, setup): it can run in any process, in any order.
#pragma once

#include <string>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/gait_controller.hpp>
#include <taugait/evolution/substrate.hpp>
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

std::array<evolution::JointRange, evolution::kJoints> joint_ranges(const sim::RobotModel& model);

// The substrate controller a genome decodes into (InvalidInput for a malformed genome).
evolution::GaitController make_controller(const evolution::Genome& genome, const GaitSetup& setup);

// One trial of the genome's gait in a fresh simulated world.
sim::TrialResult run_gait_trial(const evolution::Genome& genome, const GaitSetup& setup, bool record_signals = false);
// The same for a decoded substrate (run_gait_trial decodes, then runs this): for substrates
// changed after decoding, such as a delay ablation's.
sim::TrialResult run_substrate_trial(const evolution::SubstrateSpec& spec, const GaitSetup& setup,
                                     bool record_signals = false);

// The evaluator the evolution core sees. Outcome::metrics, in this order (kMetricNames):
enum class Metric : std::size_t {
  fitness_distance,
  fitness_frequency,
  distance,
  phi_0,
  phi_1,
  phi_2,
  phi_3,
  phi_4,
  fell,
  count
};
inline constexpr std::size_t kLegMetrics = 5;  // phi_0..phi_4: the wire's msg::LEG_COUNT
inline const std::vector<std::string> kMetricNames = {
    "fitness_distance", "fitness_frequency", "distance", "phi_0", "phi_1", "phi_2", "phi_3", "phi_4", "fell"};
// A metric of an outcome; 0 when the outcome has none (an error, or another evaluator's).
double metric(const evolution::Outcome& o, Metric m);
inline Metric leg_metric(std::size_t leg) {
  return static_cast<Metric>(static_cast<std::size_t>(Metric::phi_0) + leg);
}
// InvalidInput when the trial scores more than kLegMetrics legs.
evolution::Outcome to_outcome(const sim::TrialResult& r);
evolution::GenomeEvaluator gait_evaluator(GaitSetup setup);

}  // namespace taugait::gait
