// The dispatch core under a fake clock: who gets which request when, and which results count.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <taugait/evolution_service/dispatcher.hpp>

using namespace taugait::evolution_service;
using namespace std::chrono_literals;
using Time = Dispatcher::Time;

namespace {

struct Harness {
  Dispatcher d;
  Time now{};  // the fake clock
  std::map<std::uint64_t, Dispatch> out;
  explicit Harness(DispatchSettings s = settings()) : d(std::move(s)) {}
  static DispatchSettings settings() {
    DispatchSettings s;
    s.run_id = "r-1";
    return s;
  }
  void begin(std::size_t n) {
    std::vector<std::uint64_t> ids;
    for (std::size_t i = 0; i < n; ++i) ids.push_back(100 + i);
    d.begin(0, ids);
  }
  std::vector<Dispatch> tick() {
    auto v = d.tick(now);
    for (const auto& x : v) out[x.request_id] = x;
    return v;
  }
  void advance(std::chrono::milliseconds dt) { now += dt; }
  // The honest answer to a request: F = genome index / 10.
  ArrivedResult honest(std::uint64_t request) const {
    const Dispatch& x = out.at(request);
    ArrivedResult r{"r-1", 0, request, 100 + x.index, x.worker, {}};
    r.outcome.fitness = static_cast<double>(x.index) / 10;
    r.outcome.metrics = {r.outcome.fitness, 10, 0.5, 1, 1, 1, 1, 1, 0};
    return r;
  }
  void answer(std::uint64_t request) { d.result(honest(request), now); }
  std::size_t held_by(const std::string& w) const {
    std::size_t n = 0;
    for (const auto& [id, x] : out) n += x.worker == w;
    return n;
  }
};

}  // namespace

TEST(Dispatcher, EachWorkerHoldsItsCapacityPlusOneAndResultsLandInOrder) {
  Harness h;
  h.begin(10);
  h.d.worker_seen("a", 1, h.now);
  h.d.worker_seen("b", 3, h.now);
  h.tick();
  EXPECT_EQ(h.held_by("a"), 2u);
  EXPECT_EQ(h.held_by("b"), 4u);
  while (!h.d.done()) {
    auto pending = h.out;
    for (const auto& [id, x] : pending) h.answer(id);
    h.advance(100ms);
    h.d.worker_seen("a", 1, h.now);
    h.d.worker_seen("b", 3, h.now);
    h.tick();
  }
  const auto outcomes = h.d.outcomes();
  for (std::size_t i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(outcomes[i].fitness, static_cast<double>(i) / 10);
  EXPECT_EQ(h.d.counters().sent, 10u);
  EXPECT_EQ(h.d.counters().duplicates, 6u);  // answered twice by the loop above, counted not used
  EXPECT_EQ(h.d.counters().redispatched + h.d.counters().backups, 0u);
}

TEST(Dispatcher, ResultsFromElsewhereAreCountedAndIgnored) {
  Harness h;
  h.begin(2);
  h.d.worker_seen("a", 1, h.now);
  h.tick();
  ArrivedResult r = h.honest(1);
  r.run_id = "another-run";
  h.d.result(r, h.now);
  r = h.honest(1);
  r.generation = 7;
  h.d.result(r, h.now);
  r = h.honest(1);
  r.worker = "impostor";  // the request went to a
  h.d.result(r, h.now);
  r = h.honest(1);
  r.genome_id = 999;  // it carried genome 100
  h.d.result(r, h.now);
  r = h.honest(1);
  r.outcome.fitness = 99;
  h.d.result(r, h.now);
  r = h.honest(1);
  r.outcome.metrics[2] = -1;  // a negative distance
  h.d.result(r, h.now);
  EXPECT_EQ(h.d.counters().foreign, 1u);
  EXPECT_EQ(h.d.counters().stale, 1u);
  EXPECT_EQ(h.d.counters().rejected, 4u);
  EXPECT_FALSE(h.d.done());
  h.answer(1);
  h.answer(2);
  EXPECT_TRUE(h.d.done());
  EXPECT_EQ(h.d.answered_by(0), "a");
  // F, then F_d, F_m, distance, phi_i per leg, fell (a gait score's parts).
  auto outcome = [](double f, double fd, double fm, double distance) {
    return taugait::evolution::Outcome{f, {fd, fm, distance, 1, 1, 1, 1, 1, 0}, ""};
  };
  EXPECT_EQ(Dispatcher::implausible(outcome(0.5, 0.5, 10, 0.1)), "");
  EXPECT_EQ(Dispatcher::implausible({0.5, {0.5, 10, 0.1}, ""}),
            "3 metrics, not a gait score's 4 to 36 (fitness_distance, ..., phi_i per leg, ..., fell)");
  // An uncapped distance term raises the bound for F and F_d, not for F_m.
  EXPECT_NE(Dispatcher::implausible(outcome(25, 25, 10, 2.5)), "");
  EXPECT_EQ(Dispatcher::implausible(outcome(25, 25, 10, 2.5), 1000), "");
  EXPECT_EQ(Dispatcher::implausible(outcome(25, 25, 11, 2.5), 1000), "F_m 11 outside [0, 10]");
}

TEST(Dispatcher, ASilentWorkerIsDroppedAndItsRequestsGoElsewhere) {
  Harness h;
  h.begin(4);
  h.d.worker_seen("victim", 1, h.now);
  h.tick();
  EXPECT_EQ(h.held_by("victim"), 2u);
  h.d.worker_seen("survivor", 1, h.now);
  h.advance(3001ms);
  h.d.worker_seen("survivor", 1, h.now);
  const auto sent = h.tick();
  EXPECT_EQ(h.d.counters().workers_lost, 1u);
  EXPECT_EQ(h.d.counters().redispatched, 2u);
  ASSERT_EQ(sent.size(), 2u);
  for (const auto& x : sent) EXPECT_EQ(x.worker, "survivor");
  EXPECT_EQ(h.d.live_workers(), 1u);
}

TEST(Dispatcher, APhantomThatTakesEverythingIsBackedUpAndStruck) {
  // A worker announcing capacity 1000 gets 64 + 1 at most; here it takes all 10 genomes before
  // the honest worker is heard, and never answers.
  Harness h;
  h.begin(10);
  h.d.worker_seen("phantom", 1000, h.now);
  h.tick();
  EXPECT_EQ(h.held_by("phantom"), 10u);
  h.d.worker_seen("honest", 1, h.now);
  EXPECT_TRUE(h.tick().empty());          // nothing queued; nothing old enough to back up
  EXPECT_EQ(h.d.backup_delay(), 6000ms);  // twice worker_timeout before any round trip
  int steps = 0;
  while (!h.d.done() && steps++ < 1000) {
    h.advance(50ms);
    h.d.worker_seen("phantom", 1000, h.now);
    h.d.worker_seen("honest", 1, h.now);
    h.tick();
    for (const auto& [id, x] : std::map<std::uint64_t, Dispatch>(h.out))
      if (x.worker == "honest") h.answer(id);
  }
  ASSERT_TRUE(h.d.done());
  EXPECT_LT(h.now - Time{}, 8s) << "a phantom may cost the backup delay once, not the request timeout";
  // The first copies are backups; once the honest round trips are known, the phantom's requests
  // also time out (30 x 50 ms < 3 s floor) and are re-sent.
  EXPECT_GE(h.d.counters().backups, 1u);
  EXPECT_EQ(h.d.counters().backups + h.d.counters().redispatched, 10u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(h.d.answered_by(i), "honest");
  // The next generation: the phantom is struck and gets nothing while the honest worker is live.
  h.out.clear();
  h.d.begin(1, {200, 201});
  h.tick();
  EXPECT_EQ(h.held_by("phantom"), 0u);
  EXPECT_EQ(h.held_by("honest"), 2u);
}

TEST(Dispatcher, ARequestThatTimesOutIsResentAndTheTimeoutFollowsTheRoundTrips) {
  Harness h;
  EXPECT_EQ(h.d.request_timeout(), 120000ms);  // before any result
  h.begin(3);
  h.d.worker_seen("slow", 1, h.now);
  h.d.worker_seen("fast", 1, h.now);
  h.tick();  // fast: 2, slow: 1 (workers in name order)
  EXPECT_EQ(h.held_by("slow"), 1u);
  h.advance(200ms);
  for (const auto& [id, x] : std::map<std::uint64_t, Dispatch>(h.out))
    if (x.worker == "fast") h.answer(id);
  EXPECT_EQ(h.d.request_timeout(), 6000ms);  // 30 x 0.2 s
  // The slow worker stays alive but never answers; after the timeout its requests go to fast.
  for (int i = 0; i < 200 && !h.d.done(); ++i) {
    h.advance(100ms);
    h.d.worker_seen("slow", 1, h.now);
    h.d.worker_seen("fast", 1, h.now);
    h.tick();
    for (const auto& [id, x] : std::map<std::uint64_t, Dispatch>(h.out))
      if (x.worker == "fast") h.answer(id);
  }
  ASSERT_TRUE(h.d.done());
  EXPECT_EQ(h.d.counters().redispatched + h.d.counters().backups, 1u);
  // A late, valid answer from the slow worker makes it usable again (and is not counted twice).
  const auto before = h.d.counters().duplicates;
  for (const auto& [id, x] : std::map<std::uint64_t, Dispatch>(h.out))
    if (x.worker == "slow") h.answer(id);
  EXPECT_EQ(h.d.counters().duplicates, before + 1);
  h.out.clear();
  h.d.begin(1, {300, 301, 302, 303});
  h.tick();
  EXPECT_EQ(h.held_by("slow"), 2u);
}

TEST(Dispatcher, AWorkerWithOtherConfigsGetsNothingAnIdenticalOneEverything) {
  DispatchSettings s = Harness::settings();
  s.setup_fingerprint = "robot/quadratot.urdf=f3b92aed sim/trial.yaml=3c103b31";
  Harness h(s);
  h.begin(6);
  h.d.worker_seen("other", 4, h.now, "hostB", "robot/quadratot.urdf=f3b92aed sim/trial.yaml=00000000");
  h.d.worker_seen("other", 4, h.now, "hostB", "robot/quadratot.urdf=f3b92aed sim/trial.yaml=00000000");
  h.d.worker_seen("same", 1, h.now, "hostC", s.setup_fingerprint);  // e.g. identical configs in another directory
  h.d.worker_seen("unchecked", 1, h.now, "hostD", "");              // an announcement without one: checked per request
  h.tick();
  EXPECT_EQ(h.held_by("other"), 0u);
  EXPECT_EQ(h.held_by("same"), 2u);
  EXPECT_EQ(h.held_by("unchecked"), 2u);
  EXPECT_EQ(h.d.counters().mismatched_workers, 1u);  // counted once, however often it announces
  EXPECT_EQ(h.d.live_workers(), 2u);
}

TEST(Dispatcher, AWorkerOurRequestsCannotReachGetsNothingAndIsNamedOnceAfterTheWorkerTimeout) {
  Harness h;  // worker_timeout 3 s
  h.begin(4);
  h.d.worker_unreachable("one-way", h.now, "hostB");
  h.tick();
  EXPECT_EQ(h.held_by("one-way"), 0u);
  EXPECT_EQ(h.d.live_workers(), 0u);
  h.advance(2900ms);
  h.d.worker_unreachable("one-way", h.now, "hostB");
  EXPECT_EQ(h.d.counters().unreachable_workers, 0u) << "discovery may take a moment: not yet a fault";
  h.advance(200ms);
  h.d.worker_unreachable("one-way", h.now, "hostB");
  h.advance(5s);
  h.d.worker_unreachable("one-way", h.now, "hostB");
  EXPECT_EQ(h.d.counters().unreachable_workers, 1u);  // once, however long it lasts
  // Once reached, it is a worker like any other.
  h.d.worker_seen("one-way", 1, h.now, "hostB");
  h.tick();
  EXPECT_EQ(h.held_by("one-way"), 2u);
  // A worker that was reached only briefly unreachable (e.g. a match still settling) is not counted.
  h.d.worker_unreachable("flicker", h.now);
  h.advance(1s);
  h.d.worker_seen("flicker", 1, h.now);
  h.advance(5s);
  h.d.worker_unreachable("flicker", h.now);
  EXPECT_EQ(h.d.counters().unreachable_workers, 1u);
}

TEST(Dispatcher, ABatchThatOnlyWorkersWithOtherConfigsCouldTakeIsCalledStalledAfterTheWorkerTimeout) {
  DispatchSettings s = Harness::settings();  // worker_timeout 3 s
  s.setup_fingerprint = "robot/quadratot.urdf=f3b92aed sim/trial.yaml=3c103b31";
  const std::string other = "robot/quadratot.urdf=f3b92aed sim/trial.yaml=00000000";
  Harness h(s);
  h.begin(4);
  EXPECT_EQ(h.d.stalled(h.now), "") << "no worker yet is not a refusal";
  h.d.worker_seen("other", 2, h.now, "hostB", other);
  h.advance(2900ms);
  h.d.worker_seen("other", 2, h.now, "hostB", other);
  EXPECT_EQ(h.d.stalled(h.now), "") << "a worker with our configs may still be starting";
  h.advance(200ms);
  const std::string why = h.d.stalled(h.now);
  EXPECT_NE(why.find("other configs"), std::string::npos) << why;
  EXPECT_NE(why.find("sim/trial.yaml differ"), std::string::npos) << why;
  // One worker with our configs, and the batch goes on; when it is lost, the wait is for it again.
  h.d.worker_seen("same", 1, h.now, "hostC", s.setup_fingerprint);
  EXPECT_EQ(h.d.stalled(h.now), "");
  h.tick();
  EXPECT_EQ(h.held_by("same"), 2u);
  h.advance(1s);
  EXPECT_EQ(h.d.stalled(h.now), "");
}

TEST(Dispatcher, EachWorkersRecordHasItsJoiningItsCountedResultsAndItsBusyTime) {
  DispatchSettings s = Harness::settings();
  s.setup_fingerprint = "sim/trial.yaml=3c103b31";
  Harness h(s);
  h.begin(3);
  h.d.worker_seen("other-configs", 1, h.now, "h0", "sim/trial.yaml=00000000");
  h.advance(250ms);
  h.d.worker_seen("a", 1, h.now, "h1");
  h.advance(250ms);
  h.d.worker_seen("a", 1, h.now, "h1");  // seen again: joined stays the first time
  h.tick();                              // a holds requests 1 and 2
  auto timed = [&](std::uint64_t request, double wall) {
    ArrivedResult r = h.honest(request);
    r.wall_time = wall;
    return r;
  };
  h.d.result(timed(1, 0.5), h.now);
  h.d.result(timed(1, 0.25), h.now);  // the same request answered again: a late copy, still busy
  ArrivedResult foreign = timed(2, 100);
  foreign.run_id = "another-run";  // another run's work is that run's busy time
  h.d.result(foreign, h.now);
  h.d.result(timed(2, std::nan("")), h.now);  // an unreadable claim counts the result, not the time
  const auto& records = h.d.worker_records();
  ASSERT_EQ(records.size(), 1u) << "a worker with other configs is never usable, so it has no record";
  const WorkerRecord& a = records.at("a");
  EXPECT_EQ(a.host, "h1");
  EXPECT_EQ(a.joined, Time{} + 250ms);
  EXPECT_EQ(a.results, 2u);
  EXPECT_EQ(a.late_copies, 1u);
  EXPECT_DOUBLE_EQ(a.busy_seconds, 0.75);
  EXPECT_DOUBLE_EQ(a.wasted_seconds, 0.25);
}
