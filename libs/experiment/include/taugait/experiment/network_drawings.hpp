// Drawings of evolved networks as files: DOT text (evolution/network_dot.hpp) rendered by
// Graphviz, and the study's per-champion drawings that report.md shows.
#pragma once

#include <filesystem>
#include <string>

#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/experiment/study_analysis.hpp>

namespace taugait::experiment {

// Writes `dot` beside `out` (same name, .dot) and renders it into `out` (.svg, .png or .pdf) with
// `dot`, or `neato -n2` when the nodes carry fixed positions. False, with the reason in
// `problem`, when Graphviz is missing or fails; a .dot `out` is only written.
bool render_dot(const std::string& dot, const std::filesystem::path& out, bool fixed_positions, std::string& problem);

// The CPPN and substrate drawings of one genome file (titles count what grew and what is
// expressed). Throws BadInput for a file without a method.
std::string genome_cppn_dot(const evolution::GenomeFile& file, const std::string& name);
std::string genome_substrate_dot(const evolution::GenomeFile& file, const evolution::SubstrateLayout& layout,
                                 const std::string& name);

// figures/networks/<method>-<index>-{cppn,substrate}.svg for every analysed run's champion.
// Returns false (after logging why) when Graphviz could not draw them.
bool draw_champion_networks(const std::filesystem::path& study_dir, const StudyAnalysis& analysis);

// The relative path report.md links for a run's drawing (`what`: "cppn" or "substrate").
std::string champion_drawing(const StudyRun& run, const std::string& what);

}  // namespace taugait::experiment
