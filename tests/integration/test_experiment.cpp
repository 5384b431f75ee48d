// `taugait experiment paper` end to end, as a user runs it: a tiny study (2 runs x 2 methods x
// 3 generations x 8 genomes) through worker processes over DDS must leave every CSV, figure and
// report section; an interrupted study resumed must equal the uninterrupted one; `experiment
// analyze` must recompute the same analysis; and a second study into the same directory is refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include <taugait/evolution/substrate.hpp>

#include "process.hpp"
#include "run_files.hpp"
#include "waiting.hpp"

using taugait::test::finish;
using taugait::test::Process;
using taugait::test::read_text;
using taugait::test::run_statistics;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("experiment_" + name);
  fs::remove_all(d);
  return d;
}

std::vector<std::string> study_args(const fs::path& dir) {
  return {taugait::test::taugait_bin(),
          "experiment",
          "paper",
          "--runs",
          "2",
          "--generations",
          "3",
          "--population",
          "8",
          "--workers",
          "2",
          "--out",
          dir.string()};
}

const char* kRuns[] = {"hyperneat-1", "hyperneat-2", "tau-hyperneat-1", "tau-hyperneat-2"};

// The ablation report's heading of a physics setting: "## 960 Hz physics (6 steps per tick)".
std::string fmt_physics(const std::string& substeps) {
  return "## " + std::to_string(160 * std::stoi(substeps)) + " Hz physics (" + substeps + " steps per tick)";
}

}  // namespace

class Experiment : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fresh("tiny"));
    Process p(study_args(*dir_));
    status_ = finish(p);
    err_ = new std::string(p.err());
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete err_;
  }
  static fs::path* dir_;
  static std::string* err_;
  static int status_;
};
fs::path* Experiment::dir_ = nullptr;
std::string* Experiment::err_ = nullptr;
int Experiment::status_ = -1;

TEST_F(Experiment, TinyStudyLeavesEveryFile) {
  ASSERT_EQ(status_, 0) << *err_;
  const fs::path& d = *dir_;
  EXPECT_TRUE(fs::exists(d / "study.yaml"));
  EXPECT_TRUE(fs::exists(d / "timing.yaml"));
  for (const char* run : kRuns) {
    EXPECT_TRUE(fs::exists(d / run / "champion.genome.yaml")) << run;
    // header + 3 generations, with best/mean/std of F, F_d and F_m
    const std::string csv = read_text(d / run / "generations.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << run;
    EXPECT_NE(csv.find("best_fitness,mean_fitness,std_fitness,best_fd,mean_fd,std_fd,best_fm,mean_fm,std_fm"),
              std::string::npos);
    EXPECT_TRUE(fs::exists(d / "analysis" / "signals" / (std::string(run) + ".csv"))) << run;
  }
  for (const char* f : {"runs.csv", "fitness_by_generation.csv", "champion_links.csv", "coordination.csv"}) {
    EXPECT_GT(fs::file_size(d / "analysis" / f), 100u) << f;
  }
  const std::string runs = read_text(d / "analysis" / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 5);
  EXPECT_NE(runs.find(",top_genomes,top_mean_fitness,top_phase_shift\n"), std::string::npos);
  EXPECT_NE(runs.find(",8,"), std::string::npos) << "all 8 genomes of each final population scored: " << runs;
  for (const char* fig :
       {"fig5a_fitness", "fig5b_delays", "fig6_weights", "fig7_joint_signals", "fig8_leg_signals", "coordination"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path f = d / "figures" / (std::string(fig) + ext);
      ASSERT_TRUE(fs::exists(f)) << f << "\n" << read_text(d / "figures" / "plot.log");
      EXPECT_GT(fs::file_size(f), 5000u) << f;
    }
  }
  const std::string report = read_text(d / "report.md");
  for (const char* section :
       {"## Settings", "## Wall time", "## The paper's claims vs this study", "## Figures", "## Gait coordination",
        "## What differs from the paper", "Mann-Whitney U", "figures/fig5a_fitness.png", "figures/fig8_leg_signals.png",
        "trials/s", "mean F of the population, last generation", "τ champions' delays that are small", "## Networks",
        "best champion run"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  // Secondary rows carry their Holm-adjusted p; the primary endpoint's stands alone.
  const auto primary = report.find("| **primary endpoint**: ");
  ASSERT_NE(primary, std::string::npos) << report;
  EXPECT_EQ(report.substr(primary, report.find('\n', primary) - primary).find("Holm"), std::string::npos);
  const auto secondary = report.find("| mean F of the population, last generation |");
  ASSERT_NE(secondary, std::string::npos) << report;
  EXPECT_NE(report.substr(secondary, report.find('\n', secondary) - secondary).find("; Holm p = "), std::string::npos);
  EXPECT_NE(report.find("Holm adjustment over the "), std::string::npos);
  // Speciation is compared by the rank test, and Fig. 8's key names only this study's methods.
  const auto species = report.find("Species over the last 3 generations: HyperNEAT ");
  ASSERT_NE(species, std::string::npos) << report;
  const std::string species_line = report.substr(species, report.find('\n', species) - species);
  EXPECT_NE(species_line.find("U = "), std::string::npos) << species_line;
  EXPECT_NE(species_line.find("Cliff's δ = "), std::string::npos) << species_line;
  EXPECT_NE(report.find("(HyperNEAT blue, τ-HyperNEAT orange; dark = hip"), std::string::npos);
  EXPECT_EQ(report.find("τ-zero green"), std::string::npos);
  // Every champion drawn, CPPN and substrate, and the drawings the report shows exist.
  for (const auto& entry : fs::directory_iterator(d)) {
    const std::string run = entry.path().filename().string();
    if (!entry.is_directory() || (run.rfind("hyperneat-", 0) != 0 && run.rfind("tau-hyperneat-", 0) != 0)) continue;
    for (const char* what : {"cppn", "substrate"}) {
      const fs::path svg = d / "figures" / "networks" / (run + "-" + what + ".svg");
      ASSERT_TRUE(fs::exists(svg)) << svg;
      EXPECT_NE(read_text(svg).find("<svg"), std::string::npos) << svg;
      EXPECT_NE(report.find("figures/networks/" + run + "-" + what + ".svg"), std::string::npos) << run << " " << what;
    }
  }
  EXPECT_EQ(report.find("not drawn"), std::string::npos);
  // Each champion replays to the fitness it was scored with (in another process, over DDS).
  EXPECT_EQ(err_->find("replays to"), std::string::npos) << *err_;
}

TEST_F(Experiment, AnalyzeRecomputesTheSameAnalysis) {
  ASSERT_EQ(status_, 0) << *err_;
  const std::string before = read_text(*dir_ / "analysis" / "coordination.csv");
  const std::string links = read_text(*dir_ / "analysis" / "champion_links.csv");
  const std::string report = read_text(*dir_ / "report.md");
  // The figures too, byte for byte: a regenerated study must not show a diff where nothing changed.
  std::map<std::string, std::string> figures;
  for (const auto& f : fs::directory_iterator(*dir_ / "figures"))
    if (f.is_regular_file()) figures[f.path().filename().string()] = read_text(f.path());
  ASSERT_GE(figures.size(), 14u);  // seven figures, PNG and SVG
  fs::remove(*dir_ / "report.md");
  Process p({taugait::test::taugait_bin(), "experiment", "analyze", dir_->string()});
  ASSERT_EQ(finish(p), 0) << p.err();
  EXPECT_EQ(read_text(*dir_ / "analysis" / "coordination.csv"), before);
  EXPECT_EQ(read_text(*dir_ / "analysis" / "champion_links.csv"), links);
  EXPECT_EQ(read_text(*dir_ / "report.md"), report);
  for (const auto& [name, bytes] : figures) EXPECT_TRUE(read_text(*dir_ / "figures" / name) == bytes) << name;
}

TEST_F(Experiment, TransferReplaysAChampionThroughTheBridgeAndComparesTheJoints) {
  ASSERT_EQ(status_, 0) << *err_;
  const fs::path out = *dir_ / "transfer-test";
  Process p({taugait::test::taugait_bin(), "experiment", "transfer", dir_->string(), "--run", "tau-hyperneat-1",
             "--out", out.string()});
  ASSERT_EQ(finish(p), 0) << p.err();
  std::istringstream csv(read_text(out / "transfer.csv"));
  std::string header, row, extra;
  ASSERT_TRUE(std::getline(csv, header) && std::getline(csv, row));
  EXPECT_FALSE(std::getline(csv, extra)) << "only the run asked for";
  EXPECT_EQ(header.rfind("run,sim_F,sim_F_d,sim_F_m,servo_F_m,ticks,position_rms,command_rms,", 0), 0u) << header;
  std::vector<std::string> cells;
  std::stringstream r(row);
  for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
  ASSERT_EQ(cells.size(), 19u) << row;
  EXPECT_EQ(cells[0], "tau-hyperneat-1");
  EXPECT_GE(std::stoi(cells[5]), 900);  // a 6 s trial at 160 Hz, compared tick by tick
  const double servo_tracking = std::stod(cells[9]);
  EXPECT_GE(servo_tracking, 0.0);
  EXPECT_LT(servo_tracking, 0.5) << "the emulated servos did not follow the commands";
  EXPECT_NE(read_text(out / "transfer.md").find("| tau-hyperneat-1 |"), std::string::npos);
  EXPECT_NE(read_text(out / "tau-hyperneat-1.bridge.log").find("start-up: 9 servos held"), std::string::npos);
  EXPECT_NE(read_text(out / "tau-hyperneat-1.servo.log").find("no rt/taugait/odometry"), std::string::npos);
}

TEST_F(Experiment, RobustnessReplaysEveryChampionUnderTheSamePerturbations) {
  ASSERT_EQ(status_, 0) << *err_;
  auto assess = [&] {
    Process p({taugait::test::taugait_bin(), "experiment", "robustness", dir_->string(), "--perturbations", "3",
               "--top", "1"});
    EXPECT_EQ(finish(p), 0) << p.err();
    return read_text(*dir_ / "robustness" / "robustness.csv");
  };
  const std::string csv = assess();
  std::istringstream lines(csv);
  std::string header, line;
  ASSERT_TRUE(std::getline(lines, header));
  EXPECT_EQ(header, "method,run,kind,genome,nominal_fitness,kept_fraction,f1,f2,f3");
  std::map<std::string, int> kinds;  // "<method>-<run> <kind>"
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream r(line);
    for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 9u) << line;
    ++kinds[cells[0] + "-" + cells[1] + " " + cells[2]];
    for (std::size_t i = 4; i < cells.size(); ++i) EXPECT_GE(std::stod(cells[i]), 0.0) << line;
  }
  // Each of the 4 runs: its champion and its final population's best genome, once each.
  EXPECT_EQ(kinds.size(), 8u) << csv;
  for (const char* run : kRuns) {
    EXPECT_EQ(kinds[std::string(run) + " champion"], 1) << csv;
    EXPECT_EQ(kinds[std::string(run) + " top 1"], 1) << csv;
  }
  EXPECT_EQ(assess(), csv) << "the same seed gives the same perturbations and scores";
  const std::string report = read_text(*dir_ / "robustness" / "report.md");
  EXPECT_NE(report.find("**champion: fraction of F kept**"), std::string::npos) << report;
  EXPECT_NE(report.find("| champion: mean F under the perturbations |"), std::string::npos) << report;
  EXPECT_NE(report.find("Holm-adjusted over the "), std::string::npos) << report;
  EXPECT_NE(report.find("Replayed by the binary of commit "), std::string::npos) << report;
  EXPECT_NE(report.find("| HyperNEAT | τ-HyperNEAT |"), std::string::npos) << report;
  const std::string perturbations = read_text(*dir_ / "robustness" / "perturbations.csv");
  EXPECT_EQ(std::count(perturbations.begin(), perturbations.end(), '\n'), 4);
}

TEST_F(Experiment, AblationScoresEveryTauChampionsDelaysEvolvedZeroedShuffledAndRedrawn) {
  ASSERT_EQ(status_, 0) << *err_;
  auto ablate = [&] {
    Process p({taugait::test::taugait_bin(), "experiment", "ablate", dir_->string(), "--shuffles", "3", "--redraws",
               "2", "--fine-substeps", "6"});
    EXPECT_EQ(finish(p), 0) << p.err();
    return read_text(*dir_ / "ablation" / "ablation.csv");
  };
  const std::string csv = ablate();
  std::istringstream lines(csv);
  std::string header, line;
  ASSERT_TRUE(std::getline(lines, header));
  EXPECT_EQ(header, "method,run,genome,substeps,ablation,draw,fitness");
  std::map<std::string, int> rows;             // "<run> <substeps> <ablation>"
  std::map<std::string, std::string> evolved;  // "<run> <substeps>" -> F
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream r(line);
    for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 7u) << line;
    EXPECT_EQ(cells[0], "tau-hyperneat") << "only evolved delays are ablated: " << line;
    ++rows[cells[1] + " " + cells[3] + " " + cells[4]];
    if (cells[4] == "evolved") evolved[cells[1] + " " + cells[3]] = cells[6];
    EXPECT_GE(std::stod(cells[6]), 0.0) << line;
  }
  // 2 tau runs x 2 physics (the study's steps per tick and 6) x (1 + 1 + 3 + 2) rows.
  const std::string study_substeps =
      YAML::LoadFile((*dir_ / "configs" / "sim" / "bullet.yaml").string())["substeps"].as<std::string>();
  ASSERT_NE(study_substeps, "6");
  for (const char* run : {"1", "2"})
    for (const std::string& substeps : {study_substeps, std::string("6")}) {
      const std::string k = std::string(run) + " " + substeps;
      EXPECT_EQ(rows[k + " evolved"], 1) << csv;
      EXPECT_EQ(rows[k + " zeroed"], 1) << csv;
      EXPECT_EQ(rows[k + " shuffled"], 3) << csv;
      EXPECT_EQ(rows[k + " redrawn"], 2) << csv;
    }
  // The evolved delays at the study's physics score what the run recorded for its champion.
  for (const char* run : {"1", "2"}) {
    const fs::path champion = *dir_ / (std::string("tau-hyperneat-") + run) / "champion.genome.yaml";
    const double recorded = YAML::LoadFile(champion.string())["info"]["fitness"].as<double>();
    EXPECT_DOUBLE_EQ(std::stod(evolved[std::string(run) + " " + study_substeps]), recorded) << champion;
  }
  EXPECT_EQ(ablate(), csv) << "the same seed gives the same draws and scores";
  const std::string report = read_text(*dir_ / "ablation" / "report.md");
  EXPECT_NE(report.find(fmt_physics(study_substeps) + ", the study's"), std::string::npos) << report;
  EXPECT_NE(report.find(fmt_physics("6") + "\n"), std::string::npos) << report;
  EXPECT_NE(report.find("| zeroed |"), std::string::npos) << report;
  EXPECT_NE(report.find("post hoc"), std::string::npos) << report;
}

TEST_F(Experiment, AStudyRecordsItsSetUpAndRunsUnderOtherConfigsCannotJoinIt) {
  ASSERT_EQ(status_, 0) << *err_;
  const YAML::Node plan = YAML::LoadFile((*dir_ / "study.yaml").string());
  EXPECT_THAT(plan["source_commit"].as<std::string>(), ::testing::MatchesRegex("[0-9a-f]{40}(-dirty)?")) << plan;
  EXPECT_EQ(plan["setup_fingerprint"].as<std::string>().rfind("fp3 robot/quadratot.urdf=", 0), 0u) << plan;
  EXPECT_EQ(plan["neat_config_hash"].as<std::string>().rfind("neat-values:fnv1a64:", 0), 0u) << plan;
  // The study keeps its own copy of the configs: a change to the base configs does not reach it,
  // a change to its copy stops it.
  const fs::path configs = fresh("configs_copy"), d = fresh("setup_change");
  fs::copy(fs::path(TAUGAIT_SOURCE_DIR) / "configs", configs, fs::copy_options::recursive);
  Process first({taugait::test::taugait_bin(), "experiment", "paper", "--runs", "1", "--generations", "1",
                 "--population", "4", "--workers", "1", "--config-dir", configs.string(), "--out", d.string()});
  ASSERT_EQ(finish(first), 0) << first.err();
  EXPECT_EQ(read_text(d / "configs" / "sim" / "trial.yaml"), read_text(configs / "sim" / "trial.yaml"));
  fs::remove_all(configs);
  std::string trial = read_text(d / "configs" / "sim" / "trial.yaml");
  const auto at = trial.find("frequency_sigma: 0.7");
  ASSERT_NE(at, std::string::npos);
  trial.replace(at, 20, "frequency_sigma: 0.6");
  std::ofstream(d / "configs" / "sim" / "trial.yaml") << trial;
  Process resumed({taugait::test::taugait_bin(), "experiment", "paper", "--resume", d.string(), "--generations", "2"});
  EXPECT_NE(finish(resumed), 0);
  EXPECT_NE(resumed.err().find("was begun with other configs (sim/trial.yaml changed since)"), std::string::npos)
      << resumed.err();
}

TEST_F(Experiment, AStudyBegunByAnotherBinaryResumesOnlyWhenAllowedAndEachRunRecordsItsSessions) {
  const fs::path d = fresh("other_binary");
  Process first({taugait::test::taugait_bin(), "experiment", "paper", "--runs", "1", "--generations", "1",
                 "--population", "4", "--workers", "1", "--out", d.string()});
  ASSERT_EQ(finish(first), 0) << first.err();
  std::string plan = read_text(d / "study.yaml");
  const auto at = plan.find("source_commit: ");
  ASSERT_NE(at, std::string::npos) << plan;
  plan.replace(at, plan.find('\n', at) - at, "source_commit: 0123456789abcdef0123456789abcdef01234567");
  std::ofstream(d / "study.yaml") << plan;
  Process refused({taugait::test::taugait_bin(), "experiment", "paper", "--resume", d.string(), "--generations", "2"});
  EXPECT_NE(finish(refused), 0);
  EXPECT_NE(refused.err().find("was begun by commit 0123456789abcdef0123456789abcdef01234567"), std::string::npos)
      << refused.err();
  EXPECT_NE(refused.err().find("--allow-other-binary"), std::string::npos) << refused.err();
  Process allowed({taugait::test::taugait_bin(), "experiment", "paper", "--resume", d.string(), "--generations", "2",
                   "--allow-other-binary"});
  ASSERT_EQ(finish(allowed), 0) << allowed.err();
  // The run itself was begun and resumed by this binary: two sessions, neither of another binary.
  const YAML::Node run = YAML::LoadFile((d / "hyperneat-1" / "run.yaml").string());
  ASSERT_EQ(run["sessions"].size(), 2u) << run;
  EXPECT_EQ(run["sessions"][0]["commit"].as<std::string>(), run["sessions"][1]["commit"].as<std::string>()) << run;
  EXPECT_NE(run["sessions"][1]["commit"].as<std::string>(), "0123456789abcdef0123456789abcdef01234567") << run;
  EXPECT_FALSE(run["other_binary"]) << run;
  // The report names every run whose sessions are not the study's commit.
  const std::string report = read_text(d / "report.md");
  EXPECT_NE(report.find("- 0 of 2 runs with session records were computed in every session by the study's commit "
                        "0123456789abcdef0123456789abcdef01234567."),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("**Computed by another binary**: hyperneat-1 (2 sessions: "), std::string::npos) << report;
}

TEST_F(Experiment, RefusesToOverwriteAStudy) {
  ASSERT_EQ(status_, 0) << *err_;
  Process p(study_args(*dir_));
  EXPECT_EQ(finish(p), 2) << "bad input";
  EXPECT_NE(p.err().find("already holds a study"), std::string::npos) << p.err();
  EXPECT_NE(p.err().find("--resume"), std::string::npos) << p.err();
}

TEST_F(Experiment, InterruptedAndResumedEqualsUninterrupted) {
  ASSERT_EQ(status_, 0) << *err_;
  const fs::path d = fresh("resumed");
  {
    Process p(study_args(d));
    // Stop it once the first run has a finished generation.
    const auto deadline = std::chrono::steady_clock::now() + 120s;
    while (std::chrono::steady_clock::now() < deadline && !fs::exists(d / "hyperneat-1" / "checkpoint.yaml"))
      std::this_thread::sleep_for(50ms);
    p.signal(SIGINT);
    EXPECT_EQ(finish(p), 130) << p.err();
    EXPECT_NE(p.err().find("experiment run --resume"), std::string::npos) << p.err();
  }
  EXPECT_FALSE(fs::exists(d / "report.md"));
  Process r({taugait::test::taugait_bin(), "experiment", "paper", "--resume", d.string()});
  ASSERT_EQ(finish(r), 0) << r.err();
  for (const char* run : kRuns) EXPECT_EQ(run_statistics(d / run), run_statistics(*dir_ / run)) << run;
  EXPECT_EQ(read_text(d / "analysis" / "coordination.csv"), read_text(*dir_ / "analysis" / "coordination.csv"));
  EXPECT_TRUE(fs::exists(d / "report.md"));
}

TEST(ExperimentErrors, ResumeOfANonStudyIsNamed) {
  const fs::path d = fresh("not_a_study");
  fs::create_directories(d);
  Process p({taugait::test::taugait_bin(), "experiment", "paper", "--resume", d.string()});
  EXPECT_EQ(p.wait(60s).value_or(-1), 2) << "bad input";
  EXPECT_NE(p.err().find("is not a study directory"), std::string::npos) << p.err();
}

// Every shipped variant, tiny, end to end: its study runs through workers, keeps its own configs
// with the experiment's changes, and its report says what the variant changed.
class ExperimentVariant : public ::testing::TestWithParam<const char*> {};

TEST_P(ExperimentVariant, RunsEndToEndWithItsOwnConfigs) {
  const std::string name = GetParam();
  const fs::path d = fresh("variant_" + name);
  Process p({taugait::test::taugait_bin(), "experiment", "run", name, "--runs", "1", "--generations", "2",
             "--population", "6", "--workers", "2", "--out", d.string()});
  ASSERT_EQ(finish(p), 0) << p.err();
  const YAML::Node plan = YAML::LoadFile((d / "study.yaml").string());
  EXPECT_EQ(plan["name"].as<std::string>(), name) << plan;
  EXPECT_EQ(plan["config_dir"].as<std::string>(), "configs") << plan;
  EXPECT_FALSE(plan["primary_endpoint"].as<std::string>().empty()) << plan;
  EXPECT_EQ(read_text(d / "configs" / "experiment.yaml"),
            read_text(fs::path(TAUGAIT_SOURCE_DIR) / "configs" / "experiments" / (name + ".yaml")));
  const std::string report = read_text(d / "report.md");
  EXPECT_NE(report.find("# Study `" + name + "`"), std::string::npos);
  EXPECT_NE(report.find("**Experiment:**"), std::string::npos);
  // Every run of a fresh study was computed by the study's own binary, and the report says so.
  EXPECT_NE(report.find("## Which binary computed each run"), std::string::npos) << report;
  EXPECT_NE(report.find(" runs with session records were computed in every session by the study's commit "),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("**Computed by another binary**"), std::string::npos) << report;
  EXPECT_EQ(p.err().find("replays to"), std::string::npos) << p.err();  // champions replay to their F
  // A champion whose hips do not move has no gait: the report says so instead of a phase shift
  // (1 − R of no motion would read as "maximally phase-shifted").
  {
    std::istringstream coordination(read_text(d / "analysis" / "coordination.csv"));
    for (std::string line; std::getline(coordination, line);) {
      const auto f = taugait::test::csv_cells(line);
      if (f.size() < 4 || f[2] != "proximal") continue;
      const std::string row = "| " + f[0] + " | " + f[1] + " | ";
      const auto at = report.find(row, report.find("## Gait coordination"));
      ASSERT_NE(at, std::string::npos) << row;
      const std::string shown = report.substr(at, report.find('\n', at) - at);
      EXPECT_EQ(shown.find("no gait") != std::string::npos, f[3] == "0") << shown;
    }
  }
  if (name == "free-rhythm") {
    EXPECT_NE(read_text(d / "configs" / "substrate" / "quadratot.yaml").find("oscillator: false"), std::string::npos);
    EXPECT_NE(report.find("**no oscillator: the sin/cos cells carry a constant 1** (free rhythm)"), std::string::npos);
  } else if (name == "uncapped") {
    EXPECT_NE(report.find("This study's fitness has no ceiling"), std::string::npos);
    EXPECT_NE(report.find("**primary endpoint**: best F, last generation"), std::string::npos);
  } else if (name == "tau-zero") {
    ASSERT_TRUE(fs::exists(d / "tau-zero-1" / "champion.genome.yaml"));
    std::istringstream links(read_text(d / "analysis" / "champion_links.csv"));
    std::size_t zero_links = 0;
    for (std::string line; std::getline(links, line);) {
      if (line.rfind("tau-zero,", 0) != 0) continue;
      ++zero_links;
      EXPECT_TRUE(line.ends_with(",0,0")) << line;  // delay_ticks, delay_ms
    }
    EXPECT_GT(zero_links, 0u);
    EXPECT_NE(report.find("# Study `tau-zero`: τ-HyperNEAT vs τ-zero"), std::string::npos);
    EXPECT_NE(report.find("(τ-HyperNEAT orange, τ-zero green; dark = hip"), std::string::npos);
  } else if (name == "free-rhythm-tau-fixed") {
    // The fixed delays are the decoder's, whatever the champion's CPPN painted.
    std::istringstream links(read_text(d / "analysis" / "champion_links.csv"));
    std::size_t fixed_links = 0;
    for (std::string line; std::getline(links, line);) {
      if (line.rfind("tau-fixed,", 0) != 0) continue;
      const auto f = taugait::test::csv_cells(line);
      ASSERT_EQ(f.size(), 8u) << line;  // method,run,layer,source,target,weight,delay_ticks,delay_ms
      const int stage = f[2] == "input_hidden" ? 0 : 1;
      EXPECT_EQ(std::stoul(f[6]), taugait::evolution::fixed_delay(stage, static_cast<std::uint32_t>(std::stoul(f[3])),
                                                                  static_cast<std::uint32_t>(std::stoul(f[4])), 10))
          << line;
      ++fixed_links;
    }
    EXPECT_GT(fixed_links, 0u);
    EXPECT_NE(report.find("**τ-HyperNEAT's CPPNs with each link's delay fixed by its place"), std::string::npos);
  } else if (name == "speciation-control") {
    EXPECT_NE(report.find("**threshold adjusted toward 5 species**"), std::string::npos);
  } else if (name == "delays-random-search") {
    // No selection: the last generation is as minimal as the first (every CPPN has no hidden node).
    EXPECT_NE(read_text(d / "configs" / "neat" / "paper.yaml").find("selection: random_search"), std::string::npos);
    EXPECT_NE(report.find("**random search: no selection, each generation drawn from the initial prior**"),
              std::string::npos)
        << report;
  } else if (name == "delays") {
    // Five arms: every one ran, the leaky arm without delays, and the report says it compares
    // only the first two, names the pre-registered primary endpoint and where its analysis is.
    for (const char* run : {"tau-hyperneat-1", "hyperneat-1", "tau-zero-1", "tau-fixed-1", "hyperneat-leaky-1"})
      EXPECT_TRUE(fs::exists(d / run / "champion.genome.yaml")) << run;
    std::istringstream links(read_text(d / "analysis" / "champion_links.csv"));
    std::size_t leaky_links = 0;
    for (std::string line; std::getline(links, line);) {
      if (line.rfind("hyperneat-leaky,", 0) != 0) continue;
      ++leaky_links;
      EXPECT_TRUE(line.ends_with(",0,0")) << line;  // delay_ticks, delay_ms
    }
    EXPECT_GT(leaky_links, 0u);
    EXPECT_NE(report.find("**This study has 5 arms"), std::string::npos) << report;
    EXPECT_NE(report.find("that is the robustness report (`experiment robustness`)"), std::string::npos) << report;
    EXPECT_EQ(report.find("## The arms compared"), std::string::npos) << report;
    EXPECT_NE(report.find("keep F ≥ 5 in ≥ 90 of 100 perturbations"), std::string::npos) << report;
    EXPECT_EQ(report.find("**primary endpoint**"), std::string::npos) << report;
    EXPECT_NE(report.find("**HyperNEAT's CPPNs on a substrate of leaky-integrator nodes (time constant 5 ticks)"),
              std::string::npos);
    EXPECT_NE(
        report.find(
            "**sustained: the quieter half's rate unless both halves of the window hold as many reversals (± 1)**"),
        std::string::npos);
    // The pre-registered analysis: robustness of each run's final best genomes, tau against each arm.
    Process robustness(
        {taugait::test::taugait_bin(), "experiment", "robustness", d.string(), "--perturbations", "2", "--top", "2"});
    ASSERT_EQ(finish(robustness), 0) << robustness.err();
    const std::string robust = read_text(d / "robustness" / "report.md");
    EXPECT_NE(robust.find("## Primary endpoint (pre-registered): robust_top10"), std::string::npos) << robust;
    for (const char* arm : {"| HyperNEAT |", "| τ-zero |", "| τ-fixed |", "| HyperNEAT-leaky |"})
      EXPECT_NE(robust.find(arm), std::string::npos) << arm << "\n" << robust;
    EXPECT_NE(robust.find("Holm over the 4 comparisons"), std::string::npos) << robust;
    EXPECT_NE(robust.find("instead of the study's 800 Hz"), std::string::npos) << robust;
    const std::string shares = read_text(d / "robustness" / "robust_top10.csv");
    EXPECT_EQ(std::count(shares.begin(), shares.end(), '\n'), 6) << shares;  // header + one row per run
    // The pre-registered secondary endpoints: 5 endpoints x 4 comparisons under one Holm, and their
    // per-run values, every one a number (the champion's fine-physics F and the sustained share
    // are measured, not left NaN).
    EXPECT_NE(robust.find("## Secondary endpoints (pre-registered)"), std::string::npos) << robust;
    EXPECT_NE(robust.find("Holm over all 20 secondary tests together"), std::string::npos) << robust;
    for (const char* row : {"| champion's F at 960 Hz | τ-zero |", "| species, last 20 generations (confound check) |",
                            "whose hips swing ≥ 50 mrad late in the window | HyperNEAT-leaky |"})
      EXPECT_NE(robust.find(row), std::string::npos) << row << "\n" << robust;
    const std::string secondary = read_text(d / "robustness" / "secondary.csv");
    EXPECT_EQ(std::count(secondary.begin(), secondary.end(), '\n'), 6) << secondary;
    EXPECT_EQ(secondary.find("nan"), std::string::npos) << secondary;
    EXPECT_NE(
        secondary.find("method,run,last20_mean,final_best,champion_fine_fitness,sustained_share,last20_species\n"),
        std::string::npos);
  } else if (name == "paper-tau-zero") {
    // Three arms, tau-zero first: the report's primary analysis is tau-zero against each other arm
    // under one Holm (the pre-registered comparisons), tau-HyperNEAT vs HyperNEAT secondary.
    for (const char* run : {"tau-zero-1", "tau-hyperneat-1", "hyperneat-1"})
      EXPECT_TRUE(fs::exists(d / run / "champion.genome.yaml")) << run;
    EXPECT_NE(report.find("**This study has 3 arms (tau-zero, tau-hyperneat, hyperneat).**"), std::string::npos)
        << report;
    EXPECT_NE(report.find("## The arms compared"), std::string::npos) << report;
    EXPECT_NE(report.find("Holm over these 2 comparisons"), std::string::npos) << report;
    EXPECT_NE(report.find("| τ-zero vs τ-HyperNEAT | primary |"), std::string::npos) << report;
    EXPECT_NE(report.find("| τ-zero vs HyperNEAT | primary |"), std::string::npos) << report;
    EXPECT_NE(report.find("| τ-HyperNEAT vs HyperNEAT | secondary |"), std::string::npos) << report;
    const std::string arms = read_text(d / "analysis" / "arm_comparisons.csv");
    EXPECT_EQ(std::count(arms.begin(), arms.end(), '\n'), 4) << arms;  // header + three comparisons
    // Every arm's runs are counted, and the physics named is the study's own (800 Hz), not a constant.
    EXPECT_NE(report.find("Finished runs analysed: 1 τ-zero, 1 τ-HyperNEAT, 1 HyperNEAT.\n"), std::string::npos)
        << report;
    EXPECT_NE(report.find("Bullet 3.24 (double precision, 800 Hz)"), std::string::npos) << report;
  } else if (name == "paper-code") {
    EXPECT_NE(report.find("| a leg that never reverses | not stated | fails the trial (F = 1e-5) | fails (F = 0) |"),
              std::string::npos);
    EXPECT_NE(report.find("small-genome adjustment"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ExperimentVariant,
                         ::testing::Values("free-rhythm", "free-rhythm-tau-zero", "free-rhythm-tau-fixed", "uncapped",
                                           "tau-zero", "speciation-control", "paper-code", "delays",
                                           "delays-random-search", "paper-tau-zero"),
                         [](const auto& variant) {
                           std::string n = variant.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(ExperimentErrors, AnUnknownExperimentIsNamedWithTheKnownOnes) {
  Process p({taugait::test::taugait_bin(), "experiment", "run", "free-rythm", "--out", fresh("unknown").string()});
  EXPECT_EQ(p.wait(60s).value_or(-1), 2) << "bad input";
  EXPECT_NE(p.err().find("no experiment 'free-rythm'"), std::string::npos) << p.err();
  EXPECT_NE(p.err().find("free-rhythm"), std::string::npos) << p.err();
}
