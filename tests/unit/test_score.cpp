// The typed score and its one table of parts: the order the evolution core's outcomes use, the
// keys of champion files (the committed ones among them) and of `run --result` files, and a
// missing part read as an error that names it, never as 0.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/gait/score.hpp>

using namespace taugait;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

namespace {

gait::Score sample() {
  gait::Score s;
  s.fitness = 2.5;
  s.fitness_distance = 2.5;
  s.fitness_frequency = 0.1 + 0.2;  // not a short decimal: written and read back exactly
  s.distance = 0.27;
  s.leg_frequency = {1.3, 1.25, 0, 1.0 / 3, 0.5};
  s.fell = true;
  return s;
}

const fs::path kCommittedChampion =
    fs::path(TAUGAIT_SOURCE_DIR) / "docs/results/paper-12/tau-hyperneat-1/champion.genome.yaml";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Score, ThePartsAreNamedOnceInTheOutcomesOrder) {
  std::vector<std::string> names;
  for (const gait::ScorePart& p : gait::score_parts()) names.emplace_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"fitness_distance", "fitness_frequency", "distance", "fell"}));
  EXPECT_EQ(gait::leg_part_name(4), "phi_4");
  const gait::Score s = sample();
  const evolution::Outcome o = gait::to_outcome(s);
  EXPECT_EQ(o.fitness, 2.5);
  EXPECT_EQ(o.metrics, (std::vector<double>{2.5, 0.1 + 0.2, 0.27, 1.3, 1.25, 0, 1.0 / 3, 0.5, 1.0}));
  EXPECT_EQ(gait::score_of(o), s);
}

TEST(Score, AnOutcomeThatIsNotAGaitScoreIsRefusedAndAnErrorScoresNothing) {
  evolution::Outcome other{1.0, {0.5, 0.5}, ""};
  EXPECT_THAT(
      [&] { (void)gait::score_of(other); },
      ThrowsMessage<evolution::InvalidInput>(HasSubstr("an outcome with 2 metrics, not a gait score's 4 to 36")));
  other.error = "lost";
  EXPECT_EQ(gait::score_of(other), gait::Score{});
}

TEST(Score, AScoreCarriesTheTrialsLegsUpToOnePerJoint) {
  sim::TrialResult t;
  t.fitness = 1;
  t.leg_frequency = {1.0, 2.0};
  EXPECT_EQ(gait::score_of(t).leg_frequency, (std::vector<double>{1.0, 2.0}));
  t.leg_frequency.assign(6, 1.25);  // a hexapod's
  const gait::Score six = gait::score_of(t);
  EXPECT_EQ(six.leg_frequency, t.leg_frequency);
  const evolution::Outcome o = gait::to_outcome(six);
  ASSERT_EQ(o.metrics.size(), 10u);
  EXPECT_EQ(o.metrics[3], 1.25);
  EXPECT_EQ(gait::score_of(o), six);
  const auto info = gait::champion_info(six, 3);
  EXPECT_EQ(info.at("phi_5"), 1.25);
  t.leg_frequency.assign(33, 1.0);
  EXPECT_THAT([&] { (void)gait::score_of(t); }, ThrowsMessage<evolution::InvalidInput>(
                                                    HasSubstr("the trial scores 33 legs; a score carries at most 32")));
  evolution::Outcome wide{1.0, std::vector<double>(4 + 33, 1.0), ""};
  EXPECT_NE(gait::outcome_shape_problem(wide), "");
}

TEST(Score, AChampionFileHoldsTheScoreAndItsGenerationAsTheCommittedOnesDo) {
  const evolution::GenomeFile committed = evolution::load_genome(kCommittedChampion);
  const gait::ChampionInfo c = gait::read_champion_info(committed, kCommittedChampion);
  EXPECT_EQ(c.score.fitness, 10.0);
  EXPECT_EQ(c.score.fitness_distance, committed.info.at("fitness_distance"));
  EXPECT_EQ(c.score.leg_frequency[4], committed.info.at("phi_4"));
  EXPECT_EQ(c.generation, static_cast<std::uint32_t>(committed.info.at("generation")));
  // What a run writes has exactly the committed files' keys, and reads back.
  const auto info = gait::champion_info(c.score, c.generation);
  std::vector<std::string> keys, committed_keys;
  for (const auto& [k, v] : info) keys.push_back(k);
  for (const auto& [k, v] : committed.info) committed_keys.push_back(k);
  EXPECT_EQ(keys, committed_keys);
  EXPECT_EQ(info, committed.info);
  EXPECT_EQ(c.score.leg_frequency.size(), 5u);
}

TEST(Score, AChampionFileWithoutAPartIsRefusedNamingIt) {
  evolution::GenomeFile f = evolution::load_genome(kCommittedChampion);
  f.info.erase("fitness_frequency");
  EXPECT_THAT([&] { (void)gait::read_champion_info(f, "old.genome.yaml"); },
              ThrowsMessage<evolution::InvalidInput>(HasSubstr("'old.genome.yaml' is not a champion file: its info "
                                                               "has no 'fitness_frequency'")));
  f = evolution::load_genome(kCommittedChampion);
  f.info["generation"] = 2.5;
  EXPECT_THAT([&] { (void)gait::read_champion_info(f, "x"); },
              ThrowsMessage<evolution::InvalidInput>(HasSubstr("generation 2.5 is not a generation number")));
  f = evolution::load_genome(kCommittedChampion);
  f.info.erase("phi_2");
  EXPECT_THAT([&] { (void)gait::read_champion_info(f, "gap"); },
              ThrowsMessage<evolution::InvalidInput>(HasSubstr("'gap': its info has 'phi_3' but no 'phi_2'")));
}

TEST(Score, AResultFileReadsBackExactly) {
  const gait::Score s = sample();
  const fs::path p = write("score_result.json", gait::result_json(s, 1.75));
  EXPECT_EQ(gait::read_result_file(p), s);
  const std::string text = gait::result_json(s, 1.75);
  EXPECT_THAT(text, HasSubstr("\"fall_time\": 1.75"));
  EXPECT_THAT(text, HasSubstr("\"fell\": true"));
  EXPECT_THAT(text, HasSubstr("\"fitness_frequency\": 0.30000000000000004"));
}

TEST(Score, AResultFileWithoutAPartIsRefusedNamingIt) {
  const fs::path p = write("score_partial.json", R"({"fitness": 1, "fitness_distance": 1, "distance": 0.1,
      "fell": false, "leg_frequency": [1, 1, 1, 1, 1]})");
  EXPECT_THAT([&] { (void)gait::read_result_file(p); },
              ThrowsMessage<evolution::InvalidInput>(HasSubstr("has no 'fitness_frequency'")));
  const fs::path legs = write("score_legs.json", R"({"fitness": 1, "fitness_distance": 1, "fitness_frequency": 1,
      "distance": 0.1, "fell": false, "leg_frequency": 1})");
  EXPECT_THAT([&] { (void)gait::read_result_file(legs); },
              ThrowsMessage<evolution::InvalidInput>(HasSubstr("'leg_frequency' is not a list of at most 32 numbers")));
  const fs::path word = write("score_word.json", R"({"fitness": "high", "fitness_distance": 1,
      "fitness_frequency": 1, "distance": 0.1, "fell": false, "leg_frequency": [1, 1, 1, 1, 1]})");
  EXPECT_THAT([&] { (void)gait::read_result_file(word); },
              ThrowsMessage<evolution::InvalidInput>(HasSubstr("'fitness' is not a number")));
}
