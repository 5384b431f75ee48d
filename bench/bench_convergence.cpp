// Does a faster physics setting still compute the same gaits? A fixed suite of gaits is scored at
// each candidate setting and at a fine reference, each gait in the set-up it was evolved in:
//   - the paper set-up: the committed paper study's champions and seeded first-generation genomes
//     of both methods (Table 1 settings);
//   - the committed free-rhythm, free-rhythm-tau-zero and uncapped studies (their own config
//     copies): every run's champion and the first members of its final checkpoint's top species
//     (usually, by species elitism, copies of those species' best genomes of the generation before).
// The report gives, per candidate and per part of the suite, the median and 95th-percentile
// distance error, the share of gaits whose fall decision and F agree with the reference, the time
// per trial and whether the gate passes. A "floor" row scores the reference itself with the robot
// spawned 1 um higher: the trajectories are chaotic (contact events), so no setting can agree with
// the reference better than the reference agrees with itself under a 1 um change.
//
//   bench_convergence [--gaits N] [--top K] [--threads T] [--reference SUBSTEPS,ITERATIONS]
//                     [--fixed-erp] [--dump] [CANDIDATE...]
//   N: first-generation genomes of the paper set-up (default 40); K: species elites per study run
//   (default 2); T: trial threads (default: one per core).
//   CANDIDATE: a bullet.yaml file, or SUBSTEPS,ITERATIONS on the default bullet.yaml, with the
//   error-reduction parameters scaled to keep erp/dt (unless --fixed-erp)
//   (default candidates: configs/sim/bullet.yaml)
//
// Gate of the default physics (docs/simulator-performance.md): median distance error <= 5 %, fall
// decision equal for >= 95 %, F within 0.5 of the reference for >= 90 %, over the whole suite and
// within each of its four parts (a setting that is right on average and wrong for one study's
// gaits would bias that study). The last column says whether a candidate passes it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/population.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/gait/gait.hpp>

namespace ev = taugait::evolution;
namespace sim = taugait::sim;
namespace gait = taugait::gait;
namespace fs = std::filesystem;

namespace {

const std::string kSource = TAUGAIT_SOURCE_DIR;
const char* const kStudies[] = {"free-rhythm", "free-rhythm-tau-zero", "uncapped"};

struct Gait {
  std::string name;
  std::string group;       // "paper" or the study's name: the report's parts
  std::string config_dir;  // the set-up it was evolved in
  ev::Method method;
  ev::Genome genome;
};

std::vector<fs::path> run_dirs(const fs::path& study) {
  std::vector<fs::path> runs;
  if (!fs::exists(study)) return runs;
  for (const auto& run : fs::directory_iterator(study))
    if (fs::exists(run.path() / "champion.genome.yaml")) runs.push_back(run.path());
  std::sort(runs.begin(), runs.end());
  return runs;
}

// The first members of the checkpoint's `top` best species (by best F ever) large enough for
// elitism. Elitism puts a copy of each such species' best genome first among its offspring, and
// speciation usually keeps it there: usually, not always, that species' elite.
std::vector<ev::Genome> species_elites(const fs::path& run, std::size_t top) {
  const ev::Checkpoint cp = ev::read_checkpoint(run / ev::kCheckpointFile);
  std::vector<const ev::Species*> species;
  for (const auto& s : cp.state.species)
    if (!s.members.empty() && s.members.size() >= cp.config.elitism_min_species_size) species.push_back(&s);
  std::stable_sort(species.begin(), species.end(),
                   [](const ev::Species* a, const ev::Species* b) { return a->best_fitness > b->best_fitness; });
  std::vector<ev::Genome> out;
  for (const ev::Species* s : species) {
    if (out.size() >= top) break;
    for (const auto& g : cp.state.genomes)
      if (g.id == s->members.front()) out.push_back(g);
  }
  return out;
}

std::vector<Gait> suite(std::size_t first_generation, std::size_t top) {
  std::vector<Gait> gaits;
  const std::string defaults = kSource + "/configs";
  for (const auto& run : run_dirs(kSource + "/docs/results/paper-study")) {
    const ev::GenomeFile f = ev::load_genome(run / "champion.genome.yaml");
    gaits.push_back(
        {"paper-study/" + run.filename().string(), "paper", defaults, ev::method_from_name(f.method), f.genome});
  }
  const ev::NeatConfig neat = ev::load_neat_config(kSource + "/configs/neat/paper.yaml");
  const ev::Population hyper(neat, 5, ev::cppn_outputs(ev::Method::hyperneat), 1);
  const ev::Population tau(neat, 5, ev::cppn_outputs(ev::Method::tau_hyperneat), 1);
  for (std::size_t i = 0; i < first_generation; ++i) {
    const bool use_tau = i % 2 == 1;
    const auto& pop = use_tau ? tau : hyper;
    gaits.push_back({(use_tau ? "tau-gen0-" : "hyper-gen0-") + std::to_string(i / 2), "paper", defaults,
                     use_tau ? ev::Method::tau_hyperneat : ev::Method::hyperneat, pop.genomes()[i / 2]});
  }
  for (const char* study : kStudies) {
    const fs::path dir = kSource + "/docs/results/" + study;
    for (const auto& run : run_dirs(dir)) {
      const ev::GenomeFile f = ev::load_genome(run / "champion.genome.yaml");
      const std::string name = std::string(study) + "/" + run.filename().string();
      const ev::Method method = ev::method_from_name(f.method);
      gaits.push_back({name, study, (dir / "configs").string(), method, f.genome});
      const auto elites = species_elites(run, top);
      for (std::size_t k = 0; k < elites.size(); ++k)
        gaits.push_back(
            {name + "/elite-" + std::to_string(k + 1), study, (dir / "configs").string(), method, elites[k]});
    }
  }
  return gaits;
}

struct Scored {
  std::vector<sim::TrialResult> results;
  double ms_per_trial = 0;  // CPU time of one trial (wall time of the suite x threads / trials)
  double rows_per_step = 0;
};

unsigned g_threads = std::max(1u, std::thread::hardware_concurrency());

Scored score(const std::vector<Gait>& gaits, const sim::PhysicsParams& physics) {
  // One set-up per (config dir, method), its physics replaced by the candidate's.
  std::map<std::pair<std::string, ev::Method>, gait::GaitSetup> setups;
  for (const auto& g : gaits) {
    auto key = std::pair{g.config_dir, g.method};
    if (setups.count(key)) continue;
    gait::GaitSetup s = gait::load_gait_setup(g.method, g.config_dir);
    s.sim.physics = physics;
    setups.emplace(key, std::move(s));
  }
  Scored s;
  s.results.resize(gaits.size());
  const auto t0 = std::chrono::steady_clock::now();
  ev::parallel_for(gaits.size(), g_threads, [&](std::size_t i) {
    s.results[i] = gait::run_gait_trial(gaits[i].genome, setups.at({gaits[i].config_dir, gaits[i].method}));
  });
  s.ms_per_trial = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() *
                   g_threads / static_cast<double>(gaits.size());
  double rows = 0, steps = 0;
  for (const auto& r : s.results) {
    rows += static_cast<double>(r.solver_rows.total());
    steps += static_cast<double>(r.solver_rows.steps);
  }
  s.rows_per_step = rows / steps;
  return s;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Distance errors are relative to the reference distance, over the gaits that move at least
// kMoving in the reference (a relative error of a gait that stays put means nothing); the absolute
// error covers every gait.
constexpr double kMoving = 0.05;  // m
constexpr double kFitnessTolerance = 0.5;
constexpr double kGateMedianError = 0.05, kGateFall = 0.95, kGateFitness = 0.90;

// One row: the candidate against the reference over the gaits of `group` ("" = all). True when
// the row passes the gate.
bool report(const std::string& name, const std::string& group, const std::vector<Gait>& gaits, const Scored& c,
            const Scored& ref) {
  std::vector<double> rel, abs_err;
  std::size_t n = 0, fall_same = 0, f_same = 0;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    if (!group.empty() && gaits[i].group != group) continue;
    const auto& a = c.results[i];
    const auto& r = ref.results[i];
    ++n;
    abs_err.push_back(std::fabs(a.distance - r.distance));
    if (r.distance >= kMoving) rel.push_back(std::fabs(a.distance - r.distance) / r.distance);
    fall_same += a.fell == r.fell;
    f_same += std::fabs(a.fitness - r.fitness) <= kFitnessTolerance;
  }
  const double median = quantile(rel, 0.5);
  const double fall = static_cast<double>(fall_same) / static_cast<double>(n);
  const double fit = static_cast<double>(f_same) / static_cast<double>(n);
  const bool pass = median <= kGateMedianError && fall >= kGateFall && fit >= kGateFitness;
  std::printf("%-28s %-20s %4zu %8.1f %6.1f %8.1f %8.1f %8.1f %8.1f %7.1f %7.1f  %s\n", name.c_str(),
              group.empty() ? "all" : group.c_str(), n, c.ms_per_trial, c.rows_per_step, 100 * median,
              100 * quantile(rel, 0.95), 1000 * quantile(abs_err, 0.5), 1000 * quantile(abs_err, 0.95), 100 * fall,
              100 * fit, pass ? "ok" : "no");
  return pass;
}

void report_all(const std::string& name, const std::vector<Gait>& gaits, const Scored& c, const Scored& ref) {
  bool pass = report(name, "", gaits, c, ref);
  pass = report("", "paper", gaits, c, ref) && pass;
  for (const char* study : kStudies) pass = report("", study, gaits, c, ref) && pass;
  std::printf("%-28s gate (the suite and each part): %s\n", "", pass ? "PASS" : "FAIL");
}

bool g_scale_erp = true;
bool g_dump = false;  // print every gait's result at each candidate (bit-level comparisons across binaries)

// Keeping erp/dt fixed compares the same physics (sim::at_substeps); --fixed-erp keeps erp per step.
sim::PhysicsParams candidate_at(const sim::PhysicsParams& base, int substeps) {
  if (g_scale_erp) return sim::at_substeps(base, substeps);
  sim::PhysicsParams p = base;
  p.substeps = substeps;
  return p;
}

sim::PhysicsParams parse_candidate(const std::string& arg, const sim::PhysicsParams& base) {
  const auto comma = arg.find(',');
  if (comma != std::string::npos && !std::filesystem::exists(arg)) {
    sim::PhysicsParams p = candidate_at(base, std::stoi(arg.substr(0, comma)));
    p.solver_iterations = std::stoi(arg.substr(comma + 1));
    return p;
  }
  return sim::load_physics_params(arg);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t first_generation = 40, top = 2;
  const sim::PhysicsParams base = sim::load_physics_params(kSource + "/configs/sim/bullet.yaml");
  std::string reference_arg = "12,50";  // 1920 Hz, 50 iterations
  std::vector<std::string> candidate_args;
  sim::PhysicsParams reference;
  std::vector<std::pair<std::string, sim::PhysicsParams>> candidates;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--dump") {
        g_dump = true;
      } else if (a == "--fixed-erp") {
        g_scale_erp = false;
      } else if (a == "--gaits" && i + 1 < argc) {
        first_generation = static_cast<std::size_t>(std::stoul(argv[++i]));
      } else if (a == "--top" && i + 1 < argc) {
        top = static_cast<std::size_t>(std::stoul(argv[++i]));
      } else if (a == "--threads" && i + 1 < argc) {
        g_threads = std::max(1u, static_cast<unsigned>(std::stoul(argv[++i])));
      } else if (a == "--reference" && i + 1 < argc) {
        reference_arg = argv[++i];
      } else {
        candidate_args.push_back(a);
      }
    }
    reference = parse_candidate(reference_arg, base);
    for (const auto& a : candidate_args) candidates.emplace_back(a, parse_candidate(a, base));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_convergence: %s\n", e.what());
    return 2;
  }
  if (candidates.empty()) candidates.emplace_back("configs/sim/bullet.yaml", base);

  const std::vector<Gait> gaits = suite(first_generation, top);
  std::printf("suite: %zu gaits; reference %d substeps (%.0f Hz), %d iterations, contact erp %.4f\n", gaits.size(),
              reference.substeps, 160.0 * reference.substeps, reference.solver_iterations, reference.contact_erp);
  const Scored ref = score(gaits, reference);
  std::size_t moving = 0, fell = 0;
  for (const auto& r : ref.results) {
    moving += r.distance >= kMoving;
    fell += r.fell;
  }
  std::printf("reference: %zu gaits move >= %.0f cm, %zu fall; %.1f ms per trial\n\n", moving, 100 * kMoving, fell,
              ref.ms_per_trial);
  std::printf("%-28s %-20s %4s %8s %6s %8s %8s %8s %8s %7s %7s  %s\n", "setting", "gaits", "n", "ms/trial", "rows",
              "rel p50%", "rel p95%", "abs p50mm", "abs p95mm", "fall=%", "F=%", "gate");
  sim::PhysicsParams floor = reference;
  floor.spawn_clearance += 1e-6;
  report_all("floor: reference +1 um spawn", gaits, score(gaits, floor), ref);
  for (const auto& [name, p] : candidates) {
    const Scored c = score(gaits, p);
    report_all(name, gaits, c, ref);
    for (std::size_t i = 0; g_dump && i < gaits.size(); ++i) {
      std::printf("  %-20s distance %.17g F %.17g fell %d hash %016llx\n", gaits[i].name.c_str(), c.results[i].distance,
                  c.results[i].fitness, c.results[i].fell ? 1 : 0,
                  static_cast<unsigned long long>(c.results[i].state_hash));
    }
  }
  return 0;
}
