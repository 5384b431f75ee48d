// The trial options that reproduce the paper's code where it differs from its text: frequency in
// direction changes per second, 40 Hz command averaging, distance from 1 s, a still leg failing
// the trial. Each on hand-made signals through the same TrialScorer every trial uses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <taugait/sim/command_averager.hpp>
#include <taugait/sim/sim_config.hpp>
#include <taugait/sim/trial.hpp>

using namespace taugait;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
// A trial of `ticks` at 160 Hz in which every joint follows a 1 Hz sine of 0.3 rad, except the
// joints in `still`, and the base moves +1 mm per tick in x.
sim::TrialResult score(sim::TrialParams p, long ticks, const std::vector<int>& still = {}) {
  robot::RobotState s = robot::sized_state(robot::kQuadratotJoints);
  s.base = robot::BasePose{};
  sim::TrialScorer scorer(p, s);
  for (long t = 1; t <= ticks; ++t) {
    robot::JointArray q(robot::kQuadratotJoints);
    for (std::size_t j = 0; j < q.size(); ++j)
      if (std::find(still.begin(), still.end(), static_cast<int>(j)) == still.end())
        q[j] = 0.3 * std::sin(2 * M_PI * 1.0 * static_cast<double>(t) / 160);
    s.time = static_cast<double>(t) / 160;
    s.position = q;
    s.base->position[0] = 0.001 * static_cast<double>(t);
    scorer.tick(q, s);
  }
  return scorer.finish();
}
}  // namespace

TEST(TrialOptions, FrequencyInCyclesOrInDirectionChanges) {
  sim::TrialParams p;
  const auto cycles = score(p, 960);  // 6 s of a 1 Hz sine, counted from 1 s: 10 reversals in 5 s
  EXPECT_NEAR(cycles.leg_frequency[0], 1.0, 1e-9);
  p.frequency_unit = sim::FrequencyUnit::reversals;
  const auto reversals = score(p, 960);
  EXPECT_NEAR(reversals.leg_frequency[0], 2.0, 1e-9);
  // The code's target is 2.64 reversals/s with sigma 0.7: 0.5 Hz (1 reversal/s) is 1.64 away, where
  // the text's cycles put it 0.82 away.
  p.target_frequency = 2.64;
  EXPECT_NEAR(sim::frequency_score(1.0, p), 10 * std::exp(-1.64 * 1.64 / (2 * 0.49)), 1e-12);
  p.target_frequency = 1.32;
  EXPECT_NEAR(sim::frequency_score(0.5, p), 10 * std::exp(-0.82 * 0.82 / (2 * 0.49)), 1e-12);
}

TEST(TrialOptions, DistanceFromOneSecond) {
  sim::TrialParams p;
  EXPECT_NEAR(score(p, 960).distance, 0.960, 1e-12);
  p.distance_window_start = 1.0;  // from the state after tick 160
  EXPECT_NEAR(score(p, 960).distance, 0.800, 1e-12);
}

TEST(TrialOptions, AStillLegFailsTheTrialOnlyWhenAsked) {
  sim::TrialParams p;
  const auto kept = score(p, 960, {2, 3});  // leg 1 never moves
  EXPECT_GT(kept.fitness, 0.0);
  EXPECT_EQ(kept.leg_frequency[1], 0.0);
  p.still_leg_fails = true;
  EXPECT_EQ(score(p, 960, {2, 3}).fitness, 0.0);
  EXPECT_GT(score(p, 960, {2}).fitness, 0.0);  // its knee still reverses: the leg is not still
}

// A 1.3 Hz hip rhythm through the scorer, all joints alike: amplitude a(t) (rad) at time t (s).
template <class Amplitude>
sim::TrialResult score_rhythm(const sim::TrialParams& p, Amplitude a) {
  robot::RobotState s = robot::sized_state(robot::kQuadratotJoints);
  s.base = robot::BasePose{};
  sim::TrialScorer scorer(p, s);
  for (long t = 1; t <= 960; ++t) {
    const double time = static_cast<double>(t) / 160;
    robot::JointArray q(robot::kQuadratotJoints);
    q.fill(a(time) * std::sin(2 * M_PI * 1.3 * time));
    s.time = time;
    s.position = q;
    s.base->position[0] = 0.2 * time;  // 1.2 m in 6 s: F_d = 10, F is F_m
    scorer.tick(q, s);
  }
  return scorer.finish();
}

TEST(TrialOptions, TheSustainedRuleScoresARingDownAsItsQuietHalfAndASustainedSineInFull) {
  sim::TrialParams paper;
  sim::TrialParams sustained;
  sustained.frequency_rule = sim::FrequencyRule::sustained;
  sustained.still_leg_fails = true;
  // A ring-down: 0.3 rad decaying with a 0.5 s time constant, its swings under the 5.1 mrad
  // hysteresis from about 2.4 s; under the paper's rule its swings from 1 s to then still count.
  const auto ring = [](double t) { return 0.3 * std::exp(-t / 0.5); };
  const auto ring_paper = score_rhythm(paper, ring);
  EXPECT_GT(ring_paper.leg_frequency[0], 0.0);
  const auto ring_sustained = score_rhythm(sustained, ring);
  EXPECT_EQ(ring_sustained.leg_frequency[0], 0.0);
  EXPECT_EQ(ring_sustained.fitness, 0.0);  // every leg is still in the late half
  // A sustained 1.3 Hz sine of 0.2 rad scores the same under both rules, bit for bit.
  const auto sine = [](double) { return 0.2; };
  const auto sine_paper = score_rhythm(paper, sine);
  const auto sine_sustained = score_rhythm(sustained, sine);
  EXPECT_NEAR(sine_paper.leg_frequency[0], 1.3, 0.1);
  EXPECT_EQ(sine_sustained.leg_frequency, sine_paper.leg_frequency);
  EXPECT_EQ(sine_sustained.fitness, sine_paper.fitness);
  EXPECT_GT(sine_sustained.fitness, 9.0);
  // One that rings down slowly over the window keeps the rate of its quieter, later half.
  const auto slow = [](double t) { return 0.02 * std::exp(-(t - 1) / 1.5); };  // swings under h from about 4.1 s
  const auto slow_paper = score_rhythm(paper, slow);
  const auto slow_sustained = score_rhythm(sustained, slow);
  EXPECT_LT(slow_sustained.leg_frequency[0], slow_paper.leg_frequency[0]);
  EXPECT_LT(slow_sustained.fitness, slow_paper.fitness);
}

TEST(TrialOptions, TheFrequencyRuleParsesAndABadOneIsNamed) {
  EXPECT_EQ(sim::parse_trial_params("frequency_rule: sustained\n", "t.yaml").frequency_rule,
            sim::FrequencyRule::sustained);
  EXPECT_EQ(sim::parse_trial_params("{}\n", "t.yaml").frequency_rule, sim::FrequencyRule::window);
  EXPECT_THAT([&] { sim::parse_trial_params("frequency_rule: halves\n", "t.yaml"); },
              ThrowsMessage<std::exception>(HasSubstr("'halves' is not one of sustained, window")));
}

TEST(TrialOptions, CommandAveragingHoldsTheMeanOfFourTicks) {
  sim::CommandAverager every(1), four(4);
  robot::JointArray x(robot::kQuadratotJoints);
  x[0] = 5;
  EXPECT_EQ(every.push(x)[0], 5.0);
  const double ticks[] = {1, 2, 3, 6, 10, 10, 10, 10};
  std::vector<double> out;
  for (double v : ticks) {
    x[0] = v;
    out.push_back(four.push(x)[0]);
  }
  // Zero until the first mean, (1+2+3+6)/4 = 3 held for four ticks, then 10.
  EXPECT_EQ(out, (std::vector<double>{0, 0, 0, 3, 3, 3, 3, 10}));
}

TEST(TrialOptions, TheCodesSettingsParseAndBadOnesAreNamed) {
  const auto p = sim::load_trial_params(std::string(TAUGAIT_SOURCE_DIR) + "/configs/sim/trial-paper-code.yaml");
  EXPECT_EQ(p.frequency_unit, sim::FrequencyUnit::reversals);
  EXPECT_EQ(p.command_averaging, 4);
  EXPECT_EQ(p.distance_window_start, 1.0);
  EXPECT_TRUE(p.still_leg_fails);
  EXPECT_EQ(p.target_frequency, 2.64);
  EXPECT_THAT([&] { sim::parse_trial_params("command_averaging: 0\n", "t.yaml"); },
              ThrowsMessage<std::exception>(HasSubstr("command_averaging")));
  EXPECT_THAT([&] { sim::parse_trial_params("frequency_unit: hertz\n", "t.yaml"); },
              ThrowsMessage<std::exception>(HasSubstr("'hertz' is not one of cycles, reversals")));
}

TEST(TrialOptions, AnUncappedDistanceKeepsPayingThroughTheProduct) {
  sim::TrialParams p;  // the paper: F_d saturates at 1 m, F = min(F_d, F_m)
  EXPECT_EQ(sim::distance_fitness(2.5, p), 10.0);
  EXPECT_EQ(sim::max_plausible_fitness(p), 10.0);
  p.distance_cap = false;
  p.combine = sim::FitnessCombination::product;
  EXPECT_DOUBLE_EQ(sim::distance_fitness(2.5, p), 25.0);                 // 10 per target distance
  EXPECT_DOUBLE_EQ(sim::distance_fitness(0.6, p), 10 * std::exp(-0.5));  // the Gaussian below it
  EXPECT_DOUBLE_EQ(sim::max_plausible_fitness(p), 1000.0);
  const auto r = score(p, 960);  // 0.96 m, legs at 1 Hz
  EXPECT_NEAR(r.fitness, r.fitness_distance * r.fitness_frequency / 10, 1e-12);
  p.target_distance = 0.5;  // 1.92 target distances: F_d = 19.2, no cap
  const auto far = score(p, 960);
  EXPECT_NEAR(far.fitness_distance, 19.2, 1e-9);
  EXPECT_NEAR(far.fitness, 19.2 * far.fitness_frequency / 10, 1e-9);
  EXPECT_GT(far.fitness, 10.0 * far.fitness_frequency / 10);
  EXPECT_THAT([&] { sim::parse_trial_params("distance_cap: false\n", "t.yaml"); },
              ThrowsMessage<std::exception>(HasSubstr("combine: product")))
      << "an uncapped distance under min is still capped";
  EXPECT_EQ(sim::parse_trial_params("distance_cap: false\ncombine: product\n", "t.yaml").combine,
            sim::FitnessCombination::product);
}

TEST(PhysicsAtSubsteps, AFinerStepKeepsTheCorrectionPerSecond) {
  sim::PhysicsParams p;
  p.substeps = 3, p.erp = 0.2, p.contact_erp = 0.1, p.friction_erp = 0.2;
  const auto fine = sim::at_substeps(p, 6);
  EXPECT_EQ(fine.substeps, 6);
  EXPECT_DOUBLE_EQ(fine.erp, 0.1);
  EXPECT_DOUBLE_EQ(fine.contact_erp, 0.05);
  EXPECT_DOUBLE_EQ(fine.friction_erp, 0.1);
  EXPECT_DOUBLE_EQ(sim::at_substeps(p, 1).erp, 0.6);
  EXPECT_EQ(sim::at_substeps(p, 3).contact_erp, p.contact_erp);  // the same rate: unchanged
  p.erp = 0.9;
  EXPECT_EQ(sim::at_substeps(p, 1).erp, 1.0);  // capped: more than the whole error is no correction
}
