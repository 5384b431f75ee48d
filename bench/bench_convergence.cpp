// Does a faster physics setting still compute the same gaits? A fixed suite of gaits (the
// committed paper study's champions plus seeded first-generation genomes of both methods) is
// scored at each candidate setting and at a fine reference; the report gives, per candidate, the
// median and 95th-percentile distance error, the share of gaits whose fall decision and F agree
// with the reference, and the time per trial. A "floor" row scores the reference itself with the
// robot spawned 1 um higher: the trajectories are chaotic (contact events), so no setting can
// agree with the reference better than the reference agrees with itself under a 1 um change.
//
//   bench_convergence [--gaits N] [--reference SUBSTEPS,ITERATIONS] [--fixed-erp] [CANDIDATE...]
//   CANDIDATE: a bullet.yaml file, or SUBSTEPS,ITERATIONS on the default bullet.yaml, with the
//   error-reduction parameters scaled to keep erp/dt (unless --fixed-erp)
//   (default candidates: configs/sim/bullet.yaml)
//
// Gate of the defaults (README): median distance error <= 5 %, fall decision equal for >= 95 %.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/population.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/gait/gait.hpp>

namespace ev = taugait::evolution;
namespace sim = taugait::sim;
namespace gait = taugait::gait;

namespace {

const std::string kSource = TAUGAIT_SOURCE_DIR;

struct Gait {
  std::string name;
  ev::Method method;
  ev::Genome genome;
};

// The study's champions, then generation-0 genomes of both methods (seed 1, Table 1 settings).
std::vector<Gait> suite(std::size_t count) {
  std::vector<Gait> gaits;
  const std::filesystem::path study = kSource + "/docs/results/paper-study";
  std::vector<std::filesystem::path> champions;
  if (std::filesystem::exists(study)) {
    for (const auto& run : std::filesystem::directory_iterator(study)) {
      if (std::filesystem::exists(run.path() / "champion.genome.yaml")) champions.push_back(run.path());
    }
  }
  std::sort(champions.begin(), champions.end());
  for (const auto& run : champions) {
    const ev::GenomeFile f = ev::load_genome(run / "champion.genome.yaml");
    gaits.push_back({run.filename().string(), ev::method_from_name(f.method), f.genome});
  }
  const ev::NeatConfig neat = ev::load_neat_config(kSource + "/configs/neat/paper.yaml");
  const ev::Population hyper(neat, 5, ev::cppn_outputs(ev::Method::hyperneat), 1);
  const ev::Population tau(neat, 5, ev::cppn_outputs(ev::Method::tau_hyperneat), 1);
  for (std::size_t i = 0; gaits.size() < count; ++i) {
    const bool use_tau = i % 2 == 1;
    const auto& pop = use_tau ? tau : hyper;
    gaits.push_back({(use_tau ? "tau-gen0-" : "hyper-gen0-") + std::to_string(i / 2),
                     use_tau ? ev::Method::tau_hyperneat : ev::Method::hyperneat, pop.genomes()[i / 2]});
  }
  gaits.resize(count);
  return gaits;
}

struct Scored {
  std::vector<sim::TrialResult> results;
  double ms_per_trial = 0;
  double rows_per_step = 0;
};

Scored score(const std::vector<Gait>& gaits, const sim::PhysicsParams& physics) {
  Scored s;
  gait::GaitSetup h = gait::load_gait_setup(ev::Method::hyperneat, kSource + "/configs");
  h.sim.physics = physics;
  gait::GaitSetup t = h;
  t.method = ev::Method::tau_hyperneat;
  double rows = 0, steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& g : gaits) {
    s.results.push_back(gait::run_gait_trial(g.genome, g.method == ev::Method::hyperneat ? h : t));
    rows += static_cast<double>(s.results.back().solver_rows.total());
    steps += static_cast<double>(s.results.back().solver_rows.steps);
  }
  s.ms_per_trial = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
                   static_cast<double>(gaits.size());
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

void report(const std::string& name, const Scored& c, const Scored& ref) {
  std::vector<double> rel, abs_err;
  std::size_t fall_same = 0, f_same = 0;
  const std::size_t n = ref.results.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = c.results[i];
    const auto& r = ref.results[i];
    abs_err.push_back(std::fabs(a.distance - r.distance));
    if (r.distance >= kMoving) rel.push_back(std::fabs(a.distance - r.distance) / r.distance);
    fall_same += a.fell == r.fell;
    f_same += std::fabs(a.fitness - r.fitness) <= kFitnessTolerance;
  }
  std::printf("%-28s %8.1f %6.1f %8.1f %8.1f %8.1f %8.1f %7.1f %7.1f\n", name.c_str(), c.ms_per_trial, c.rows_per_step,
              100 * quantile(rel, 0.5), 100 * quantile(rel, 0.95), 1000 * quantile(abs_err, 0.5),
              1000 * quantile(abs_err, 0.95), 100.0 * static_cast<double>(fall_same) / static_cast<double>(n),
              100.0 * static_cast<double>(f_same) / static_cast<double>(n));
}

bool g_scale_erp = true;
bool g_dump = false;  // print every gait's result at each candidate (bit-level comparisons across binaries)

// Baumgarte correction removes `erp` of an error per step, so the same erp at another step is
// another contact law (a rate of erp/dt). Keeping erp/dt fixed compares the same physics.
sim::PhysicsParams at_substeps(const sim::PhysicsParams& base, int substeps) {
  sim::PhysicsParams p = base;
  p.substeps = substeps;
  if (g_scale_erp) {
    const double k = static_cast<double>(base.substeps) / substeps;
    p.erp = std::min(1.0, base.erp * k);
    p.contact_erp = std::min(1.0, base.contact_erp * k);
    p.friction_erp = std::min(1.0, base.friction_erp * k);
  }
  return p;
}

sim::PhysicsParams parse_candidate(const std::string& arg, const sim::PhysicsParams& base) {
  const auto comma = arg.find(',');
  if (comma != std::string::npos && !std::filesystem::exists(arg)) {
    sim::PhysicsParams p = at_substeps(base, std::stoi(arg.substr(0, comma)));
    p.solver_iterations = std::stoi(arg.substr(comma + 1));
    return p;
  }
  return sim::load_physics_params(arg);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t count = 50;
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
        count = static_cast<std::size_t>(std::stoul(argv[++i]));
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

  const std::vector<Gait> gaits = suite(count);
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
  std::printf("%-28s %8s %6s %8s %8s %8s %8s %7s %7s\n", "setting", "ms/trial", "rows", "rel p50%", "rel p95%",
              "abs p50mm", "abs p95mm", "fall=%", "F=%");
  sim::PhysicsParams floor = reference;
  floor.spawn_clearance += 1e-6;
  report("floor: reference +1 um spawn", score(gaits, floor), ref);
  for (const auto& [name, p] : candidates) {
    const Scored c = score(gaits, p);
    report(name, c, ref);
    for (std::size_t i = 0; g_dump && i < gaits.size(); ++i) {
      std::printf("  %-20s distance %.17g F %.17g fell %d hash %016llx\n", gaits[i].name.c_str(), c.results[i].distance,
                  c.results[i].fitness, c.results[i].fell ? 1 : 0,
                  static_cast<unsigned long long>(c.results[i].state_hash));
    }
  }
  return 0;
}
