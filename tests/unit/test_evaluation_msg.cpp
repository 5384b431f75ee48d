// The one conversion of a score to the wire and back: what a worker sends is what the service's
// own evaluator would have given, field for field.
#include <gtest/gtest.h>

#include <taugait/gait/evaluation_msg.hpp>
#include <taugait/gait/score.hpp>

using namespace taugait;

namespace {
gait::Score sample() {
  gait::Score s;
  s.fitness = 3.25;
  s.fitness_distance = 3.25;
  s.fitness_frequency = 9.5;
  s.distance = 0.71;
  s.leg_frequency = {1.1, 1.2, 1.3, 1.4, 0.25};
  s.fell = true;
  return s;
}
}  // namespace

TEST(EvaluationMsg, AScoreCrossesTheWireUnchanged) {
  const gait::Score s = sample();
  msg::EvaluationResult r;
  gait::put_score(r, s);
  EXPECT_EQ(gait::score_of(r), s);
  const evolution::Outcome local = gait::to_outcome(s), remote = gait::outcome_of(r);
  EXPECT_EQ(remote.fitness, local.fitness);
  EXPECT_EQ(remote.metrics, local.metrics);
  EXPECT_EQ(gait::score_of(remote), s);
  // An error result scores 0 and keeps its reason.
  r.error("no substrate");
  EXPECT_EQ(gait::outcome_of(r).fitness, 0.0);
  EXPECT_EQ(gait::outcome_of(r).error, "no substrate");
  EXPECT_EQ(gait::score_of(gait::outcome_of(r)), gait::Score{});
}

TEST(EvaluationMsg, AChampionMessageCarriesTheScoresFitnessParts) {
  msg::Champion c;
  gait::put_score(c, sample());
  EXPECT_EQ(c.fitness(), 3.25);
  EXPECT_EQ(c.fitness_distance(), 3.25);
  EXPECT_EQ(c.fitness_frequency(), 9.5);
  EXPECT_EQ(c.distance(), 0.71);
}
