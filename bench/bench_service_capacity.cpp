// How many evaluations per second one evolution service sustains: the real EvolutionRun (NEAT
// breeding, checkpoint and CSV per generation) and DdsEvaluator (the dispatcher, over Fast DDS)
// against N zero-cost workers in another process, for each population and N. Per setting it
// reports evaluations/s over the generations after the first, the service process's CPU per
// evaluation, and the bytes per evaluation on the namespace's loopback interface (every byte of
// the run: the default profile here is loopback-udp, so that no data goes by shared memory).
//
//   scripts/isolated build-release/bin/bench_service_capacity [--populations 100,1000]
//       [--workers 1,2,4,8,16,32,64] [--generations 100:20,1000:4] [--delay-ms 0]
//
// The zero-cost workers exist only here. They answer every request after --delay-ms with a
// score hashed from the genome (so a run is a pure function of its seed, whoever answers), and
// they announce a set-up fingerprint made up for this process ("bench-only ..."), four to a process: a real service
// sends them nothing and a real worker refuses this service's requests, so neither can be mixed
// into a real run (test_bench_workers checks the first).
// Not measured here: the real service also re-scores each generation's best in its own process
// (one trial per generation, see bench_sim), which this service does not do.
#include <pthread.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <taugait/config/fnv1a.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/evolution_service/addressee_filter.hpp>
#include <taugait/evolution_service/dds_evaluator.hpp>
#include <taugait/evolution_service/evolution_run.hpp>
#include <taugait/gait/evaluation_msg.hpp>
#include <taugait/process/child_process.hpp>
#include <taugait/robot_dds/conversions.hpp>

namespace msg = taugait::msg;
namespace tdds = taugait::dds;
namespace es = taugait::evolution_service;
namespace config = taugait::config;
namespace sim = taugait::sim;
namespace gait = taugait::gait;
namespace process = taugait::process;
namespace robot_dds = taugait::robot_dds;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::vector<unsigned> numbers(const std::string& list) {
  std::vector<unsigned> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(static_cast<unsigned>(std::stoul(item)));
  return out;
}

// A score in [0, 10) hashed from the genome's genes: deterministic, and different genomes differ.
double fake_fitness(const msg::Genome& g) {
  std::uint64_t h = config::kFnv1aBasis;
  auto add = [&h](const auto& v) {
    h = config::fnv1a64_add(h, std::span(reinterpret_cast<const unsigned char*>(&v), sizeof v));
  };
  for (const auto& c : g.connections()) {
    add(c.innovation());
    add(c.weight());
    add(c.enabled());
  }
  return static_cast<double>(h >> 11) * 0x1p-53 * 10.0;
}

sim::TrialResult fake_trial(const msg::Genome& g) {
  sim::TrialResult t;
  t.fitness = t.fitness_distance = t.fitness_frequency = fake_fitness(g);
  t.distance = t.fitness / 10;
  t.leg_frequency.assign(5, 1.0);  // the Quadratot's trial scores five legs
  return t;
}

// One zero-cost worker: the real worker's announcements and request filter, no trial.
void fake_worker(const std::string& id, const std::string& fingerprint, std::chrono::milliseconds delay,
                 std::atomic<std::uint64_t>& completed) {
  tdds::Participant p(tdds::for_component(tdds::options_from_environment(), "bench zero-cost worker " + id, "worker"));
  tdds::Writer<msg::WorkerStatus> status(p, msg::kWorkerStatusTopic);
  es::register_addressee_filter(p);
  tdds::ReaderOptions own_requests;
  own_requests.content_filter = es::addressee_filter(id);
  tdds::Reader<msg::EvaluationRequest> requests(p, msg::kEvaluationRequestTopic, own_requests);
  tdds::Writer<msg::EvaluationResult> results(p, msg::kEvaluationResultTopic);
  auto announce = [&] {
    if (results.counters().matched.load() == 0) return;
    msg::WorkerStatus s;
    s.worker_id(id);
    s.host("bench");
    s.capacity(1);
    s.completed(completed);
    s.setup_fingerprint(fingerprint);
    robot_dds::stamp_now(s.stamp_sec(), s.stamp_nanosec());
    status.write(s);
  };
  tdds::TakeLoop loop;
  auto last = Clock::now();
  loop.add(requests, [&] {
    msg::EvaluationRequest req;
    while (requests.take(req)) {
      if (req.worker_id().to_string() != id) continue;
      if (delay.count() > 0) std::this_thread::sleep_for(delay);
      msg::EvaluationResult r = gait::reply_to(req, id);
      gait::put_score(r, gait::score_of(fake_trial(req.genome())));
      ++completed;
      results.write(r);
    }
  });
  for (;;) {  // until the process ends
    loop.run_once(std::chrono::milliseconds(50));
    if (Clock::now() - last > std::chrono::milliseconds(500)) {
      announce();
      last = Clock::now();
    }
  }
}

// Until SIGTERM or SIGINT; then each worker's id and the requests it answered, on stdout.
int run_fake_workers(unsigned first, unsigned n, const std::string& fingerprint, std::chrono::milliseconds delay) {
  prctl(PR_SET_PDEATHSIG, SIGTERM);  // a benchmark killed outright takes its workers along
  if (getppid() == 1) return 0;      // it was gone already
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);  // before any thread: all inherit it
  std::vector<std::atomic<std::uint64_t>> completed(n);
  for (unsigned i = 0; i < n; ++i)
    std::thread(fake_worker, "zero-cost-" + std::to_string(first + i), fingerprint, delay, std::ref(completed[i]))
        .detach();
  int sig = 0;
  sigwait(&stop_signals, &sig);
  for (unsigned i = 0; i < n; ++i)
    std::printf("zero-cost-%u %llu\n", first + i, static_cast<unsigned long long>(completed[i].load()));
  std::fflush(stdout);
  // No participant is torn down: one whose peer has gone can block for seconds in a reliable
  // write or in its destructor, and a benchmark's workers owe nobody a clean goodbye.
  std::_Exit(0);
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Bytes received on lo (each datagram on loopback is counted once, as sent and as received).
double loopback_bytes() {
  std::ifstream in("/proc/self/net/dev");
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string name = line.substr(0, colon);
    name.erase(0, name.find_first_not_of(' '));
    if (name == "lo") return std::stod(line.substr(colon + 1));
  }
  return 0;
}

struct Measured {
  double evals_per_s = 0, cpu_us_per_eval = 0, bytes_per_eval = 0, first_generation_s = 0, best = 0;
  unsigned live = 0;
};

Measured measure(unsigned population, unsigned generations, unsigned workers, std::chrono::milliseconds delay,
                 const fs::path& scratch) {
  std::random_device rd;
  const std::string fingerprint = "bench-only " + std::to_string(rd()) + std::to_string(rd());
  // At most kPerProcess workers per process, as real workers are one per process: dozens of
  // participants in one process on a small machine starve each other's discovery.
  constexpr unsigned kPerProcess = 4;
  process::SpawnOptions spawn;
  spawn.log = (scratch / "workers.log").string();
  std::vector<std::unique_ptr<process::ChildProcess>> children;
  for (unsigned first = 1; first <= workers; first += kPerProcess) {
    const unsigned n = std::min(kPerProcess, workers - first + 1);
    children.push_back(std::make_unique<process::ChildProcess>(
        std::vector<std::string>{"bench_service_capacity", "--fake-workers", std::to_string(n), "--first-id",
                                 std::to_string(first), "--fingerprint", fingerprint, "--delay-ms",
                                 std::to_string(delay.count())},
        spawn));
  }

  es::EvolutionOptions o;
  o.out = (scratch / ("run-" + std::to_string(population) + "-" + std::to_string(workers))).string();
  fs::remove_all(o.out);
  o.population = population;
  o.generations = generations;
  o.plot = false;
  es::EvolutionRun run(o);
  tdds::Participant participant(tdds::for_component(tdds::options_from_environment(), "bench service", "evolution"));
  es::DispatchSettings ds;
  ds.run_id = run.run().run_id;
  ds.method = run.run().method;
  ds.setup_fingerprint = fingerprint;
  es::DdsEvaluator evaluator(participant, ds);

  Measured m;
  const auto t_start = Clock::now();
  double cpu0 = 0, bytes0 = 0;
  Clock::time_point t0;
  std::size_t evaluated = 0;
  while (!run.finished()) {
    const std::uint32_t g = run.population().generation();
    evaluator.set_generation(g);
    const auto tg = Clock::now();
    const auto outcomes = evaluator.evaluate(run.population().genomes());
    const double seconds = std::chrono::duration<double>(Clock::now() - tg).count();
    const auto r = run.record(outcomes, seconds);
    m.best = r.best_ever;
    if (g == 0) {  // discovery and matching: not part of the sustained rate
      m.first_generation_s = std::chrono::duration<double>(Clock::now() - t_start).count();
      t0 = Clock::now();
      cpu0 = cpu_seconds();
      bytes0 = loopback_bytes();
    } else {
      evaluated += outcomes.size();
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  m.evals_per_s = static_cast<double>(evaluated) / wall;
  m.cpu_us_per_eval = 1e6 * (cpu_seconds() - cpu0) / static_cast<double>(evaluated);
  m.bytes_per_eval = (loopback_bytes() - bytes0) / static_cast<double>(evaluated);
  m.live = static_cast<unsigned>(evaluator.live_workers());
  for (auto& c : children) c->terminate();
  for (auto& c : children)
    if (c->wait(20000) < 0) c->kill();
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::string populations = "100,1000", workers = "1,2,4,8,16,32,64", generations = "100:20,1000:4";
  std::string fingerprint;
  unsigned fake = 0, first_id = 1;
  long delay_ms = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--populations")
      populations = v;
    else if (k == "--workers")
      workers = v;
    else if (k == "--generations")
      generations = v;
    else if (k == "--delay-ms")
      delay_ms = std::stol(v);
    else if (k == "--fake-workers")
      fake = static_cast<unsigned>(std::stoul(v));
    else if (k == "--fingerprint")
      fingerprint = v;
    else if (k == "--first-id")
      first_id = static_cast<unsigned>(std::stoul(v));
    else {
      std::fprintf(stderr, "bench_service_capacity: unknown option '%s'\n", k.c_str());
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(stderr, "bench_service_capacity: option '%s' needs a value\n", argv[argc - 1]);
    return 2;
  }
  if (fake) return run_fake_workers(first_id, fake, fingerprint, std::chrono::milliseconds(delay_ms));
  if (!std::getenv("TAUGAIT_ISOLATED")) {
    std::fprintf(stderr, "bench_service_capacity: run it inside scripts/isolated (it opens DDS participants)\n");
    return 2;
  }
  if (!std::getenv("TAUGAIT_DDS_PROFILE")) setenv("TAUGAIT_DDS_PROFILE", "loopback-udp", 1);
  std::map<unsigned, unsigned> gens;
  for (const std::string& pg : [&] {
         std::vector<std::string> v;
         std::stringstream in(generations);
         for (std::string s; std::getline(in, s, ',');) v.push_back(s);
         return v;
       }()) {
    const auto colon = pg.find(':');
    gens[static_cast<unsigned>(std::stoul(pg.substr(0, colon)))] =
        static_cast<unsigned>(std::stoul(pg.substr(colon + 1)));
  }
  const fs::path scratch = fs::temp_directory_path() / ("bench_service_capacity." + std::to_string(getpid()));
  fs::create_directories(scratch);
  std::printf("profile %s, worker delay %ld ms; evaluations/s over the generations after the first\n",
              std::getenv("TAUGAIT_DDS_PROFILE"), delay_ms);
  std::printf("%10s %7s %5s %12s %16s %14s %14s %12s\n", "population", "workers", "gens", "evals/s", "service CPU/eval",
              "bytes/eval", "generation 0", "best F");
  for (unsigned p : numbers(populations)) {
    const unsigned g = gens.count(p) ? gens[p] : 10;
    for (unsigned n : numbers(workers)) {
      const Measured m = measure(p, g, n, std::chrono::milliseconds(delay_ms), scratch);
      std::printf("%10u %7u %5u %12.0f %13.1f us %14.0f %12.2f s %12.6f%s\n", p, n, g, m.evals_per_s, m.cpu_us_per_eval,
                  m.bytes_per_eval, m.first_generation_s, m.best,
                  m.live == n ? "" : (" (" + std::to_string(m.live) + " live)").c_str());
      std::fflush(stdout);
    }
  }
  fs::remove_all(scratch);
  return 0;
}
