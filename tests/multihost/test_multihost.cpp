// Several hosts, built by with_hosts.sh as network namespaces on one bridge (10.77.0.k/24) inside
// the suite's private namespace. Every component runs on a host of its own, as in a deployment:
//   - simple discovery (the `lan` profile): the evolution service on host 1, workers on hosts 2
//     and 3, a monitor on host 4; the run equals the one-host, in-process run (same seed);
//   - a `fastdds discovery` server on host 1 with every participant its client (the
//     `discovery-server` profile): the same run, the same result;
//   - a worker host's link cut mid-generation (ip link set down): survived like a worker crash;
//   - a quarter of eight workers killed holding work and started again under new ids: the same run;
//   - the simulator on host 2, the controller on host 3 and `taugait topic hz` on host 4: the
//     joint states cross the bridge at 160 Hz.
// Discovery-to-match times are printed (the time until the service sees its first worker).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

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

const std::string kIp = "/usr/sbin/ip";  // Process runs programs by path

std::string bin() {
  return taugait::test::taugait_bin();
}

// argv of `taugait ARGS...` on host k, with a DDS profile (and its environment).
std::vector<std::string> on_host(int k, const std::string& profile, std::vector<std::string> args) {
  std::vector<std::string> argv{kIp, "netns", "exec", "tgh" + std::to_string(k), bin(), "--dds-profile", profile};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("multihost_" + name);
  fs::remove_all(d);
  return d;
}

std::vector<std::string> evolution_args(const fs::path& dir, const std::string& generations = "3") {
  return {"evolution",    "--out", dir.string(),    "--seed",    "5",
          "--population", "12",    "--generations", generations, "--no-plot"};
}

const std::string& reference() {
  static const std::string stats = [] {
    const fs::path d = fresh("reference");
    auto args = evolution_args(d);
    args.insert(args.begin(), bin());
    args.push_back("--local");
    Process p(args);
    EXPECT_EQ(finish(p), 0) << p.err();
    return run_statistics(d);
  }();
  return stats;
}

// Milliseconds from `start` until `p` logs `needle` on stderr (or -1).
long ms_until(Process& p, const std::string& needle, std::chrono::steady_clock::time_point start,
              std::chrono::seconds timeout = 60s) {
  while (p.err().find(needle) == std::string::npos) {
    if (std::chrono::steady_clock::now() - start > timeout) return -1;
    p.wait(10ms);
  }
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count();
}

// Bytes host k's eth0 received so far: proof that the traffic crossed the bridge (and did not
// take a shortcut such as shared memory).
long long eth0_received(int k) {
  Process cat({kIp, "netns", "exec", "tgh" + std::to_string(k), "cat", "/proc/net/dev"});
  EXPECT_EQ(finish(cat), 0);
  std::istringstream in(cat.out());
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find("eth0:");
    if (colon != std::string::npos) return std::stoll(line.substr(colon + 5));
  }
  return -1;
}

void run_study_across_hosts(const std::string& profile, const std::string& name) {
  ASSERT_FALSE(reference().empty());
  const fs::path dir = fresh(name);
  Process w2(on_host(2, profile, {"worker", "--id", "host2"}));
  Process w3(on_host(3, profile, {"worker", "--id", "host3"}));
  const auto start = std::chrono::steady_clock::now();
  Process service(on_host(1, profile, evolution_args(dir)));
  const long first = ms_until(service, "joined", start);
  ASSERT_EQ(finish(service), 0) << service.err();
  EXPECT_EQ(run_statistics(dir), reference());
  // 36 genomes went to the workers over their links.
  EXPECT_GT(eth0_received(2) + eth0_received(3), 36 * 200) << "the requests did not cross the bridge";
  // Both workers served it: their records in dispatch.yaml, with the 36 results between them.
  const YAML::Node dispatch = YAML::LoadFile((dir / "dispatch.yaml").string());
  long results = 0;
  std::vector<std::string> ids;
  for (const YAML::Node& w : dispatch["workers"]) {
    ids.push_back(w["id"].as<std::string>());
    results += w["results"].as<long>();
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"host2", "host3"})) << service.err();
  EXPECT_EQ(results, 36) << service.err();
  std::cout << "[" << profile << "] the service on host 1 matched its first worker " << first
            << " ms after it started\n";
}

// The time of day, in seconds, of the spdlog line holding `at` ("[HH:MM:SS.mmm] ...").
double log_seconds(const std::string& log, std::size_t at) {
  const auto newline = log.rfind('\n', at);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  int h = 0, m = 0;
  double sec = 0;
  if (std::sscanf(log.c_str() + begin, "[%d:%d:%lf]", &h, &m, &sec) != 3)
    ADD_FAILURE() << "no timestamp on the line: " << log.substr(begin, 80);
  return h * 3600.0 + m * 60.0 + sec;
}

}  // namespace

TEST(MultiHost, HostsAreSeparateAndReachable) {
  const char* hosts = std::getenv("TAUGAIT_HOSTS");
  ASSERT_NE(hosts, nullptr) << "run through tests/multihost/with_hosts.sh";
  Process addr({kIp, "netns", "exec", "tgh2", "ip", "-4", "-o", "addr", "show", "dev", "eth0"});
  ASSERT_EQ(finish(addr), 0);
  EXPECT_NE(addr.out().find("10.77.0.2/24"), std::string::npos) << addr.out();
}

TEST(MultiHost, LanDiscoveryStudyEqualsTheOneHostRun) {
  run_study_across_hosts("lan", "lan");
}

TEST(MultiHost, DiscoveryServerStudyEqualsTheOneHostRun) {
  Process server({kIp, "netns", "exec", "tgh1", "fastdds", "discovery", "-i", "0", "-l", "10.77.0.1", "-p", "11811"});
  setenv("TAUGAIT_DISCOVERY_SERVER", "10.77.0.1:11811", 1);  // inherited by the participants started next
  run_study_across_hosts("discovery-server", "discovery_server");
  // A monitor on host 4 (a SUPER_CLIENT) sees the topics of the others through the server.
  Process w2(on_host(2, "discovery-server", {"worker", "--id", "host2-again"}));
  Process list(on_host(4, "discovery-server", {"topic", "list", "--wait", "3"}));
  ASSERT_EQ(finish(list), 0) << list.err();
  EXPECT_NE(list.out().find("rt/taugait/worker_status"), std::string::npos) << list.out();
  unsetenv("TAUGAIT_DISCOVERY_SERVER");
}

TEST(MultiHost, AWorkerHostCutOffMidGenerationIsSurvived) {
  ASSERT_FALSE(reference().empty());
  const fs::path dir = fresh("cut");
  Process w2(on_host(2, "lan", {"worker", "--id", "host2"}));
  Process w3(on_host(3, "lan", {"worker", "--id", "host3"}));
  const auto start = std::chrono::steady_clock::now();
  Process service(on_host(1, "lan", evolution_args(dir)));
  ASSERT_GE(ms_until(service, "worker host3 on", start), 0) << service.err();
  ASSERT_GE(ms_until(service, "worker host2 on", start), 0) << service.err();
  std::this_thread::sleep_for(400ms);  // generation 0 under way on both
  Process cut({kIp, "link", "set", "tg-v3", "down"});
  ASSERT_EQ(finish(cut), 0);
  ASSERT_EQ(finish(service), 0) << service.err();
  EXPECT_EQ(run_statistics(dir), reference());  // nothing lost, nothing counted twice
  EXPECT_EQ(YAML::LoadFile((dir / "dispatch.yaml").string())["workers_lost"].as<int>(), 1) << service.err();
  Process up({kIp, "link", "set", "tg-v3", "up"});
  finish(up);
}

TEST(MultiHost, AQuarterOfEightWorkersKilledAndRestartedChangesNothing) {
  ASSERT_FALSE(reference().empty());
  const fs::path dir = fresh("quarter");
  // The two victims (hosts 2 and 3) are the run's only workers until they die, so generation 0's
  // work goes to them; the six others and the two restarted ones (new ids, as a rebooted machine's
  // default id would be) join after.
  Process v2(on_host(2, "lan", {"worker", "--id", "victim2"}));
  Process v3(on_host(3, "lan", {"worker", "--id", "victim3"}));
  const auto start = std::chrono::steady_clock::now();
  Process service(on_host(1, "lan", evolution_args(dir)));
  ASSERT_GE(ms_until(service, "worker victim2 on", start), 0) << service.err();
  ASSERT_GE(ms_until(service, "worker victim3 on", start), 0) << service.err();
  std::this_thread::sleep_for(300ms);
  v2.signal(SIGKILL);
  v3.signal(SIGKILL);
  std::vector<std::unique_ptr<Process>> others;
  for (int k = 2; k <= 4; ++k) {
    for (const char* name : {"a", "b"})
      others.push_back(
          std::make_unique<Process>(on_host(k, "lan", {"worker", "--id", "host" + std::to_string(k) + name})));
  }
  for (int k : {2, 3})
    others.push_back(
        std::make_unique<Process>(on_host(k, "lan", {"worker", "--id", "victim" + std::to_string(k) + "-again"})));
  ASSERT_EQ(finish(service), 0) << service.err();
  EXPECT_EQ(run_statistics(dir), reference());
  // Nothing lost and nothing counted twice: the workers' counted results are exactly the run's 36
  // evaluations, and both victims were lost, with work that went to others. (At least one of
  // them held work: on a slow machine, instrumented say, the other's first request may still be
  // on its way 300 ms after it joined.)
  const YAML::Node dispatch = YAML::LoadFile((dir / "dispatch.yaml").string());
  EXPECT_EQ(dispatch["workers_lost"].as<int>(), 2) << service.err();
  EXPECT_GE(dispatch["redispatched"].as<int>(), 1) << service.err();
  long results = 0;
  for (const YAML::Node& w : dispatch["workers"]) results += w["results"].as<long>();
  EXPECT_EQ(results, 36) << service.err();
}

TEST(MultiHost, SimulatorControllerAndMonitorOnThreeHosts) {
  const fs::path genome = fresh("genome");
  {
    // A champion to drive the robot with: a one-generation run's.
    Process p({bin(), "evolution", "--out", genome.string(), "--seed", "5", "--population", "8", "--generations", "1",
               "--local", "--no-plot"});
    ASSERT_EQ(finish(p), 0) << p.err();
  }
  Process sim(on_host(2, "lan", {"sim"}));
  Process controller(on_host(3, "lan", {"controller", "--genome", (genome / "champion.genome.yaml").string()}));
  Process hz(on_host(4, "lan", {"topic", "hz", "rt/taugait/joint_state", "-n", "3", "--timeout", "20"}));
  ASSERT_EQ(finish(hz), 0) << hz.err();
  const auto at = hz.out().rfind(" Hz");
  ASSERT_NE(at, std::string::npos) << hz.out();
  const auto begin = hz.out().rfind(' ', at - 1);
  const double rate = std::stod(hz.out().substr(begin + 1, at - begin - 1));
  EXPECT_NEAR(rate, 160, 8) << hz.out();
  // The states arrive across hosts without a lasting gap: every hold the controller logs
  // ("joint states stopped", a missed 12.5 ms deadline) ends with "joint states are back" within
  // 250 ms. How often a 160 Hz publisher is scheduled late on 2 cores loaded by ctest -j2 is not
  // this test's business (a clean CI saw two 5 ms holds in 3 s; bench/soak.sh measures it); the
  // rate above is.
  const std::string log = controller.err();
  for (auto stop = log.find("joint states stopped"); stop != std::string::npos;
       stop = log.find("joint states stopped", stop + 1)) {
    const auto back = log.find("joint states are back", stop);
    ASSERT_NE(back, std::string::npos) << "a hold that never ended:\n" << log;
    const double held = log_seconds(log, back) - log_seconds(log, stop);
    EXPECT_LT(held, 0.25) << "held the last command for " << held << " s:\n" << log;
  }
  std::cout << "joint_state from host 2, seen on host 4: " << rate << " Hz\n";
}
