#include <taugait/experiment/robustness.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include <taugait/errors/errors.hpp>
#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/random.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/experiment/multiple_comparisons.hpp>
#include <taugait/experiment/report_cells.hpp>
#include <taugait/experiment/study_analysis.hpp>
#include <taugait/gait/gait.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;
namespace ev = evolution;

std::vector<Perturbation> draw_perturbations(std::size_t count, std::size_t links, std::uint64_t seed,
                                             const PerturbationRanges& r) {
  ev::Rng rng(seed);
  std::vector<Perturbation> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    Perturbation& p = out[i];
    p.friction = ev::uniform(rng, 1 - r.friction, 1 + r.friction);
    for (std::size_t l = 0; l < links; ++l) p.link_mass.push_back(ev::uniform(rng, 1 - r.mass, 1 + r.mass));
    p.torque = ev::uniform(rng, 1 - r.torque_drop, 1.0);
    p.latency_ticks = static_cast<int>(ev::below(rng, static_cast<std::uint64_t>(r.max_latency_ticks) + 1));
    p.substeps = i % 2 ? r.fine_substeps : 0;
  }
  return out;
}

sim::SimSetup perturbed(const sim::SimSetup& nominal, const Perturbation& p) {
  sim::SimSetup s = nominal;
  s.physics.ground_friction *= p.friction;
  s.physics.foot_friction *= p.friction;
  s.physics.link_friction *= p.friction;
  for (std::size_t l = 0; l < p.link_mass.size() && l < s.model.links.size(); ++l) {
    s.model.links[l].mass *= p.link_mass[l];
    s.model.links[l].inertia *= p.link_mass[l];  // the same shape, denser or lighter
  }
  s.servo.stall_torque *= p.torque;
  s.trial.command_latency_ticks += p.latency_ticks;
  // A finer step of the same contact law (erp scaled to keep erp/dt), not a stiffer one.
  if (p.substeps > 0) s.physics = sim::at_substeps(s.physics, p.substeps);
  return s;
}

double GenomeRobustness::kept() const {
  if (!(nominal > 0) || perturbed.empty()) return 0;
  double sum = 0;
  for (double f : perturbed) sum += f / nominal;
  return sum / static_cast<double>(perturbed.size());
}

double GenomeRobustness::perturbed_mean() const {
  if (perturbed.empty()) return 0;
  double sum = 0;
  for (double f : perturbed) sum += f;
  return sum / static_cast<double>(perturbed.size());
}

bool robust(const GenomeRobustness& g) {
  if (g.perturbed.empty()) return false;
  const auto kept = std::count_if(g.perturbed.begin(), g.perturbed.end(), [](double f) { return f >= kRobustFitness; });
  // Counted, not averaged: 90 of 100 is robust, 89 is not (no rounding at the line).
  return static_cast<double>(kept) >= kRobustShare * static_cast<double>(g.perturbed.size()) - 1e-9;
}

std::map<std::pair<std::string, std::uint32_t>, double> robust_share(const StudyRobustness& r) {
  std::map<std::pair<std::string, std::uint32_t>, std::pair<int, int>> counts;  // robust, of
  for (const auto& g : r.genomes) {
    if (g.kind == "champion") continue;
    auto& [yes, of] = counts[{g.run.method, g.run.index}];
    yes += robust(g), ++of;
  }
  std::map<std::pair<std::string, std::uint32_t>, double> share;
  for (const auto& [key, c] : counts) share[key] = static_cast<double>(c.first) / c.second;
  return share;
}

double late_hip_amplitude(const sim::TrialSignals& signals, double window_start, const sim::RobotModel& model) {
  if (signals.time.empty()) return 0;
  const double mid = window_start + (signals.time.back() - window_start) / 2;
  double largest = 0;
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const std::string& name = model.joints[j].name;
    if (name.size() < 4 || name.compare(name.size() - 4, 4, "_hip") != 0) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t t = 0; t < signals.time.size(); ++t) {
      if (signals.time[t] < mid) continue;
      lo = std::min(lo, signals.command[t][j]);
      hi = std::max(hi, signals.command[t][j]);
    }
    if (hi >= lo) largest = std::max(largest, (hi - lo) / 2);
  }
  return largest;
}

namespace {

// The pre-registered secondary endpoints of a robust_top10 study (its PREREGISTRATION.md): per
// run the population's mean F over the last 20 generations, the last generation's best F, the
// champion's F at the fine physics, the share of its final best genomes whose hips still swing
// kSustainedHipAmplitude in the window's second half, and the species over the last 20
// generations (a confound check); the first method against each other one, Holm over all of
// these tests together, values per run in robustness/secondary.csv.
void secondary_section(std::ostringstream& md, const fs::path& dir, const StudyRobustness& r) {
  struct PerRun {
    RunTail tail;
    double champion_fine = 0, sustained = 0;
    int top = 0;
  };
  std::map<std::pair<std::string, std::uint32_t>, PerRun> runs;
  for (const auto& g : r.genomes) {
    PerRun& p = runs[{g.run.method, g.run.index}];
    if (g.kind == "champion") {
      p.tail = read_run_tail(g.run.dir);
      p.champion_fine = g.fine_nominal;
    } else {
      p.sustained += g.late_hip_amplitude >= kSustainedHipAmplitude, ++p.top;
    }
  }
  for (auto& [key, p] : runs)
    if (p.top) p.sustained /= p.top;
  std::ostringstream csv;
  csv << "method,run,last20_mean,final_best,champion_fine_fitness,sustained_share,last20_species\n";
  for (const auto& [key, p] : runs)
    csv << fmt::format("{},{},{},{},{},{},{}\n", key.first, key.second, p.tail.last20_mean, p.tail.final_best,
                       p.champion_fine, p.sustained, p.tail.last20_species);
  ev::write_file_atomically(dir / "robustness" / "secondary.csv", csv.str());

  struct Endpoint {
    std::string what;
    double (*value)(const PerRun&);
  };
  const std::vector<Endpoint> endpoints{
      {"population mean F, last 20 generations", [](const PerRun& p) { return p.tail.last20_mean; }},
      {"best F, last generation", [](const PerRun& p) { return p.tail.final_best; }},
      {fmt::format("champion's F at {:.0f} Hz", 160.0 * PerturbationRanges{}.fine_substeps),
       [](const PerRun& p) { return p.champion_fine; }},
      {fmt::format("share of the final best {} whose hips swing ≥ {:.0f} mrad late in the window", r.options.top,
                   1000 * kSustainedHipAmplitude),
       [](const PerRun& p) { return p.sustained; }},
      {"species, last 20 generations (confound check)", [](const PerRun& p) { return p.tail.last20_species; }}};
  const auto& methods = r.plan.methods;
  const std::string ref = methods.at(0);
  auto of = [&](const std::string& m, const Endpoint& e) {
    std::vector<double> v;
    for (const auto& [key, p] : runs)
      if (key.first == m) v.push_back(e.value(p));
    return v;
  };
  std::vector<double> p;
  for (const auto& e : endpoints)
    for (std::size_t i = 1; i < methods.size(); ++i) p.push_back(rank_test_p(of(ref, e), of(methods[i], e)));
  const std::vector<double> holm = holm_adjusted_secondary(p, std::vector<bool>(p.size(), false));
  md << "## Secondary endpoints (pre-registered)\n\n";
  md << fmt::format(
      "Per run (`secondary.csv`); {} against each other arm; two-sided Mann-Whitney U; Holm over all {} secondary "
      "tests together. Each is secondary: it qualifies the primary endpoint and decides nothing on its own.\n\n",
      label(ref), p.size());
  md << fmt::format(
      "| endpoint | other arm | {} | that arm | test | Holm p | effect ({} − other) |\n"
      "|---|---|---|---|---|---|---|\n",
      label(ref), short_label(ref));
  std::size_t k = 0;
  for (const auto& e : endpoints) {
    for (std::size_t i = 1; i < methods.size(); ++i, ++k) {
      const auto a = of(ref, e), b = of(methods[i], e);
      md << fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", e.what, label(methods[i]), mean_std(a), mean_std(b),
                        test_cell(a, b), std::isnan(holm[k]) ? std::string("–") : fmt::format("{:.3g}", holm[k]),
                        effect_cell(a, b));
    }
  }
  md << "\n";
}

// The pre-registered robust_top10 analysis: the first method against each other one, Holm over
// those comparisons, and the per-run values in robustness/robust_top10.csv.
void robust_top10_section(std::ostringstream& md, const fs::path& dir, const StudyRobustness& r) {
  const auto share = robust_share(r);
  std::ostringstream csv;
  csv << "method,run,robust_share\n";
  for (const auto& [key, v] : share) csv << fmt::format("{},{},{}\n", key.first, key.second, v);
  ev::write_file_atomically(dir / "robustness" / "robust_top10.csv", csv.str());
  auto of = [&](const std::string& m) {
    std::vector<double> v;
    for (const auto& [key, x] : share)
      if (key.first == m) v.push_back(x);
    return v;
  };
  const auto& methods = r.plan.methods;
  const std::string ref = methods.at(0);
  std::vector<double> p;
  for (std::size_t i = 1; i < methods.size(); ++i) p.push_back(rank_test_p(of(ref), of(methods[i])));
  // A comparison that tests nothing (every value the same) is left out of the family: NaN.
  const std::vector<double> holm = holm_adjusted_secondary(p, std::vector<bool>(p.size(), false));
  md << "## Primary endpoint (pre-registered): robust_top10\n\n";
  md << fmt::format(
      "Per run, the share of its final population's {} best genomes that keep F ≥ {} in at least {:.0f} % of the "
      "{} perturbations (`robust_top10.csv`). {} against each other arm; two-sided Mann-Whitney U; Holm over the "
      "{} comparisons. A comparison is a finding only if its Holm p is below 0.05.\n\n",
      r.options.top, kRobustFitness, 100 * kRobustShare, r.perturbations.size(), label(ref), p.size());
  md << fmt::format(
      "| {} against | {} | other arm | test | Holm p | effect ({} − other) |\n|---|---|---|---|---|---|\n", label(ref),
      label(ref), short_label(ref));
  for (std::size_t i = 1; i < methods.size(); ++i) {
    const auto a = of(ref), b = of(methods[i]);
    md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", label(methods[i]), mean_std(a), mean_std(b), test_cell(a, b),
                      std::isnan(holm[i - 1]) ? std::string("–") : fmt::format("{:.3g}", holm[i - 1]),
                      effect_cell(a, b));
  }
  md << "\n";
}

struct Candidate {
  GenomeRobustness result;
  ev::Genome genome;
};

// A run's champion and the `top` best genomes of its final population.
std::vector<Candidate> candidates(const StudyRun& run, const gait::GaitSetup& setup, std::size_t top,
                                  unsigned threads) {
  std::vector<Candidate> out;
  Candidate champion;
  champion.result.run = run;
  champion.result.kind = "champion";
  champion.genome = ev::load_genome(run.dir / "champion.genome.yaml").genome;
  champion.result.genome_id = champion.genome.id;
  out.push_back(champion);
  const auto best = final_population_best(run, gait::gait_evaluator(setup), top, threads);
  for (std::size_t k = 0; k < best.size(); ++k) {
    Candidate c;
    c.result.run = run;
    c.result.kind = fmt::format("top {}", k + 1);
    c.genome = best[k].genome;
    c.result.genome_id = c.genome.id;
    out.push_back(c);
  }
  return out;
}

// The report's helpers: each writes one section of report.md.

// One value per run of `method`: its champion's, or the mean over its top genomes, of `measure`.
std::vector<double> per_run_of(const StudyRobustness& r, const std::string& method, bool champion,
                               double (*measure)(const GenomeRobustness&)) {
  std::map<std::uint32_t, std::pair<double, int>> by_run;
  for (const auto& g : r.genomes) {
    if (g.run.method != method || (g.kind == "champion") != champion) continue;
    auto& [sum, n] = by_run[g.run.index];
    sum += measure(g), ++n;
  }
  std::vector<double> v;
  v.reserve(by_run.size());
  for (const auto& [run, s] : by_run) v.push_back(s.first / s.second);
  return v;
}

std::vector<double> kept_per_run(const StudyRobustness& r, const std::string& method, bool champion) {
  return per_run_of(r, method, champion, [](const GenomeRobustness& g) { return g.kept(); });
}

// F itself under the perturbations: a kept fraction is relative to each genome's own nominal F,
// so a genome that barely moves "keeps" much of a small F; this row compares what is left.
std::vector<double> perturbed_mean_per_run(const StudyRobustness& r, const std::string& method, bool champion) {
  return per_run_of(r, method, champion, [](const GenomeRobustness& g) { return g.perturbed_mean(); });
}

std::vector<double> nominal_values(const StudyRobustness& r, const std::string& method, bool champion) {
  std::vector<double> v;
  for (const auto& g : r.genomes)
    if (g.run.method == method && (g.kind == "champion") == champion) v.push_back(g.nominal);
  return v;
}

// What was replayed, under what, what was left out, and by which binary.
void report_preamble(std::ostringstream& md, const StudyRobustness& r) {
  md << "# Robustness of the evolved gaits: study `" << r.plan.name << "`\n\n";
  md << fmt::format(
      "Every finished run's champion and the {} best genomes of its final population (the offspring its last "
      "generation left in checkpoint.yaml, scored here in the nominal simulator) were replayed under the same {} "
      "perturbations, drawn with seed {}: friction of ground, feet and links × U[0.7, 1.3]; every link's mass "
      "and inertia × U[0.9, 1.1]; the servos' stall torque × U[0.8, 1.0]; 0, 1 or 2 ticks of command latency; "
      "and every other perturbation with the physics at {:.0f} Hz instead of the study's {:.0f} Hz, the error "
      "reduction per second kept (robustness/perturbations.csv). A genome's kept fraction is the mean over the "
      "perturbations of F_perturbed / F_nominal.\n\n",
      r.options.top, r.perturbations.size(), r.options.seed, 160.0 * PerturbationRanges{}.fine_substeps,
      160.0 * r.study_substeps);
  if (!r.left_out.empty()) {
    md << "Not assessed (" << r.left_out.size() << " run(s) of the study):\n\n";
    for (const auto& why : r.left_out) md << "- " << why << "\n";
    md << "\n";
  }
  if (!r.source_commit.empty()) {
    std::string runs;
    if (r.plan.source_commit == r.source_commit)
      runs = ", the one that evolved the runs";
    else if (!r.plan.source_commit.empty())
      runs = "; the runs were evolved at " + r.plan.source_commit;
    md << "Replayed by the binary of commit " << r.source_commit << runs << ".\n\n";
  }
}

// The first two methods compared row by row: nominal F, kept fractions, F under the perturbations.
void comparison_table(std::ostringstream& md, const StudyRobustness& r) {
  const auto& methods = r.plan.methods;
  const std::string A = methods.at(0), B = methods.size() > 1 ? methods[1] : methods[0];
  const bool robust_primary = r.plan.primary_endpoint == "robust_top10";
  // The rows are collected first: each secondary row's Holm p depends on the others.
  struct Row {
    std::string what;
    std::vector<double> a, b;
    bool primary = false;
  };
  const std::vector<Row> rows{
      {"champion's nominal F", nominal_values(r, A, true), nominal_values(r, B, true)},
      {robust_primary ? "champion: fraction of F kept" : "**champion: fraction of F kept**", kept_per_run(r, A, true),
       kept_per_run(r, B, true), !robust_primary},
      {fmt::format("top {} of the final population: fraction of F kept (mean per run)", r.options.top),
       kept_per_run(r, A, false), kept_per_run(r, B, false)},
      {"champion: mean F under the perturbations", perturbed_mean_per_run(r, A, true),
       perturbed_mean_per_run(r, B, true)},
      {fmt::format("top {}: mean F under the perturbations (mean per run)", r.options.top),
       perturbed_mean_per_run(r, A, false), perturbed_mean_per_run(r, B, false)}};
  std::vector<double> row_p;
  std::vector<bool> row_primary;
  for (const auto& row : rows) row_p.push_back(rank_test_p(row.a, row.b)), row_primary.push_back(row.primary);
  const std::vector<double> holm = holm_adjusted_secondary(row_p, row_primary);
  const auto secondary_tests = std::count_if(holm.begin(), holm.end(), [](double x) { return !std::isnan(x); });
  md << fmt::format("| | {0} | {1} | {0} vs {1} | effect ({2} − {3}) |\n|---|---|---|---|---|\n", label(A), label(B),
                    short_label(A), short_label(B));
  for (std::size_t i = 0; i < rows.size(); ++i)
    md << "| " << rows[i].what << " | " << mean_std(rows[i].a) << " | " << mean_std(rows[i].b) << " | "
       << with_holm(test_cell(rows[i].a, rows[i].b), holm[i]) << " | " << effect_cell(rows[i].a, rows[i].b) << " |\n";
  md << fmt::format(
      "\nOne value per run; the test is the two-sided Mann-Whitney U test, effects as in the study report "
      "(Cliff's δ, Hodges-Lehmann shift with its interval, bootstrap interval of the difference of means). The "
      "{}; the other rows carry their p also Holm-adjusted over the {} secondary tests.\n\n",
      robust_primary ? fmt::format("study's primary endpoint is robust_top10 (above), so every row here is secondary, "
                                   "and compares only {} and {}",
                                   label(A), label(B))
                     : std::string("champion's kept fraction (bold) is the primary comparison"),
      secondary_tests);
}

// Every assessed run: its champion and the mean of its top genomes.
void per_run_table(std::ostringstream& md, const StudyRobustness& r) {
  md << "| method | run | champion F | champion kept | top genomes' mean nominal F | top genomes kept |\n"
        "|---|---|---|---|---|---|\n";
  std::map<std::pair<std::string, std::uint32_t>, std::vector<const GenomeRobustness*>> runs;
  for (const auto& g : r.genomes) runs[{g.run.method, g.run.index}].push_back(&g);
  for (const auto& m : r.plan.methods) {
    for (const auto& [key, gs] : runs) {
      if (key.first != m) continue;
      double top_nominal = 0, top_kept = 0;
      int n = 0;
      for (const auto* g : gs)
        if (g->kind != "champion") top_nominal += g->nominal, top_kept += g->kept(), ++n;
      md << fmt::format("| {} | {} | {:.3f} | {:.3f} | {} | {} |\n", m, key.second, gs.front()->nominal,
                        gs.front()->kept(), n ? fmt::format("{:.3f}", top_nominal / n) : "–",
                        n ? fmt::format("{:.3f}", top_kept / n) : "–");
    }
  }
}

}  // namespace

StudyRobustness assess_robustness(const fs::path& dir, const RobustnessOptions& o) {
  StudyRobustness r;
  r.plan = read_study_file(dir);
  r.options = o;
  std::map<std::string, gait::GaitSetup> setups;
  for (const auto& m : r.plan.methods)
    setups.emplace(m, gait::load_gait_setup(ev::method_from_name(m), r.plan.config_dir));
  r.perturbations = draw_perturbations(o.perturbations, setups.begin()->second.sim.model.links.size(), o.seed);
  r.study_substeps = setups.begin()->second.sim.physics.substeps;

  std::vector<Candidate> all;
  for (const StudyRun& run : study_runs(r.plan, dir)) {
    if (!ev::has_run_checkpoint(run.dir)) {
      r.left_out.push_back(run.id() + ": no checkpoint (not started, or its checkpoints were removed)");
      continue;
    }
    if (const auto done = finished_generations(run.dir); done < r.plan.generations) {
      r.left_out.push_back(fmt::format("{}: {} of {} generations finished", run.id(), done, r.plan.generations));
      continue;
    }
    // Scoring a final population takes a while: say which run is under way.
    std::cerr << fmt::format("\rrobustness: the final population of {} ", run.id()) << std::flush;
    for (auto& c : candidates(run, setups.at(run.method), o.top, o.threads)) all.push_back(std::move(c));
  }
  for (const auto& why : r.left_out) std::cerr << "\nrobustness: left out " << why << "\n";
  if (all.empty()) throw BadInput("'" + dir.string() + "' has no finished run to assess");
  // Nominal, then perturbation by perturbation: each a batch of every method's genomes.
  for (std::size_t p = 0; p <= r.perturbations.size(); ++p) {
    for (const auto& [method, setup] : setups) {
      gait::GaitSetup s = setup;
      if (p > 0) s.sim = perturbed(setup.sim, r.perturbations[p - 1]);
      std::vector<ev::Genome> batch;
      std::vector<Candidate*> of;
      for (auto& c : all)
        if (c.result.run.method == method) batch.push_back(c.genome), of.push_back(&c);
      if (batch.empty()) continue;
      ev::ThreadPoolEvaluator pool(gait::gait_evaluator(s), o.threads);
      const auto scored = pool.evaluate(batch);
      for (std::size_t i = 0; i < batch.size(); ++i) {
        if (p == 0)
          of[i]->result.nominal = scored[i].fitness;
        else
          of[i]->result.perturbed.push_back(scored[i].fitness);
      }
    }
    std::cerr << fmt::format("\rrobustness: {}/{} perturbations x {} genomes", p, r.perturbations.size(), all.size())
              << std::flush;
  }
  std::cerr << "\n";
  if (r.plan.primary_endpoint == "robust_top10") {
    // The secondary endpoints' own replays: nominal with the signals recorded, and at the fine physics.
    ev::parallel_for(all.size(), o.threads, [&](std::size_t i) {
      Candidate& c = all[i];
      const gait::GaitSetup& setup = setups.at(c.result.run.method);
      try {
        const sim::TrialResult t = gait::run_gait_trial(c.genome, setup, true);
        c.result.late_hip_amplitude =
            late_hip_amplitude(*t.signals, setup.sim.trial.frequency_window_start, setup.sim.model);
        gait::GaitSetup fine = setup;
        fine.sim.physics = sim::at_substeps(setup.sim.physics, PerturbationRanges{}.fine_substeps);
        c.result.fine_nominal = gait::run_gait_trial(c.genome, fine).fitness;
      } catch (const std::exception&) {
        // A genome that cannot be replayed keeps NaN: the rank test then has no value for it.
      }
    });
  }
  for (auto& c : all) r.genomes.push_back(std::move(c.result));

  fs::create_directories(dir / "robustness");
  std::ostringstream pert;
  pert << "perturbation,friction,mean_link_mass,torque,latency_ticks,substeps\n";
  for (std::size_t i = 0; i < r.perturbations.size(); ++i) {
    const auto& p = r.perturbations[i];
    double mass = 0;
    for (double m : p.link_mass) mass += m / static_cast<double>(p.link_mass.size());
    pert << fmt::format("{},{},{},{},{},{}\n", i + 1, p.friction, mass, p.torque, p.latency_ticks,
                        p.substeps ? p.substeps : setups.begin()->second.sim.physics.substeps);
  }
  ev::write_file_atomically(dir / "robustness" / "perturbations.csv", pert.str());
  std::ostringstream csv;
  csv << "method,run,kind,genome,nominal_fitness,kept_fraction";
  for (std::size_t i = 0; i < r.perturbations.size(); ++i) csv << ",f" << i + 1;
  csv << "\n";
  for (const auto& g : r.genomes) {
    csv << fmt::format("{},{},{},{},{},{}", g.run.method, g.run.index, g.kind, g.genome_id, g.nominal, g.kept());
    for (double f : g.perturbed) csv << "," << f;
    csv << "\n";
  }
  ev::write_file_atomically(dir / "robustness" / "robustness.csv", csv.str());
  return r;
}

fs::path write_robustness_report(const fs::path& dir, const StudyRobustness& r) {
  std::ostringstream md;
  report_preamble(md, r);
  if (r.plan.primary_endpoint == "robust_top10") {
    robust_top10_section(md, dir, r);
    secondary_section(md, dir, r);
  }
  comparison_table(md, r);
  per_run_table(md, r);
  md << "\nThe emulated changes are small against a real robot's (no backlash, no sensor noise, no cable "
        "drag): a gait that loses much here will not walk on the Quadratot; one that keeps its F here may still "
        "fail there.\n";
  fs::path file = dir / "robustness" / "report.md";
  ev::write_file_atomically(file, md.str());
  return file;
}

}  // namespace taugait::experiment
