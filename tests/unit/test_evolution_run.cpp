// EvolutionRun: a run's generations as files, driven with outcomes of the test's own (no trial,
// no DDS): the CSV row, the champion, the checkpoint, a failed generation, resuming.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <taugait/build_info/build_info.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution_service/evolution_run.hpp>
#include <taugait/evolution_service/generation_table.hpp>

#include "run_files.hpp"

namespace es = taugait::evolution_service;
namespace ev = taugait::evolution;
namespace fs = std::filesystem;
using taugait::test::read_text;

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / "evolution-run" / name;
  fs::remove_all(d);
  return d;
}

es::EvolutionOptions options(const fs::path& dir) {
  es::EvolutionOptions o;
  o.out = dir.string();
  o.method = "tau-hyperneat";
  o.config_dir = std::string(TAUGAIT_SOURCE_DIR) + "/configs";
  o.seed = 5;
  o.population = 8;
  o.generations = 4;
  o.local = true;
  return o;
}

// Genome i scores F = (i + 1) / 10 * scale, with its parts; `fail` makes every trial an error.
std::vector<ev::Outcome> outcomes(std::size_t n, double scale, bool fail = false) {
  std::vector<ev::Outcome> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(i + 1) / 10 * scale;
    v[i].fitness = fail ? 0 : f;
    if (fail)
      v[i].error = "no simulator";
    else
      v[i].metrics = {f, 10, f / 10, 1.3, 1.3, 1.3, 1.3, 1.3, i == 0 ? 1.0 : 0.0};
  }
  return v;
}

std::vector<std::string> lines(const fs::path& p) {
  std::istringstream in(taugait::test::read_text(p));
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

}  // namespace

TEST(EvolutionRun, AGenerationBecomesARowACheckpointAndItsBestTheChampion) {
  const fs::path dir = fresh("generation");
  es::EvolutionRun run(options(dir));
  EXPECT_EQ(es::read_run_file(dir).population, 8u);
  const std::uint64_t best_id = run.population().genomes()[7].id;
  const es::GenerationRecord r = run.record(outcomes(8, 1), 2.0);
  EXPECT_EQ(r.generation, 0u);
  EXPECT_EQ(run.population().generation(), 1u);
  EXPECT_DOUBLE_EQ(r.stats.best, 0.8);
  EXPECT_EQ(r.falls, 1);
  ASSERT_TRUE(r.new_champion);
  EXPECT_EQ(r.new_champion->genome.id, best_id);
  const ev::GenomeFile champion = ev::load_genome(dir / "champion.genome.yaml");
  EXPECT_EQ(champion.genome.id, best_id);
  EXPECT_DOUBLE_EQ(champion.info.at("fitness"), 0.8);
  EXPECT_DOUBLE_EQ(champion.info.at("distance"), 0.08);
  EXPECT_DOUBLE_EQ(champion.info.at("phi_4"), 1.3);
  const auto rows = lines(dir / "generations.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].rfind("0,0.8,0.44999999999999996,", 0), 0u)
      << "generation, best, mean (shortest exact): " << rows[1];
  EXPECT_NE(rows[1].find(",8,2.000,4.00"), std::string::npos) << "evaluations, seconds, rate: " << rows[1];
  EXPECT_EQ(ev::load_run_checkpoint(dir).checkpoint.state.generation, 1u);

  // A worse generation: a row, no new champion.
  const std::string before = read_text(dir / "champion.genome.yaml");
  const es::GenerationRecord worse = run.record(outcomes(8, 0.5), 1.0);
  EXPECT_FALSE(worse.new_champion);
  EXPECT_DOUBLE_EQ(worse.best_ever, 0.8);
  EXPECT_EQ(read_text(dir / "champion.genome.yaml"), before);
  EXPECT_EQ(lines(dir / "generations.csv").size(), 3u);
}

TEST(EvolutionRun, AGenerationWithNoTrialThatRanIsRefusedAndNothingIsWritten) {
  const fs::path dir = fresh("failed");
  es::EvolutionRun run(options(dir));
  run.record(outcomes(8, 1), 1.0);
  const std::string csv = read_text(dir / "generations.csv"), checkpoint = read_text(dir / "checkpoint.yaml");
  EXPECT_THAT([&] { run.record(outcomes(8, 1, true), 1.0); },
              ThrowsMessage<ev::InvalidInput>(
                  AllOf(HasSubstr("every trial of generation 1 failed (8 of 8)"), HasSubstr("no simulator"))))
      << "a generation of errors was bred from";
  EXPECT_EQ(run.population().generation(), 1u);
  EXPECT_EQ(read_text(dir / "generations.csv"), csv);
  EXPECT_EQ(read_text(dir / "checkpoint.yaml"), checkpoint);
  // Some errors are a generation: they are counted and named.
  auto mixed = outcomes(8, 1);
  mixed[3].error = "worker lost";
  mixed[3].fitness = 0;
  const es::GenerationRecord r = run.record(mixed, 1.0);
  EXPECT_EQ(r.errors, 1);
  ASSERT_EQ(r.genome_errors.size(), 1u);
  EXPECT_NE(r.genome_errors[0].find("worker lost"), std::string::npos);
}

TEST(EvolutionRun, AnOutcomeThatIsNotAGaitScoreStopsTheGenerationWithNothingWritten) {
  const fs::path dir = fresh("foreign");
  es::EvolutionRun run(options(dir));
  auto v = outcomes(8, 1);
  v[5].metrics.resize(2);  // an evaluator that scores something else
  EXPECT_THAT([&] { run.record(v, 1.0); },
              ThrowsMessage<ev::InvalidInput>(HasSubstr("an outcome with 2 metrics, not a gait score's")));
  v = outcomes(8, 1);
  v[5].metrics.pop_back();  // one leg fewer: another robot's trial
  EXPECT_THAT(
      [&] { run.record(v, 1.0); },
      ThrowsMessage<ev::InvalidInput>(HasSubstr("an outcome scores 4 legs where the generation's others score 5")));
  EXPECT_EQ(run.population().generation(), 0u);
  EXPECT_EQ(lines(dir / "generations.csv").size(), 1u) << "only the header";
  EXPECT_FALSE(fs::exists(dir / "champion.genome.yaml"));
}

// The header and the rows come from one table, and it is the committed studies' layout.
TEST(EvolutionRun, TheCsvHeaderIsTheCommittedStudiesAndEveryRowHasItsColumns) {
  const std::string committed =
      lines(fs::path(TAUGAIT_SOURCE_DIR) / "docs/results/paper-12/tau-hyperneat-1/generations.csv").at(0);
  EXPECT_EQ(es::generation_csv_header(), committed + "\n");
  const fs::path dir = fresh("columns");
  es::EvolutionRun run(options(dir));
  run.record(outcomes(8, 1), 2.0);
  const auto rows = lines(dir / "generations.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], committed);
  EXPECT_EQ(static_cast<std::size_t>(std::count(rows[1].begin(), rows[1].end(), ',')) + 1,
            es::generation_columns().size());
}

TEST(EvolutionRun, ResumingDropsRowsAfterTheCheckpointAndGivesTheSameNextGeneration) {
  const fs::path a = fresh("straight"), b = fresh("resumed");
  {
    es::EvolutionRun run(options(a));
    for (double s : {1.0, 0.7, 1.2}) run.record(outcomes(8, s), 1.0);
  }
  {
    es::EvolutionRun run(options(b));
    run.record(outcomes(8, 1.0), 1.0);
    // A row written before a crash that lost its checkpoint: dropped on resume, written again.
    std::ofstream(b / "generations.csv", std::ios::app) << "1,9,9,9\n";
  }
  es::EvolutionOptions resume;
  resume.resume = b.string();
  es::EvolutionRun run(resume);
  EXPECT_EQ(run.population().generation(), 1u);
  EXPECT_EQ(lines(b / "generations.csv").size(), 2u);
  EXPECT_DOUBLE_EQ(run.best_ever(), 0.8);
  for (double s : {0.7, 1.2}) run.record(outcomes(8, s), 1.0);
  EXPECT_EQ(read_text(b / "generations.csv"), read_text(a / "generations.csv"));
  EXPECT_EQ(ev::load_run_checkpoint(b).checkpoint.state, ev::load_run_checkpoint(a).checkpoint.state);
}

TEST(EvolutionRun, ALockedOrOccupiedDirectoryIsRefused) {
  const fs::path dir = fresh("locked");
  es::EvolutionRun first(options(dir));
  es::EvolutionOptions resume;
  resume.resume = dir.string();
  EXPECT_THROW(es::EvolutionRun{resume}, ev::InvalidInput);
  first.record(outcomes(8, 1), 1.0);
  EXPECT_THROW(es::EvolutionRun{options(dir)}, ev::InvalidInput) << "a new run in a directory that holds one";
}

// A run that moved to other configs, or whose configs changed, is not resumed as if nothing had.
TEST(EvolutionRun, ResumingWithConfigsOtherThanTheRunStartedWithIsRefusedNamingTheFile) {
  const fs::path dir = fresh("moved");
  const fs::path configs = fresh("moved-configs");
  fs::copy(fs::path(TAUGAIT_SOURCE_DIR) / "configs", configs, fs::copy_options::recursive);
  es::EvolutionOptions o = options(dir);
  o.config_dir = configs.string();
  {
    es::EvolutionRun run(o);
    run.record(outcomes(8, 1.0), 1.0);
  }
  EXPECT_NE(read_text(dir / "run.yaml").find("setup_fingerprint: fp3 "), std::string::npos)
      << read_text(dir / "run.yaml");
  std::string trial = read_text(configs / "sim" / "trial.yaml");
  trial.replace(trial.find("target_frequency: 1.32"), 22, "target_frequency: 0.50");
  std::ofstream(configs / "sim" / "trial.yaml") << trial;
  es::EvolutionOptions resume;
  resume.resume = dir.string();
  EXPECT_THAT([&] { es::EvolutionRun run(resume); },
              ThrowsMessage<ev::InvalidInput>(HasSubstr("sim/trial.yaml differs")))
      << "resumed with other configs";
  // The same settings written differently are the same problem.
  trial.replace(trial.find("target_frequency: 0.50"), 22, "target_frequency: 1.320");
  std::ofstream(configs / "sim" / "trial.yaml") << trial;
  EXPECT_NO_THROW(es::EvolutionRun{resume});
}

TEST(EvolutionRun, EverySessionRecordsItsBinaryAndAnotherBinaryResumesOnlyWhenAllowed) {
  namespace bi = taugait::build_info;
  const fs::path dir = fresh("provenance");
  {
    es::EvolutionRun run(options(dir));
    run.record(outcomes(8, 1.0), 1.0);
  }
  es::RunFile r = es::read_run_file(dir);
  ASSERT_EQ(r.sessions.size(), 1u);
  EXPECT_EQ(r.sessions[0].commit, bi::commit());
  EXPECT_EQ(r.sessions[0].build_type, bi::build_type());
  EXPECT_EQ(r.sessions[0].setup_fingerprint, r.setup_fingerprint);
  EXPECT_EQ(r.sessions[0].started.size(), std::string("2026-12-23T04:05:06Z").size()) << r.sessions[0].started;
  es::EvolutionOptions resume;
  resume.resume = dir.string();
  { es::EvolutionRun again(resume); }
  r = es::read_run_file(dir);
  ASSERT_EQ(r.sessions.size(), 2u);  // a resume by the same binary is a session too
  EXPECT_FALSE(r.sessions[1].other_binary);

  // The last session was another build's: refused, naming both, unless allowed.
  r.sessions.back().commit = "0123456789abcdef0123456789abcdef01234567";
  r.sessions.back().build_type = "Release";
  es::write_run_file(dir, r);
  EXPECT_THAT([&] { es::EvolutionRun run(resume); },
              ThrowsMessage<ev::InvalidInput>(
                  AllOf(HasSubstr("computed by commit 0123456789abcdef0123456789abcdef01234567 (Release build)"),
                        HasSubstr(std::string(bi::commit())), HasSubstr("--allow-other-binary"))))
      << "resumed with another binary";
  EXPECT_EQ(es::read_run_file(dir).sessions.size(), 2u);  // nothing recorded by the refusal
  resume.allow_other_binary = true;
  { es::EvolutionRun forced(resume); }
  r = es::read_run_file(dir);
  ASSERT_EQ(r.sessions.size(), 3u);
  EXPECT_TRUE(r.sessions[2].other_binary);
  EXPECT_EQ(r.sessions[2].commit, bi::commit());

  // A run from before sessions were recorded resumes, and starts recording.
  r.sessions.clear();
  es::write_run_file(dir, r);
  EXPECT_EQ(read_text(dir / "run.yaml").find("sessions"), std::string::npos);
  resume.allow_other_binary = false;
  { es::EvolutionRun old(resume); }
  EXPECT_EQ(es::read_run_file(dir).sessions.size(), 1u);
}
