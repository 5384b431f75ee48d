#include <taugait/experiment/study_report.hpp>

#include <taugait/config/config_set.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/experiment/network_drawings.hpp>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/experiment/arm_comparisons.hpp>
#include <taugait/experiment/effect_size.hpp>
#include <taugait/experiment/multiple_comparisons.hpp>
#include <taugait/experiment/paper_claims.hpp>
#include <taugait/experiment/rank_sum_test.hpp>
#include <taugait/experiment/report_cells.hpp>
#include <taugait/gait/joint_roles.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;

void write_timing_file(const fs::path& dir, const StudyTiming& t) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "wall_seconds" << YAML::Value << t.wall_seconds << YAML::Key << "evaluations"
    << YAML::Value << t.evaluations << YAML::Key << "workers" << YAML::Value << t.workers << YAML::Key
    << "parallel_runs" << YAML::Value << t.parallel_runs << YAML::Key << "cores" << YAML::Value << t.cores << YAML::Key
    << "command" << YAML::Value << t.command << YAML::EndMap;
  evolution::write_file_atomically(dir / "timing.yaml", std::string(e.c_str()) + "\n");
}

StudyTiming read_timing_file(const fs::path& dir) {
  StudyTiming t;
  if (!fs::exists(dir / "timing.yaml")) return t;
  try {
    std::string error;
    const YAML::Node n = YAML::Load(config::read_input_file(dir / "timing.yaml", 1u << 20, "timing file", error));
    t.wall_seconds = n["wall_seconds"].as<double>(0);
    t.evaluations = n["evaluations"].as<double>(0);
    t.workers = n["workers"].as<unsigned>(0);
    t.parallel_runs = n["parallel_runs"].as<unsigned>(0);
    t.cores = n["cores"].as<unsigned>(0);
    t.command = n["command"].as<std::string>("");
  } catch (const YAML::Exception&) {
    // A damaged timing file only loses the timing; the study itself is intact.
  }
  return t;
}

namespace {

std::size_t runs_of(const StudyAnalysis& a, const std::string& method) {
  return static_cast<std::size_t>(
      std::count_if(a.runs.begin(), a.runs.end(), [&](const RunAnalysis& r) { return r.run.method == method; }));
}

std::string duration(double s) {
  const long t = std::lround(s);
  return t >= 3600 ? fmt::format("{} h {:02} min {:02} s", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{} min {:02} s", t / 60, t % 60);
}

}  // namespace

namespace {

// "**method**: best champion run k (F = .., generation g). It ties with runs .. ." and a blank line.
std::string best_champion_line(const std::string& method, const BestChampion& best) {
  std::string tie;
  if (!best.tied.empty()) {
    tie = best.tied.size() > 1 ? " It ties with runs" : " It ties with run";
    for (std::size_t i = 0; i < best.tied.size(); ++i)
      tie += fmt::format("{} {}", i ? "," : "", best.tied[i]->run.index);
    tie += fmt::format(" (all F = {:.4g}); shown is the one found earliest.", best.fitness);
  }
  return fmt::format("**{}**: best champion run {} (F = {:.4g}, generation {}).{}\n\n", method, best.shown->run.index,
                     best.fitness, best.shown->champion.generation, tie);
}

}  // namespace

std::string champion_animation(const std::string& method) {
  return "figures/animations/" + method + "-best.gif";
}

namespace {

// The claim row that is the primary endpoint, when this report tests it (a robust_top10 study's
// primary endpoint is the robustness report's).
std::optional<PaperClaim> primary_claim(const StudyPlan& p) {
  for (PaperClaim& c : paper_claims(p))
    if (!c.primary_when.empty() && c.primary_when == p.primary_endpoint) return std::move(c);
  return std::nullopt;
}

// What every section of the report reads: the study, its plan and trial settings, and the two
// methods compared (the first against the second, whichever the experiment names).
struct Report {
  const fs::path& dir;
  const StudyAnalysis& a;
  const StudyPlan& p;
  std::string H, T, LH, LT, SH, ST;
  std::string last_gens;
  sim::TrialParams tp;
  double physics_hz;  // the study's own physics rate (its config copy), not the default's
  bool capped, final_best, robust_primary;
  // With more than two arms and a primary endpoint this report tests: the first arm against each
  // other arm (The arms compared), computed once. Empty otherwise.
  std::optional<PaperClaim> primary;
  std::vector<ArmComparison> arms;
  std::ostringstream md;

  Report(const fs::path& d, const StudyAnalysis& analysis)
      : dir(d),
        a(analysis),
        p(analysis.plan),
        H(p.methods.at(0)),
        T(p.methods.size() > 1 ? p.methods[1] : p.methods[0]),
        LH(label(H)),
        LT(label(T)),
        SH(short_label(H)),
        ST(short_label(T)),
        tp(sim::load_trial_params(config::ConfigSet(p.config_dir).trial().string())),
        physics_hz(tp.control_rate *
                   sim::load_physics_params(config::ConfigSet(p.config_dir).physics().string()).substeps),
        capped(sim::max_plausible_fitness(tp) <= 10),
        final_best(p.primary_endpoint == "final_best"),
        robust_primary(p.primary_endpoint == "robust_top10") {
    const std::size_t tail = tail_generations(p.generations);
    last_gens = tail == 1 ? "the last generation" : fmt::format("the last {} generations", tail);
    primary = primary_claim(p);
    if (p.methods.size() > 2 && primary) arms = compare_arms(a, primary->measure);
  }
  bool arms_compared_here() const { return !arms.empty(); }
};

void write_title(Report& r) {
  const auto& p = r.p;
  std::vector<std::string> arms;
  for (const auto& m : p.methods) arms.push_back(label(m));
  r.md << "# Study `" << p.name << "`: " << fmt::format("{}", fmt::join(arms, " vs "))
       << " gait learning on the Quadratot\n\n";
  if (!p.description.empty()) r.md << "**Experiment:** " << p.description << ".\n\n";
  if (p.methods.size() > 2 && r.robust_primary)
    r.md << fmt::format(
        "**This study has {} arms ({}); this report compares the first two only, and none of its tests is the "
        "study's primary analysis**: that is the robustness report (`experiment robustness`), which compares the "
        "first arm with each other arm.\n\n",
        p.methods.size(), fmt::join(p.methods, ", "));
  else if (p.methods.size() > 2)
    r.md << fmt::format(
        "**This study has {} arms ({}).** Its primary analysis, the first arm against each other arm under one "
        "Holm family, is the section *The arms compared*; the claims table compares the first two arms "
        "only.\n\n",
        p.methods.size(), fmt::join(p.methods, ", "));
  r.md << (p.name == "paper" ? "Reproduces" : "A variant of")
       << " section 4 of Silva, Sigel and Escobar, *Time delays in a HyperNEAT network to improve gait "
          "learning for legged robots*, in taugait's Bullet simulator.\n\n";
}

void write_settings(Report& r, const StudyTiming& timing) {
  const auto& p = r.p;
  const auto& tp = r.tp;
  r.md << "## Settings\n\n";
  r.md << fmt::format("- methods: {}; {} runs each; {} generations × {} genomes per run\n", fmt::join(p.methods, ", "),
                      p.runs, p.generations, p.population);
  r.md << fmt::format("- seeds: run k of each method uses seed {} + k − 1 (the methods share seeds)\n", p.seed);
  std::error_code ec;
  const fs::path configs = fs::proximate(fs::absolute(p.config_dir), fs::absolute(r.dir), ec);
  r.md << fmt::format(
      "- NEAT parameters: `{}` (Table 1); robot, simulator and substrate: `{}` (relative to this "
      "report)\n",
      fs::path(p.neat_config).filename().string(), ec ? p.config_dir : configs.generic_string());
  r.md << fmt::format("- trial: {} s at {} Hz after {} s settling, fitness {}, a fall scores 0\n", tp.duration,
                      tp.control_rate, tp.settle_time,
                      tp.combine == sim::FitnessCombination::min ? "F = min(F_d, F_m) (paper eqs. 1-3)"
                                                                 : "F = F_d F_m / 10 (F_d not capped past the target)");
  r.md << fmt::format("- primary endpoint (fixed in the experiment before the runs): {}\n",
                      r.robust_primary ? std::string("the share of each run's final best 10 genomes that keep F ≥ 5 in "
                                                     "≥ 90 of 100 perturbations (`experiment robustness`; not in this "
                                                     "report, whose rows are all secondary)")
                      : r.final_best   ? std::string("best F of the last generation")
                                       : fmt::format("population mean F over {}", r.last_gens));
  r.md << "- the study's own configs (every file the runs read): `configs/` beside this report\n";
  if (!timing.command.empty()) r.md << "- regenerate with: `" << timing.command << "`\n";
}

// One study, one binary: says which runs were not, from each run's own session records.
void write_provenance(Report& r) {
  r.md << "\n## Which binary computed each run\n\n";
  std::size_t same = 0, unrecorded = 0;
  std::vector<std::string> other;
  for (const auto& run : r.a.runs) {
    const RunProvenance pv = read_run_provenance(run.run.dir);
    if (pv.commits.empty()) {
      ++unrecorded;
      continue;
    }
    const bool all_same =
        std::all_of(pv.commits.begin(), pv.commits.end(), [&](const std::string& c) { return c == r.p.source_commit; });
    if (all_same && !pv.other_binary) {
      ++same;
      continue;
    }
    other.push_back(fmt::format("{} ({} session{}: {}{})", run.run.id(), pv.commits.size(),
                                pv.commits.size() == 1 ? "" : "s", fmt::join(pv.commits, ", "),
                                pv.other_binary ? "; resumed with --allow-other-binary" : ""));
  }
  const std::string commit = r.p.source_commit.empty() ? "(not recorded)" : r.p.source_commit;
  const std::size_t runs = r.a.runs.size();
  if (unrecorded < runs)
    r.md << fmt::format(
        "- {} of {} runs with session records were computed in every session by the study's commit {}.\n", same,
        runs - unrecorded, commit);
  if (unrecorded)
    r.md << fmt::format(
        "- {} of {} analysed runs predate session records: the study was begun by commit {}, but which binary "
        "resumed a run is not recorded.\n",
        unrecorded, runs, commit);
  if (!other.empty()) r.md << fmt::format("- **Computed by another binary**: {}.\n", fmt::join(other, "; "));
}

void write_wall_time(Report& r, const StudyTiming& timing) {
  r.md << "\n## Wall time\n\n";
  if (timing.wall_seconds > 0) {
    r.md << fmt::format(
        "{} for the evolution of all {} runs ({:.0f} trials, {:.1f} trials/s) with {} worker process(es) and {} "
        "evolution service(s) at once on {} core(s). The paper's set-up needed more than 16 hours per run.\n\n",
        duration(timing.wall_seconds), r.p.methods.size() * r.p.runs, timing.evaluations,
        timing.evaluations / timing.wall_seconds, timing.workers, timing.parallel_runs, timing.cores);
  } else {
    r.md << "No timing recorded (timing.yaml is missing).\n\n";
  }
  std::vector<std::string> per_arm;
  for (const auto& m : r.p.methods) per_arm.push_back(fmt::format("{} {}", runs_of(r.a, m), label(m)));
  r.md << fmt::format("Finished runs analysed: {}.\n\n", fmt::join(per_arm, ", "));
}

// One row of the claims table, its cells computed; p is NaN for a row with no test.
struct ClaimRow {
  std::string claim, paper, h_cell, t_cell, test = "–", effect = "–";
  double p = std::numeric_limits<double>::quiet_NaN();
  bool primary = false;
};

// The row of `c` in this study, or nothing when it does not apply (a τ row without τ-HyperNEAT, a
// row of final-population genomes when no run kept them).
std::optional<ClaimRow> claim_row(const Report& r, const PaperClaim& c) {
  const bool primary = !c.primary_when.empty() && c.primary_when == r.p.primary_endpoint;
  const std::string claim = (primary ? "**primary endpoint**: " : "") + c.claim;
  if (c.columns == PaperClaim::Columns::tau_only) {
    if (std::count(r.p.methods.begin(), r.p.methods.end(), "tau-hyperneat") == 0) return std::nullopt;
    // In the column of whichever compared method is τ-HyperNEAT.
    const std::string cell = mean_std(method_values(r.a, "tau-hyperneat", c.measure), c.format) + c.unit;
    return r.H == "tau-hyperneat" ? ClaimRow{claim, c.paper, cell, "–"} : ClaimRow{claim, c.paper, "–", cell};
  }
  const auto h = method_values(r.a, r.H, c.measure), t = method_values(r.a, r.T, c.measure);
  // Runs without the measure (no gait, no final population) are said, not silently dropped.
  std::string label = claim;
  if (c.eligible) {
    auto eligible = [&](const std::string& m) {
      return std::count_if(r.a.runs.begin(), r.a.runs.end(),
                           [&](const RunAnalysis& run) { return run.run.method == m && c.eligible(run); });
    };
    if (eligible(r.H) == 0 && eligible(r.T) == 0) return std::nullopt;
    label += fmt::format(" (one value per run; runs with a moving one: {} of {} {}, {} of {} {})", h.size(),
                         eligible(r.H), r.SH, t.size(), eligible(r.T), r.ST);
  } else if (h.size() < runs_of(r.a, r.H) || t.size() < runs_of(r.a, r.T)) {
    label += fmt::format(" (measured where the champion moves: {} of {} {} runs, {} of {} {} runs)", h.size(),
                         runs_of(r.a, r.H), r.SH, t.size(), runs_of(r.a, r.T), r.ST);
  }
  ClaimRow row{label, c.paper, mean_std(h, c.format), mean_std(t, c.format)};
  row.primary = primary;
  row.test = test_cell(h, t);
  row.effect = effect_cell(h, t);
  row.p = rank_test_p(h, t);
  return row;
}

void write_claims(Report& r) {
  r.md << "## The paper's claims vs this study\n\n";
  r.md << fmt::format(
      "Mean ± standard deviation across runs (one value per run). The test compares the two methods' runs with "
      "the two-sided Mann-Whitney U test (exact for these sample sizes). Effect sizes, {0} minus {1}: Cliff's δ "
      "(P({2} > {3}) − P({2} < {3})); the Hodges-Lehmann shift (median pairwise difference) with its "
      "distribution-free interval and exact coverage; a 95 % percentile bootstrap interval of the difference of "
      "means over runs (10 000 resamples, seed 1); and the runs per method a two-sided rank test at α = 0.05 would "
      "need for 80 % power at the observed P({2} > {3}) (Noether). With {4} runs per method the smallest possible "
      "two-sided p is {5:.2g}.\n\n",
      r.LH, r.LT, r.SH, r.ST, r.p.runs, smallest_two_sided_p(r.p.runs, r.p.runs));
  // The rows are collected first: a secondary row's Holm-adjusted p depends on all the others.
  std::vector<ClaimRow> rows;
  for (const PaperClaim& c : paper_claims(r.p))
    if (auto row = claim_row(r, c)) rows.push_back(std::move(*row));
  // Holm over the secondary rows that test something; the primary endpoint's p stands alone.
  std::vector<double> row_p;
  std::vector<bool> row_primary;
  for (const auto& row : rows) row_p.push_back(row.p), row_primary.push_back(row.primary);
  std::vector<double> holm = holm_adjusted_secondary(row_p, row_primary);
  const auto secondary_tests = std::count_if(holm.begin(), holm.end(), [](double x) { return !std::isnan(x); });
  // With more arms the primary row is the first of the primary family (The arms compared), and
  // its Holm p is that family's.
  if (r.arms_compared_here()) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i].primary) holm[i] = r.arms.front().holm;
  }
  r.md << fmt::format(
      "{} The other rows are secondary: beside each of their p is its Holm "
      "adjustment over the {} secondary tests of this table (family-wise error rate α = 0.05; the rows share runs, "
      "which Holm allows). A secondary row is evidence of a difference only if its Holm p is below 0.05.\n\n",
      r.arms_compared_here() ? "The primary endpoint's row is the first of the primary comparisons in *The arms "
                               "compared*; beside its p is its Holm p over that family."
                             : "The primary endpoint's p stands alone.",
      secondary_tests);
  r.md << fmt::format("| claim | paper | {0} | {1} | {0} vs {1} | effect ({2} − {3}) |\n|---|---|---|---|---|---|\n",
                      r.LH, r.LT, r.SH, r.ST);
  for (std::size_t i = 0; i < rows.size(); ++i)
    r.md << "| " << rows[i].claim << " | " << rows[i].paper << " | " << rows[i].h_cell << " | " << rows[i].t_cell
         << " | " << with_holm(rows[i].test, holm[i]) << " | " << rows[i].effect << " |\n";
}

// Species counts judged by the rank test and Cliff's delta, not by whether the ranges touch: one
// outlying run makes ranges overlap while nearly every pair of runs is still ordered one way.
void write_speciation_confound(Report& r) {
  const auto hs = method_values(r.a, r.H, [](const RunAnalysis& run) { return run.last20_species; });
  const auto ts = method_values(r.a, r.T, [](const RunAnalysis& run) { return run.last20_species; });
  if (hs.empty() || ts.empty() || r.H == r.T) return;
  const Summary h = summarize(hs), t = summarize(ts);
  // A confound when the difference is both significant and large (|delta| >= 0.474, Romano et
  // al.'s "large").
  const double delta = cliffs_delta(hs, ts);
  const bool apart = std::abs(delta) >= 0.474 && rank_test_p(hs, ts) < 0.05;
  r.md << fmt::format(
      "\nSpecies over {}: {} {:.1f}–{:.1f} (mean {:.1f}), {} {:.1f}–{:.1f} (mean {:.1f}); {}, "
      "Cliff's δ = {:+.2f} ({} − {}). ",
      r.last_gens, r.LH, h.min, h.max, h.mean, r.LT, t.min, t.max, t.mean, test_cell(hs, ts), delta, r.SH, r.ST);
  r.md << (apart ? "Fitness is shared within species and parents are drawn per species, so a method that splits its "
                   "population into more, smaller species has a different selection pressure. When the species "
                   "counts differ this much, the compatibility distance (which counts genes: a τ CPPN has twice the "
                   "connections) confounds the comparison of population mean F; it is not evidence about the "
                   "delays. The speciation-control experiment (a target species count for both methods) separates "
                   "the two.\n"
                 : "The difference is small or not significant (|δ| < 0.47 or p ≥ 0.05): speciation is not a large "
                   "confound here.\n");
}

// The first arm against each other arm (the primary family), when there are more than two.
void write_arms_compared(Report& r) {
  if (!r.arms_compared_here()) return;
  r.md << arm_comparisons_section(r.a, r.arms, r.primary->measure, r.primary->claim);
  write_arm_comparisons_csv(r.dir / "analysis" / "arm_comparisons.csv", r.arms);
}

void write_each_run(Report& r) {
  r.md << "\n## Each run: when it reached the ceiling, speciation, CPPN size\n\n";
  if (!r.capped) {
    r.md << "This study's fitness has no ceiling (F_d grows past the target distance), so no run can be at one: "
            "best F and the champion's F stay informative, and the primary endpoint is the last generation's best "
            "F.\n\n";
  } else {
    std::size_t at_ceiling = 0;
    for (const auto& run : r.a.runs) at_ceiling += run.first_at_ceiling >= 0;
    r.md << fmt::format(
        "{} of {} runs reach the fitness ceiling F = 10. From the first generation at the ceiling on, best F and "
        "the champion's F carry no information: the champion is the first genome to touch the cap (later ones "
        "that tie do not replace it). The population mean F stays informative, hence the primary endpoint "
        "above.\n\n",
        at_ceiling, r.a.runs.size());
  }
  r.md << "| method | run | first generation at F = 10 | champion's generation | mean species, " << r.last_gens
       << " | CPPN "
          "hidden nodes (mean, last gen.) | CPPN connections (mean, last gen.) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& run : r.a.runs)
    r.md << fmt::format("| {} | {} | {} | {} | {:.1f} | {:.2f} | {:.1f} |\n", run.run.method, run.run.index,
                        !r.capped                  ? std::string("– (no ceiling)")
                        : run.first_at_ceiling < 0 ? std::string("never")
                                                   : std::to_string(run.first_at_ceiling),
                        run.champion.generation, run.last20_species, run.final_hidden, run.final_connections);
  write_speciation_confound(r);
}

// Colours as scripts/plot_study.py's COLOR draws them.
const char* plot_colour(const std::string& m) {
  return m == "hyperneat"         ? "blue"
         : m == "tau-hyperneat"   ? "orange"
         : m == "tau-zero"        ? "green"
         : m == "hyperneat-leaky" ? "brown"
                                  : "purple";
}

void write_figures(Report& r) {
  r.md << "\n## Figures\n\n";
  const std::string fig5a = std::string(
                                "Fig. 5a: fitness per generation: each run's population mean (thin), mean ± "
                                "std across runs ") +
                            (r.capped ? "clipped to [0, 10]" : "(no ceiling)") +
                            " (population mean F solid, best F dashed)";
  // Only this study's methods are named.
  std::vector<std::string> keyed;
  for (const auto& m : r.p.methods) keyed.push_back(label(m) + " " + plot_colour(m));
  const std::string fig8 =
      fmt::format("Fig. 8: the same signals by leg ({}; dark = hip, light = knee)", fmt::join(keyed, ", "));
  const char* captions[] = {
      fig5a.c_str(),
      "Fig. 5b: delays of the τ-HyperNEAT champions' expressed connections, in ticks (1/160 s) and ms, pooled "
      "over all champions (the claims table takes each champion's share first, then the mean over runs, so its "
      "numbers differ a little)",
      "Fig. 6: connection weights of the champions, per method",
      "Fig. 7: the best champion of each method as named above (highest F; of a tie, the one found earliest): "
      "commanded joint signals, proximal (hips) and distal (knees)",
      fig8.c_str(),
      "Coordination: per champion, the hips' phase shift 1 − R and the lag of every pair of legs",
      "Per run: species, mean CPPN connections and mean CPPN hidden nodes over the generations"};
  static_assert(std::size(captions) == 7);
  for (std::size_t i = 0; i < kStudyFigures.size(); ++i) {
    const std::string f = "figures/" + kStudyFigures[i];
    if (fs::exists(r.dir / (f + ".png"))) {
      r.md << "![" << captions[i] << "](" << f << ".png)\n\n*" << captions[i] << "* ([SVG](" << f << ".svg))\n\n";
    } else {
      r.md << "*" << captions[i] << ": not drawn (see figures/plot.log).*\n\n";
    }
  }
}

// The gaits themselves: each method's best champion walking (experiment analyze --animations).
void write_gaits(Report& r) {
  bool animated = false;
  for (const std::string& method : r.p.methods) animated |= fs::exists(r.dir / champion_animation(method));
  if (!animated) return;
  r.md << "## Gaits\n\n"
       << "Each method's best champion walking: its trial replayed in the simulator and drawn by `taugait render` "
          "(the URDF's collision shapes, the torso's trail in red, a 10 cm grid).\n\n";
  for (const std::string& method : r.p.methods) {
    const BestChampion best = best_champion(r.a, method);
    if (!best.shown || !fs::exists(r.dir / champion_animation(method))) continue;
    r.md << best_champion_line(method, best);
    r.md << "![" << method << " best champion walking](" << champion_animation(method) << ")\n\n";
  }
}

// What evolution built: each method's best champion drawn (ties named), every run's linked.
void write_networks(Report& r) {
  if (!fs::exists(r.dir / "figures" / "networks")) return;
  r.md << "## Networks\n\n"
       << "The champions' CPPNs (inputs on top, outputs named by what they paint, edge colour = sign, width = |w|) "
          "and the substrates they decode to, at the grid coordinates of configs/substrate (links coloured and "
          "sized by weight; τ delays in the SVG tooltips).\n\n";
  for (const std::string& method : r.p.methods) {
    const BestChampion best = best_champion(r.a, method);
    if (!best.shown) continue;
    r.md << best_champion_line(method, best);
    r.md << "![" << method << " champion CPPN](" << champion_drawing(best.shown->run, "cppn") << ")\n\n";
    r.md << "![" << method << " champion substrate](" << champion_drawing(best.shown->run, "substrate") << ")\n\n";
  }
  r.md << "Every run's champion: ";
  for (std::size_t i = 0; i < r.a.runs.size(); ++i) {
    const auto& run = r.a.runs[i].run;
    r.md << (i ? ", " : "") << run.id() << " ([CPPN](" << champion_drawing(run, "cppn") << "), [substrate]("
         << champion_drawing(run, "substrate") << "))";
  }
  r.md << ".\n\n";
}

void write_coordination_table(Report& r) {
  r.md << "## Gait coordination\n\n";
  r.md << "The paper judged coordination by eye from Figures 7 and 8. Here each champion's trial is replayed and "
          "its commanded hip angles analysed: the legs' common dominant frequency f* is the peak of their summed "
          "Hann-windowed spectrum (after the first second); at f* each leg has an amplitude a_k and a phase φ_k. The "
          "synchrony R = |Σ a_k e^{iφ_k}| / Σ a_k is 1 when all legs swing together and 0 for a balanced gait (trot, "
          "four-beat walk); the phase shift is 1 − R. The lag of two legs is |φ_i − φ_j| / 2π in cycles (0 in "
          "phase, 0.5 anti-phase). Legs with less than 1 mrad of motion at f* take no part.\n\n";
  r.md << "| method | run | F | f* (Hz) | phase shift 1 − R | mean lag | UL-LL | UL-LR | UL-UR | LL-LR | LL-UR | "
          "LR-UR |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& run : r.a.runs) {
    const auto& c = run.champion.proximal;
    if (!c.valid) {
      r.md << fmt::format(
          "| {} | {} | {:.3f} | – | no gait: fewer than two hips swing ≥ 1 mrad at a common frequency | – |",
          run.run.method, run.run.index, run.champion.fitness);
      for (std::size_t k = 0; k < c.pair_lag.size(); ++k) r.md << " – |";
      r.md << "\n";
      continue;
    }
    r.md << fmt::format("| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f}", run.run.method, run.run.index,
                        run.champion.fitness, c.frequency, c.phase_shift(), c.mean_pair_lag);
    for (double lag : c.pair_lag) r.md << (std::isnan(lag) ? std::string(" | still") : fmt::format(" | {:.2f}", lag));
    r.md << " |\n";
  }
}

// The hips' phase shift of the two methods' champions, tested (the paper's by-eye impression).
void write_coordination_test(Report& r) {
  const RunMeasure hips = champion_hips_phase_shift;
  const auto h = method_values(r.a, r.H, hips), t = method_values(r.a, r.T, hips);
  if (h.size() < runs_of(r.a, r.H) || t.size() < runs_of(r.a, r.T))
    r.md << fmt::format(
        "\nChampions with fewer than two hips swinging at least 1 mrad at a common frequency have no gait to measure "
        "and take no part: {} of {} {} "
        "runs and {} of {} {} runs have one.",
        h.size(), runs_of(r.a, r.H), r.LH, t.size(), runs_of(r.a, r.T), r.LT);
  if (h.size() < 2 || t.size() < 2) {
    r.md << " Too few to compare the methods' coordination.\n";
    return;
  }
  const RankSumTest test = mann_whitney_u(t, h);
  const Summary sh = summarize(h), st = summarize(t);
  r.md << fmt::format(
      "\nPhase shift of the hips: {4} {0:.3f} ± {1:.3f}, {5} {2:.3f} ± {3:.3f}. {6} test, {4} vs {5}: U = {7:.1f} "
      "of {8}, P({9} > {10}) = {11:.2f}, two-sided p = {12:.3g}. ",
      st.mean, st.stddev, sh.mean, sh.stddev, r.LT, r.LH, test.method(), test.u, test.n1 * test.n2, r.ST, r.SH,
      test.effect, test.p_two_sided);
  const bool paper_pair = r.H == "hyperneat" && r.T == "tau-hyperneat";
  r.md << (test.p_two_sided < 0.05
               ? fmt::format("The {} gaits are significantly more phase-shifted (α = 0.05){}.\n",
                             st.mean > sh.mean ? r.LT : r.LH,
                             !paper_pair         ? ""
                             : st.mean > sh.mean ? ", as the paper saw by eye"
                                                 : ": the opposite of the paper's impression")
               : fmt::format("The difference is not significant at α = 0.05 with these runs: this study does "
                             "not confirm the paper's visual impression (nor refute it; with {} and {} runs the "
                             "smallest possible two-sided p is {:.3g}).\n",
                             test.n1, test.n2, smallest_two_sided_p(test.n1, test.n2)));
}

// Every choice where the paper's text and its code disagree, and which one this study made; then
// the experiments' own departures from the paper (each the same in text and code).
void write_choices_table(Report& r) {
  const auto& p = r.p;
  const auto& tp = r.tp;
  const evolution::NeatConfig nc = evolution::load_neat_config(p.neat_config);
  const bool reversals = tp.frequency_unit == sim::FrequencyUnit::reversals;
  r.md << "| choice | paper's text | paper's code | this study |\n|---|---|---|---|\n";
  r.md << fmt::format(
      "| leg frequency φ | cycles/s, target 1.32 Hz, σ 0.7 | direction changes/s, target 2.64, σ 0.7 "
      "(half as wide in cycles) | {}, target {}, σ {} |\n",
      reversals ? "direction changes/s" : "cycles/s", tp.target_frequency, tp.frequency_sigma);
  r.md << fmt::format("| motor commands | not stated (network at 160 Hz) | mean of 4 ticks, at 40 Hz | {} |\n",
                      tp.command_averaging == 1 ? std::string("every tick, 160 Hz")
                                                : fmt::format("mean of {} ticks", tp.command_averaging));
  r.md << fmt::format("| distance measured | over the trial | from 1 s | from {} s |\n", tp.distance_window_start);
  r.md << fmt::format("| reversals counted | not stated | from 1 s, every direction change | from {} s, {} |\n",
                      tp.frequency_window_start,
                      tp.frequency_rule == sim::FrequencyRule::window
                          ? fmt::format("over the whole window, hysteresis {} rad", tp.frequency_hysteresis)
                          : fmt::format("**sustained: the quieter half's rate unless both halves of the window hold "
                                        "as many reversals (± 1)**, "
                                        "hysteresis {} rad",
                                        tp.frequency_hysteresis));
  r.md << fmt::format("| a leg that never reverses | not stated | fails the trial (F = 1e-5) | {} |\n",
                      tp.still_leg_fails ? "fails (F = 0)" : "scores low, does not fail");
  r.md << fmt::format(
      "| compatibility distance | Stanley's NEAT | weight term ÷ c3 for genomes of ≤ 10 genes; "
      "enabled genes only | {}{} |\n",
      nc.distance_small_weight_adjust ? "small-genome adjustment" : "Stanley's",
      nc.distance_enabled_only ? ", enabled genes only" : "");
  const evolution::SubstrateLayout layout = gait::load_gait_substrate(config::ConfigSet(p.config_dir).substrate());
  r.md << fmt::format("| rhythm | sin/cos inputs at {} Hz | the same | {} |\n", 1.32,
                      layout.oscillator
                          ? fmt::format("sin/cos inputs at {} Hz", layout.gait_frequency)
                          : std::string("**no oscillator: the sin/cos cells carry a constant 1** (free rhythm)"));
  r.md << fmt::format("| F_d past the target distance | 10 (saturates) | the same | {} |\n",
                      tp.distance_cap ? "10 (saturates)" : "**10 d / target, uncapped**");
  r.md << fmt::format("| F from F_d and F_m | min | the same | {} |\n",
                      tp.combine == sim::FitnessCombination::min ? "min" : "**F_d F_m / 10**");
  if (nc.selection == evolution::SelectionScheme::random_search)
    r.md << "| selection | NEAT (species, offspring by fitness) | the same | **random search: no selection, each "
            "generation drawn from the initial prior** |\n";
  r.md << fmt::format("| species | fixed threshold | the same | {} |\n",
                      nc.target_species ? fmt::format("**threshold adjusted toward {} species**", nc.target_species)
                                        : std::string("fixed threshold"));
  auto has = [&](const char* method) { return std::count(p.methods.begin(), p.methods.end(), method) > 0; };
  if (has("tau-zero")) r.md << "| τ-zero | – | – | **τ-HyperNEAT's CPPNs with every delay forced to 0** |\n";
  if (has("hyperneat-leaky"))
    r.md << "| HyperNEAT-leaky | – | – | **HyperNEAT's CPPNs on a substrate of leaky-integrator nodes (time constant "
         << layout.leak_ticks << " ticks), no delays** |\n";
  if (has("tau-fixed"))
    r.md << "| τ-fixed | – | – | **τ-HyperNEAT's CPPNs with each link's delay fixed by its place (uniform over 0 to "
         << layout.max_delay_ticks << " ticks, the same in every genome), not painted** |\n";
  r.md << "\n";
}

void write_differences(Report& r) {
  r.md << "\n## What differs from the paper, and why\n\n";
  write_choices_table(r);
  r.md << fmt::format(
      "- **Simulator and robot model.** The paper used V-REP with its Quadratot model; this study uses Bullet "
      "3.24 (double precision, {:g} Hz) with a URDF built from the robot's published dimensions, where masses, "
      "inertias and friction are estimates (marked [E] in configs/robot/quadratot.urdf), and an explicit AX-12A "
      "DC-motor model. Absolute distances and therefore F_d differ.\n",
      r.physics_hz);
  r.md << "- **Falls.** A trial in which a torso half touches the ground scores F = 0, as in the paper's code (any "
          "collision fails the trial). This pulls the population mean down; the paper does not say how many of its "
          "trials fell.\n";
  r.md << "- **NEAT parameters.** configs/neat/paper.yaml is Table 1; where the paper is silent it follows Stanley's "
          "NEAT. The reference code (mjescobar/NEAT v2) deviates from Table 1 in ways listed in "
          "configs/neat/paper-code.yaml (add-link 0.0009, summed weight differences, roulette over the whole "
          "population, union crossover, blend weight mutation, no elitism); its identity-activation and back-link "
          "evaluation bugs are not reproduced.\n";
  r.md << "- **Substrate layout.** Which grid cell carries which joint is not in the paper; ours lays the joints "
          "out as the robot's (configs/substrate/quadratot.yaml), drawn as seen from below: read against the "
          "URDF's frame it is the mirror image of the top view, and HyperNEAT's geometry is mirrored with it.\n";
  r.md << "- **Signals.** Figures 7 and 8 and the coordination metric use the commanded joint angles (the signals "
          "delivered to the motors, as in the paper's figures), not the measured ones; both are in "
          "analysis/signals/.\n";
  r.md << "- **Champions.** The paper's Fig. 5b shows one champion; here the delays of all τ-HyperNEAT runs' "
          "champions are pooled and also summarised per run.\n";
}

void write_files_list(Report& r) {
  r.md << "\n## Files\n\n";
  r.md << "- `<method>-<k>/`: each run's directory (generations.csv with best/mean/std of F, F_d, F_m per "
          "generation; champion.genome.yaml; checkpoint.yaml)\n";
  r.md << "- `analysis/runs.csv`, `analysis/fitness_by_generation.csv`, `analysis/champion_links.csv`, "
          "`analysis/coordination.csv`, `analysis/signals/<run>.csv`\n";
  r.md << "- `figures/`: the figures above, PNG and SVG\n";
}

}  // namespace

fs::path write_study_report(const fs::path& dir, const StudyAnalysis& a, const StudyTiming& timing) {
  Report r(dir, a);
  write_title(r);
  write_settings(r, timing);
  write_provenance(r);
  write_wall_time(r, timing);
  write_claims(r);
  write_arms_compared(r);
  write_each_run(r);
  write_figures(r);
  write_gaits(r);
  write_networks(r);
  write_coordination_table(r);
  write_coordination_test(r);
  write_differences(r);
  write_files_list(r);
  fs::path file = dir / "report.md";
  evolution::write_file_atomically(file, r.md.str());
  return file;
}

}  // namespace taugait::experiment
