// The one conversion of a trial's score to the wire and back: what a worker sends is what the
// service's own evaluator would have given, field for field, and nothing is truncated.
#include <gtest/gtest.h>

#include <taugait/evolution/errors.hpp>
#include <taugait/gait/evaluation_msg.hpp>
#include <taugait/gait/gait.hpp>

using namespace taugait;

TEST(EvaluationMsg, AScoreCrossesTheWireUnchanged) {
  sim::TrialResult t;
  t.fitness = 3.25;
  t.fitness_distance = 3.25;
  t.fitness_frequency = 9.5;
  t.distance = 0.71;
  t.leg_frequency = {1.1, 1.2, 1.3, 1.4, 0.25};
  t.fell = true;
  msg::EvaluationResult r;
  gait::put_score(r, t);
  const evolution::Outcome local = gait::to_outcome(t), remote = gait::outcome_of(r);
  EXPECT_EQ(remote.fitness, local.fitness);
  EXPECT_EQ(remote.metrics, local.metrics);
  EXPECT_EQ(gait::metric(remote, gait::Metric::fitness_frequency), 9.5);
  EXPECT_EQ(gait::metric(remote, gait::leg_metric(4)), 0.25);
  EXPECT_EQ(gait::metric(remote, gait::Metric::fell), 1.0);
  EXPECT_EQ(remote.metrics.size(), gait::kMetricNames.size());
  // An error result scores 0 and keeps its reason.
  r.error("no substrate");
  EXPECT_EQ(gait::outcome_of(r).fitness, 0.0);
  EXPECT_EQ(gait::outcome_of(r).error, "no substrate");
  // Fewer legs leave zeros; more than the wire carries are refused, not cut.
  t.leg_frequency = {1.0, 2.0};
  msg::EvaluationResult fewer;
  gait::put_score(fewer, t);
  EXPECT_EQ(fewer.leg_frequency()[1], 2.0);
  EXPECT_EQ(fewer.leg_frequency()[2], 0.0);
  t.leg_frequency.assign(6, 1.0);
  EXPECT_THROW(gait::put_score(fewer, t), evolution::InvalidInput);
  EXPECT_THROW(gait::to_outcome(t), evolution::InvalidInput);
}
