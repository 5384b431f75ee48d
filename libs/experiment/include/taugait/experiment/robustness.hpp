// How much of its fitness an evolved gait keeps on a robot that is not quite the simulated one:
// every run's champion and the best genomes of its final population, replayed under the same
// seeded set of perturbations (friction, link masses, servo torque, command latency, a finer
// physics step). The sim-to-real question the seed paper does not ask.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <taugait/experiment/study.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::experiment {

struct Perturbation {
  double friction = 1;            // factor on the ground's, the feet's and the links' friction
  std::vector<double> link_mass;  // factor per link on its mass and inertia (empty: all 1)
  double torque = 1;              // factor on the servos' stall torque
  int latency_ticks = 0;          // ticks from the controller's command to the motors
  int substeps = 0;               // physics steps per control tick (0: the nominal setting), erp/dt kept
};

struct PerturbationRanges {
  double friction = 0.3;      // friction x U[1 - f, 1 + f]
  double mass = 0.1;          // each link's mass x U[1 - m, 1 + m]
  double torque_drop = 0.2;   // stall torque x U[1 - t, 1]
  int max_latency_ticks = 2;  // latency uniform in 0..max
  int fine_substeps = 6;      // every other perturbation steps the physics this often (960 Hz at 160 Hz)
};

// `count` perturbations drawn from `seed`: the same seed gives the same set, in any process.
std::vector<Perturbation> draw_perturbations(std::size_t count, std::size_t links, std::uint64_t seed,
                                             const PerturbationRanges& ranges = {});
// The nominal set-up with `p` applied (a default Perturbation leaves it unchanged).
sim::SimSetup perturbed(const sim::SimSetup& nominal, const Perturbation& p);

struct RobustnessOptions {
  std::size_t perturbations = 100;
  std::size_t top = 10;  // best genomes of each run's final population, besides its champion
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: one per core
};

struct GenomeRobustness {
  StudyRun run;
  std::string kind;  // "champion" or "top <rank>"
  std::uint64_t genome_id = 0;
  double nominal = 0;             // F in the nominal simulator
  std::vector<double> perturbed;  // F under each perturbation, in draw order
  // Measured for a study whose primary endpoint is robust_top10 only (NaN otherwise): F in the
  // nominal simulator at the fine physics (PerturbationRanges::fine_substeps, erp/dt kept), and
  // the hips' commanded amplitude in the second half of the frequency window (late_hip_amplitude).
  double fine_nominal = std::numeric_limits<double>::quiet_NaN();
  double late_hip_amplitude = std::numeric_limits<double>::quiet_NaN();
  double kept() const;            // mean of perturbed / nominal (0 when nominal is 0)
  double perturbed_mean() const;  // mean of perturbed (0 when there is none)
};

struct StudyRobustness {
  StudyPlan plan;
  RobustnessOptions options;
  std::vector<Perturbation> perturbations;
  int study_substeps = 0;                 // the study's own physics steps per tick
  std::vector<GenomeRobustness> genomes;  // per finished run: its champion, then its top genomes
  std::vector<std::string> left_out;      // "<run>: why" for every run not assessed (unfinished, no checkpoint)
  std::string source_commit;              // the replaying binary's commit, for the report (empty: not said)
};

// robust_top10's genome rule: F >= kRobustFitness in at least kRobustShare of the perturbations.
inline constexpr double kRobustFitness = 5.0, kRobustShare = 0.9;
bool robust(const GenomeRobustness& g);
// Per run, the share of its top genomes (not the champion) that are robust: the robust_top10
// endpoint when the run has 10. Keyed by (method, run index).
std::map<std::pair<std::string, std::uint32_t>, double> robust_share(const StudyRobustness& r);

// The largest half peak-to-peak, over the hip joints (names ending in "_hip"), of the commanded
// positions in the second half of the frequency window, from `window_start` (s after the trial's
// start) to the last tick: a rhythm that has died has none left there.
double late_hip_amplitude(const sim::TrialSignals& signals, double window_start, const sim::RobotModel& model);
// A genome sustains a gait when its hips still swing this far (rad) in the window's second half.
inline constexpr double kSustainedHipAmplitude = 0.05;

// Replays the champions and the final populations' best genomes of every finished run, writes
// <study>/robustness/{perturbations,robustness}.csv and returns what it measured.
StudyRobustness assess_robustness(const std::filesystem::path& study_dir, const RobustnessOptions& options);
// <study>/robustness/report.md: per method the fraction of F kept, with the rank test and effect
// sizes between the study's two methods.
std::filesystem::path write_robustness_report(const std::filesystem::path& study_dir, const StudyRobustness& r);

}  // namespace taugait::experiment
