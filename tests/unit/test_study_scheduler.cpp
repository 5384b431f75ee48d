#include <taugait/experiment/study_scheduler.hpp>

#include <gtest/gtest.h>

using taugait::experiment::StudyRun;
using taugait::experiment::StudyScheduler;

namespace {

std::vector<StudyRun> plan(int runs) {
  std::vector<StudyRun> v;
  for (const char* m : {"hyperneat", "tau-hyperneat"})
    for (int i = 1; i <= runs; ++i) v.push_back({m, static_cast<std::uint32_t>(i), static_cast<std::uint64_t>(i), {}});
  return v;
}

std::vector<std::string> ids(const std::vector<StudyRun>& v) {
  std::vector<std::string> out;
  for (const auto& r : v) out.push_back(r.id());
  return out;
}

}  // namespace

TEST(StudyScheduler, RunsStartInIndexOrderAcrossMethodsAtMostParallelAtOnce) {
  StudyScheduler s(plan(3), {}, 100, 2);
  EXPECT_EQ(s.runs_to_evolve(), 6u);
  EXPECT_EQ(ids(s.start()), (std::vector<std::string>{"hyperneat-1", "tau-hyperneat-1"}));
  EXPECT_TRUE(s.start().empty()) << "two are running";
  s.exited("tau-hyperneat-1", 0, 100);
  EXPECT_EQ(ids(s.start()), (std::vector<std::string>{"hyperneat-2"}));
  s.exited("hyperneat-1", 0, 100);
  s.exited("hyperneat-2", 0, 100);
  EXPECT_EQ(ids(s.start()), (std::vector<std::string>{"tau-hyperneat-2", "hyperneat-3"}));
  s.exited("tau-hyperneat-2", 0, 100);
  s.exited("hyperneat-3", 0, 100);
  EXPECT_FALSE(s.done());
  EXPECT_EQ(ids(s.start()), (std::vector<std::string>{"tau-hyperneat-3"}));
  s.exited("tau-hyperneat-3", 0, 100);
  EXPECT_TRUE(s.done());
  EXPECT_EQ(s.failed(), 0);
  EXPECT_EQ(s.finished_generations(), s.total_generations());
}

TEST(StudyScheduler, AResumedStudyStartsOnlyTheUnfinishedRunsAndCountsFromWhereTheyWere) {
  StudyScheduler s(plan(2), {{"hyperneat-1", 100}, {"tau-hyperneat-1", 100}, {"hyperneat-2", 44}}, 100, 2);
  EXPECT_EQ(s.runs_to_evolve(), 2u);
  EXPECT_DOUBLE_EQ(s.finished_generations(), 244);
  EXPECT_EQ(ids(s.start()), (std::vector<std::string>{"hyperneat-2", "tau-hyperneat-2"}));
  EXPECT_TRUE(s.progress("hyperneat-2", 45));
  EXPECT_FALSE(s.progress("hyperneat-2", 45)) << "a repeated report is no news";
  EXPECT_FALSE(s.progress("hyperneat-2", 30)) << "progress never goes back";
  EXPECT_FALSE(s.progress("paper-run-of-someone-else", 3));
  EXPECT_TRUE(s.progress("tau-hyperneat-2", 2));
  EXPECT_EQ(s.generations_this_session(), 3u);
  // The directory is the truth: a run that exits having finished more than was reported counts it.
  s.exited("hyperneat-2", 0, 100);
  EXPECT_EQ(s.generations_this_session(), 58u);
  EXPECT_DOUBLE_EQ(s.finished_generations(), 302);
}

TEST(StudyScheduler, AFailedRunStopsTheStudyFromStartingMore) {
  StudyScheduler s(plan(3), {}, 10, 2);
  EXPECT_EQ(s.start().size(), 2u);
  s.exited("hyperneat-1", 0, 7);  // exited "cleanly" but short of the generations
  EXPECT_EQ(s.failed(), 1);
  EXPECT_EQ(s.failed_run(), "hyperneat-1");
  EXPECT_TRUE(s.start().empty());
  EXPECT_FALSE(s.done()) << "tau-hyperneat-1 is still running";
  s.exited("tau-hyperneat-1", 130, 3);  // stopped by the shell
  EXPECT_TRUE(s.done());
  EXPECT_EQ(s.failed(), 1) << "the first failure is the study's";
  EXPECT_EQ(s.pending(), 4u);
  EXPECT_THROW(s.exited("hyperneat-3", 0, 10), std::logic_error);
}

TEST(StudyScheduler, AFinishedStudyHasNothingToStart) {
  StudyScheduler s(plan(1), {{"hyperneat-1", 100}, {"tau-hyperneat-1", 120}}, 100, 4);
  EXPECT_TRUE(s.done());
  EXPECT_TRUE(s.start().empty());
  EXPECT_DOUBLE_EQ(s.finished_generations(), 200) << "a run beyond the study's generations counts as finished";
}
