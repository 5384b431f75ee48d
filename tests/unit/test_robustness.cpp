// The robustness perturbations: seeded and within their stated ranges, applied to the set-up as
// stated, and the identity perturbation changes nothing (bit for bit).
#include <gtest/gtest.h>

#include <taugait/experiment/robustness.hpp>
#include <taugait/sim/trial.hpp>

#include "sine_gait.hpp"

using namespace taugait;
using experiment::kSustainedHipAmplitude;
using experiment::late_hip_amplitude;
using experiment::Perturbation;

namespace {
const sim::SimSetup& nominal() {
  static const sim::SimSetup s = sim::load_sim_setup(std::string(TAUGAIT_SOURCE_DIR) + "/configs");
  return s;
}
}  // namespace

TEST(Robustness, PerturbationsAreSeededAndWithinTheirRanges) {
  const auto a = experiment::draw_perturbations(200, 10, 7), b = experiment::draw_perturbations(200, 10, 7);
  ASSERT_EQ(a.size(), 200u);
  std::array<int, 3> latencies{};
  int fine = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Perturbation& p = a[i];
    EXPECT_EQ(p.friction, b[i].friction);
    EXPECT_EQ(p.link_mass, b[i].link_mass);
    EXPECT_GE(p.friction, 0.7);
    EXPECT_LE(p.friction, 1.3);
    ASSERT_EQ(p.link_mass.size(), 10u);
    for (double m : p.link_mass) EXPECT_TRUE(m >= 0.9 && m <= 1.1) << m;
    EXPECT_TRUE(p.torque >= 0.8 && p.torque <= 1.0) << p.torque;
    ASSERT_TRUE(p.latency_ticks >= 0 && p.latency_ticks <= 2);
    ++latencies[static_cast<std::size_t>(p.latency_ticks)];
    fine += p.substeps == 6;
  }
  for (int n : latencies) EXPECT_GT(n, 40);  // each of 0, 1, 2 ticks drawn often
  EXPECT_EQ(fine, 100);                      // every other one at 960 Hz
  EXPECT_NE(experiment::draw_perturbations(1, 10, 8)[0].friction, a[0].friction);
}

TEST(Robustness, APerturbationChangesWhatItSaysAndTheIdentityNothing) {
  const sim::SimSetup& s = nominal();
  Perturbation p;
  p.friction = 1.25;
  p.link_mass.assign(s.model.links.size(), 1.0);
  p.link_mass[0] = 0.9;
  p.torque = 0.8;
  p.latency_ticks = 2;
  p.substeps = 6;
  const sim::SimSetup q = experiment::perturbed(s, p);
  EXPECT_DOUBLE_EQ(q.physics.ground_friction, 1.25 * s.physics.ground_friction);
  EXPECT_DOUBLE_EQ(q.physics.foot_friction, 1.25 * s.physics.foot_friction);
  EXPECT_DOUBLE_EQ(q.model.links[0].mass, 0.9 * s.model.links[0].mass);
  EXPECT_TRUE(q.model.links[0].inertia.isApprox(0.9 * s.model.links[0].inertia));
  EXPECT_EQ(q.model.links[1].mass, s.model.links[1].mass);
  EXPECT_DOUBLE_EQ(q.servo.stall_torque, 0.8 * s.servo.stall_torque);
  EXPECT_EQ(q.trial.command_latency_ticks, 2);
  EXPECT_EQ(q.physics.substeps, 6);
  // The same correction per second at the finer step: the same contact law.
  EXPECT_DOUBLE_EQ(q.physics.contact_erp * 6, s.physics.contact_erp * s.physics.substeps);
  EXPECT_DOUBLE_EQ(q.physics.erp * 6, s.physics.erp * s.physics.substeps);
  // The identity: the same trial, bit for bit; a real perturbation: another one.
  const auto same = sim::run_trial(experiment::perturbed(s, Perturbation{}), taugait::test::sine_gait(0.5, 1.32));
  EXPECT_EQ(same.state_hash, sim::run_trial(s, taugait::test::sine_gait(0.5, 1.32)).state_hash);
  EXPECT_NE(sim::run_trial(q, taugait::test::sine_gait(0.5, 1.32)).state_hash, same.state_hash);
}

TEST(Robustness, KeptIsRelativeToTheNominalAndThePerturbedMeanIsNot) {
  experiment::GenomeRobustness still, walking;
  still.nominal = 1.7;
  still.perturbed = {1.7, 0.85};
  walking.nominal = 10;
  walking.perturbed = {10, 2};
  EXPECT_DOUBLE_EQ(still.kept(), 0.75);
  EXPECT_DOUBLE_EQ(walking.kept(), 0.6);  // keeps less of its F...
  EXPECT_DOUBLE_EQ(still.perturbed_mean(), 1.275);
  EXPECT_DOUBLE_EQ(walking.perturbed_mean(), 6.0);  // ...but has far more left
  EXPECT_EQ(experiment::GenomeRobustness{}.perturbed_mean(), 0.0);
}

TEST(Robustness, ARobustGenomeKeepsFAtLeastFiveInNinetyOfAHundredAndTheShareIsPerRun) {
  auto genome = [](const std::string& method, std::uint32_t run, const std::string& kind, int above) {
    experiment::GenomeRobustness g;
    g.run.method = method;
    g.run.index = run;
    g.kind = kind;
    g.perturbed.assign(100, 4.99);
    for (int i = 0; i < above; ++i) g.perturbed[i] = 5.0;
    return g;
  };
  EXPECT_TRUE(experiment::robust(genome("m", 1, "top 1", 90)));
  EXPECT_FALSE(experiment::robust(genome("m", 1, "top 1", 89)));
  EXPECT_FALSE(experiment::robust(experiment::GenomeRobustness{}));  // nothing replayed: not robust
  experiment::StudyRobustness r;
  r.genomes = {genome("tau-hyperneat", 1, "champion", 100), genome("tau-hyperneat", 1, "top 1", 95),
               genome("tau-hyperneat", 1, "top 2", 10),     genome("hyperneat", 1, "champion", 0),
               genome("hyperneat", 1, "top 1", 0),          genome("hyperneat", 2, "top 1", 100)};
  const auto share = experiment::robust_share(r);
  ASSERT_EQ(share.size(), 3u);
  EXPECT_EQ(share.at({"tau-hyperneat", 1}), 0.5);  // the champion does not count
  EXPECT_EQ(share.at({"hyperneat", 1}), 0.0);
  EXPECT_EQ(share.at({"hyperneat", 2}), 1.0);
}

// The secondary endpoint's amplitude: the hips' largest half peak-to-peak command after the
// window's midpoint only, so a gait that rang down before it has none; knees do not count.
TEST(Robustness, TheLateHipAmplitudeSeesOnlyTheHipsInTheWindowsSecondHalf) {
  const sim::RobotModel model =
      sim::load_robot_model(std::string(TAUGAIT_SOURCE_DIR) + "/configs/robot/quadratot.urdf");
  std::size_t hip = model.joints.size(), knee = model.joints.size();
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].name.ends_with("_hip") && hip == model.joints.size()) hip = j;
    if (!model.joints[j].name.ends_with("_hip") && knee == model.joints.size()) knee = j;
  }
  ASSERT_LT(hip, model.joints.size());
  ASSERT_LT(knee, model.joints.size());
  sim::TrialSignals s;
  for (int t = 0; t <= 600; ++t) {  // 6 s at 100 Hz; window from 1 s, so its midpoint is 3.5 s
    const double time = t / 100.0;
    robot::JointArray c(robot::kQuadratotJoints);
    c[hip] = time < 3.5 ? 0.4 * std::sin(8 * time) : 0.02 * std::sin(8 * time);  // rings down at 3.5 s
    c[knee] = 0.5 * std::sin(8 * time);                                          // a knee keeps swinging
    s.time.push_back(time);
    s.command.push_back(c);
  }
  EXPECT_NEAR(late_hip_amplitude(s, 1.0, model), 0.02, 1e-3);
  EXPECT_LT(late_hip_amplitude(s, 1.0, model), kSustainedHipAmplitude);
  for (std::size_t k = 0; k < s.command.size(); ++k)
    s.command[k][hip] = 0.3 * std::sin(8 * static_cast<double>(k) / 100.0);
  EXPECT_NEAR(late_hip_amplitude(s, 1.0, model), 0.3, 2e-3);
  EXPECT_EQ(late_hip_amplitude(sim::TrialSignals{}, 1.0, model), 0);
}
