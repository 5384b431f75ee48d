#include <taugait/experiment/delay_ablation.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include <taugait/errors/errors.hpp>
#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/experiment/rank_sum_test.hpp>
#include <taugait/gait/gait.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;
namespace ev = evolution;

ev::SubstrateSpec ablate_delays(ev::SubstrateSpec spec, DelayAblation how, ev::Rng& rng) {
  for (auto* stage : {&spec.input_hidden, &spec.hidden_output}) {
    auto& links = *stage;
    switch (how) {
      case DelayAblation::evolved: break;
      case DelayAblation::zeroed:
        for (auto& l : links) l.delay = 0;
        break;
      case DelayAblation::shuffled:  // Fisher-Yates over the stage's delays
        for (std::size_t i = links.size(); i > 1; --i) std::swap(links[i - 1].delay, links[ev::below(rng, i)].delay);
        break;
      case DelayAblation::redrawn:
        for (auto& l : links) l.delay = static_cast<std::uint32_t>(ev::below(rng, spec.max_delay + 1ull));
        break;
    }
  }
  return spec;
}

double sign_test_p(std::size_t k, std::size_t n) {
  if (n == 0) return 1;
  // P(K = i) = C(n, i) / 2^n, summed over the tails at least as far from n/2 as k. C(n, i) by the
  // multiplicative recurrence is an exact integer in a double up to n = 56, and ldexp is exact.
  const auto far = [n](std::size_t i) { return i > n - i ? 2 * i - n : n - 2 * i; };  // |2i - n|
  double p = 0, c = 1;
  for (std::size_t i = 0; i <= n; ++i) {
    if (far(i) >= far(k)) p += std::ldexp(c, -static_cast<int>(n));
    c = c * static_cast<double>(n - i) / static_cast<double>(i + 1);
  }
  return std::min(1.0, p);
}

namespace {

struct Job {
  std::size_t genome;  // index into the champions
  DelayAblation how;   // draws of one kind are scored in draw order
  ev::SubstrateSpec spec;
};

}  // namespace

StudyAblation ablate_study(const fs::path& dir, const AblationOptions& o) {
  StudyAblation a;
  a.plan = read_study_file(dir);
  a.options = o;
  const gait::GaitSetup nominal = gait::load_gait_setup(ev::Method::tau_hyperneat, a.plan.config_dir);
  a.study_substeps = nominal.sim.physics.substeps;

  // Each champion decoded once; its ablated substrates drawn from a generator of its own run, so
  // adding or leaving out another run changes nothing here.
  std::vector<GenomeAblation> champions;
  std::vector<Job> jobs;
  for (const StudyRun& run : study_runs(a.plan, dir)) {
    if (run.method != "tau-hyperneat") continue;
    if (const auto done = finished_generations(run.dir); done < a.plan.generations) {
      a.left_out.push_back(fmt::format("{}: {} of {} generations finished", run.id(), done, a.plan.generations));
      continue;
    }
    const ev::Genome genome = ev::load_genome(run.dir / "champion.genome.yaml").genome;
    const ev::SubstrateSpec spec = ev::decode(genome, ev::Method::tau_hyperneat, nominal.layout);
    ev::Rng rng(o.seed * 0x9e3779b97f4a7c15ull + run.index);
    const std::size_t g = champions.size();
    champions.push_back({run, genome.id, 0, 0, 0, {}, {}});
    jobs.push_back({g, DelayAblation::evolved, spec});
    jobs.push_back({g, DelayAblation::zeroed, ablate_delays(spec, DelayAblation::zeroed, rng)});
    for (std::size_t d = 0; d < o.shuffles; ++d)
      jobs.push_back({g, DelayAblation::shuffled, ablate_delays(spec, DelayAblation::shuffled, rng)});
    for (std::size_t d = 0; d < o.redraws; ++d)
      jobs.push_back({g, DelayAblation::redrawn, ablate_delays(spec, DelayAblation::redrawn, rng)});
  }
  for (const auto& why : a.left_out) std::cerr << "ablation: left out " << why << "\n";
  if (champions.empty()) throw BadInput("'" + dir.string() + "' has no finished tau-hyperneat run to ablate");

  std::vector<int> physics{a.study_substeps};
  if (o.fine_substeps > 0 && o.fine_substeps != a.study_substeps) physics.push_back(o.fine_substeps);
  for (const int substeps : physics) {
    gait::GaitSetup setup = nominal;
    // The finer step keeps the error reduction per second, as the convergence benchmark does: the
    // same contact law, integrated more finely.
    setup.sim.physics = sim::at_substeps(nominal.sim.physics, substeps);
    std::vector<double> f(jobs.size());
    ev::parallel_for(jobs.size(), o.threads,
                     [&](std::size_t i) { f[i] = gait::run_substrate_trial(jobs[i].spec, setup).fitness; });
    std::cerr << fmt::format("ablation: {} trials at {} substeps per tick\n", jobs.size(), substeps);
    std::vector<GenomeAblation> rows = champions;
    for (auto& r : rows) r.substeps = substeps;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      GenomeAblation& r = rows[jobs[i].genome];
      switch (jobs[i].how) {
        case DelayAblation::evolved: r.evolved = f[i]; break;
        case DelayAblation::zeroed: r.zeroed = f[i]; break;
        case DelayAblation::shuffled: r.shuffled.push_back(f[i]); break;
        case DelayAblation::redrawn: r.redrawn.push_back(f[i]); break;
      }
    }
    for (auto& r : rows) a.genomes.push_back(std::move(r));
  }

  fs::create_directories(dir / "ablation");
  std::ostringstream csv;
  csv << "method,run,genome,substeps,ablation,draw,fitness\n";
  for (const auto& g : a.genomes) {
    auto row = [&](DelayAblation how, std::size_t draw, double fitness) {
      csv << fmt::format("{},{},{},{},{},{},{}\n", g.run.method, g.run.index, g.genome_id, g.substeps,
                         kAblationNames[static_cast<int>(how)], draw, fitness);
    };
    row(DelayAblation::evolved, 0, g.evolved);
    row(DelayAblation::zeroed, 0, g.zeroed);
    for (std::size_t d = 0; d < g.shuffled.size(); ++d) row(DelayAblation::shuffled, d + 1, g.shuffled[d]);
    for (std::size_t d = 0; d < g.redrawn.size(); ++d) row(DelayAblation::redrawn, d + 1, g.redrawn[d]);
  }
  ev::write_file_atomically(dir / "ablation" / "ablation.csv", csv.str());
  return a;
}

namespace {

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

// Share of `draws` that keep F within 0.5 of `evolved` or above it.
double kept_share(const std::vector<double>& draws, double evolved) {
  if (draws.empty()) return 0;
  return static_cast<double>(std::count_if(draws.begin(), draws.end(), [&](double f) { return f >= evolved - 0.5; })) /
         static_cast<double>(draws.size());
}

}  // namespace

fs::path write_ablation_report(const fs::path& dir, const StudyAblation& a) {
  std::ostringstream md;
  md << fmt::format("# Delay ablation: {}\n\n", a.plan.name);
  md << fmt::format(
      "Every finished τ-HyperNEAT run's champion, its substrate decoded once and scored with the delays as evolved, "
      "all zeroed, shuffled over the links of each stage ({} draws: the same delays, each on another link) and redrawn "
      "uniformly over 0 to the substrate's maximum ({} draws). Weights and network are unchanged. Draws from seed {}; "
      "`ablation.csv` holds every score. Scored by commit {} in the study's own configs.\n\n",
      a.options.shuffles, a.options.redraws, a.options.seed, a.source_commit.empty() ? "(not said)" : a.source_commit);
  md << "A draw \"keeps\" F when it scores at least the evolved delays' F − 0.5. The sign tests are exact (binomial, "
        "ties left out) and descriptive: this is an analysis of committed champions after the study, post hoc, "
        "with no correction for the number of rows.\n\n";
  std::vector<int> physics;
  for (const auto& g : a.genomes)
    if (std::find(physics.begin(), physics.end(), g.substeps) == physics.end()) physics.push_back(g.substeps);
  for (const int substeps : physics) {
    md << fmt::format("## {:.0f} Hz physics ({} steps per tick){}\n\n", 160.0 * substeps, substeps,
                      substeps == a.study_substeps ? ", the study's" : "");
    md << "| run | F evolved | F zeroed | F shuffled, median [min, max] | kept by shuffles | F redrawn, median [min, "
          "max] | kept by redraws |\n|---|---|---|---|---|---|---|\n";
    std::vector<double> evolved, zeroed, shuffled, redrawn;
    for (const auto& g : a.genomes) {
      if (g.substeps != substeps) continue;
      auto range = [](const std::vector<double>& v) {
        return fmt::format("{:.2f} [{:.2f}, {:.2f}]", median(v), *std::min_element(v.begin(), v.end()),
                           *std::max_element(v.begin(), v.end()));
      };
      md << fmt::format("| {} | {:.2f} | {:.2f} | {} | {:.0f} % | {} | {:.0f} % |\n", g.run.index, g.evolved, g.zeroed,
                        g.shuffled.empty() ? "–" : range(g.shuffled), 100 * kept_share(g.shuffled, g.evolved),
                        g.redrawn.empty() ? "–" : range(g.redrawn), 100 * kept_share(g.redrawn, g.evolved));
      evolved.push_back(g.evolved);
      zeroed.push_back(g.zeroed);
      shuffled.push_back(mean(g.shuffled));
      redrawn.push_back(mean(g.redrawn));
    }
    // Per run: does the ablation score below the evolved delays (the run's mean over draws)?
    auto sign_row = [&](const char* what, const std::vector<double>& ablated) {
      std::size_t below = 0, above = 0;
      for (std::size_t i = 0; i < evolved.size(); ++i) {
        if (ablated[i] < evolved[i]) ++below;
        if (ablated[i] > evolved[i]) ++above;
      }
      md << fmt::format("| {} | {:.2f} | {} | {} | {} | {:.3g} |\n", what, median(ablated), below, above,
                        evolved.size() - below - above, sign_test_p(below, below + above));
    };
    md << fmt::format("\nOver the {} runs (median F with the evolved delays: {:.2f}):\n\n", evolved.size(),
                      median(evolved));
    md << "| delays | median F | runs below evolved | above | tied | exact sign-test p |\n|---|---|---|---|---|---|\n";
    sign_row("zeroed", zeroed);
    if (a.options.shuffles) sign_row("shuffled (mean of the draws)", shuffled);
    if (a.options.redraws) sign_row("redrawn (mean of the draws)", redrawn);
    md << "\n";
  }
  if (!a.left_out.empty()) {
    md << "Left out: ";
    for (std::size_t i = 0; i < a.left_out.size(); ++i) md << (i ? "; " : "") << a.left_out[i];
    md << ".\n";
  }
  fs::path out = dir / "ablation" / "report.md";
  ev::write_file_atomically(out, md.str());
  return out;
}

}  // namespace taugait::experiment
