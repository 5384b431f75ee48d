// report.md of a study: the settings, the wall time and throughput, a "paper vs this study"
// table for each of the seed paper's quantitative claims (mean +- std across runs, with a
// Mann-Whitney U test between the methods where the claim compares them), the figures and the
// gait-coordination result, and what differs from the paper.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <taugait/experiment/study_analysis.hpp>

namespace taugait::experiment {

struct StudyTiming {
  double wall_seconds = 0;     // of the evolution phase, summed over resumed sessions
  double evaluations = 0;      // trials done in it
  unsigned workers = 0;        // evaluation worker processes
  unsigned parallel_runs = 0;  // evolution services at once
  unsigned cores = 0;          // of this machine
  std::string command;         // that regenerates the study
};

void write_timing_file(const std::filesystem::path& study_dir, const StudyTiming& t);
StudyTiming read_timing_file(const std::filesystem::path& study_dir);  // zeros if absent

// The figures scripts/plot_study.py draws into <study>/figures (each as .png and .svg).
inline const std::vector<std::string> kStudyFigures = {"fig5a_fitness",      "fig5b_delays",     "fig6_weights",
                                                       "fig7_joint_signals", "fig8_leg_signals", "coordination",
                                                       "runs_species_cppn"};

// Where `experiment analyze --animations` puts a method's best champion walking (a GIF),
// relative to the study directory; report.md shows it when it exists.
std::string champion_animation(const std::string& method);

// Writes <study>/report.md; returns its path.
std::filesystem::path write_study_report(const std::filesystem::path& study_dir, const StudyAnalysis& analysis,
                                         const StudyTiming& timing);

}  // namespace taugait::experiment
