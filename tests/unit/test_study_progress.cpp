// The study's progress line: counts, rate and time left from explicit inputs; a blind line names
// each run's generation and never its F.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <taugait/experiment/progress_format.hpp>
#include <taugait/experiment/study_progress.hpp>

using namespace taugait::experiment;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

StudyProgress sample(bool blind) {
  StudyProgress p;
  p.finished_generations = 150;
  p.total_generations = 600;
  p.generations_this_session = 10;
  p.elapsed_seconds = 50;  // 5 s a generation, 100 genomes each: 20 trials/s
  p.population = 100;
  p.generations_per_run = 100;
  p.running = {{"tau-hyperneat-3", true, 12, 9.6123}, {"hyperneat-3", false, 0, 0}};
  p.blind = blind;
  return p;
}

}  // namespace

TEST(StudyProgress, TheLineCountsTheStudyAndTimesWhatIsLeft) {
  const std::string line = study_progress_line(sample(false));
  EXPECT_THAT(line, HasSubstr("[#####---------------] 150/600 generations 25.0%  20.0 trials/s  ETA 37m30s |"));
  EXPECT_THAT(line, HasSubstr("  tau-hyperneat-3 12/100 best 9.61"));
  EXPECT_THAT(line, HasSubstr("  hyperneat-3 starting"));
}

TEST(StudyProgress, ABlindLineShowsGenerationsButNoFitness) {
  const std::string line = study_progress_line(sample(true));
  EXPECT_THAT(line, HasSubstr("  tau-hyperneat-3 12/100"));
  EXPECT_THAT(line, Not(HasSubstr("best")));
  EXPECT_THAT(line, Not(HasSubstr("9.6")));
}

TEST(StudyProgress, NothingDoneYetGivesNoRateAndNoTimeLeft) {
  StudyProgress p;
  EXPECT_EQ(study_progress_line(p), "[--------------------] 0/0 generations 0.0%  0.0 trials/s  ETA ? |");
  EXPECT_EQ(format_duration(3725), "1h02m");
  EXPECT_EQ(format_duration(-1), "?");
  EXPECT_EQ(progress_bar(0.5, 4), "##--");
}
