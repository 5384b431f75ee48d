// The dispatch core of the DDS batch evaluator, with no DDS and no clock of its own: the shell
// (DdsEvaluator) feeds it worker announcements, results and the time, and sends the requests it
// returns. Unit tests drive it with a fake clock.
//
// Rules, for one batch (one generation):
//  - Work is pulled: each live worker holds at most its capacity plus one queued request, so
//    fast workers take more and none idles through a round trip. An announced capacity is
//    believed up to max_worker_capacity.
//  - A worker silent for worker_timeout is presumed gone; its requests go back to the queue.
//  - A request unanswered for the request timeout (30 x the slowest round trip seen so far,
//    within [min_request_timeout, request_timeout]; request_timeout before any result) goes back
//    to the queue, and its worker is struck.
//  - With the queue empty, a worker with room takes a backup copy of the oldest request that has
//    waited longer than the backup delay (5 x the slowest round trip, at least
//    min_request_timeout and twice worker_timeout) at another worker. Whichever copy answers first counts; a worker
//    beaten by a backup is struck. So a worker that takes work and never answers costs seconds once, not the request
//    timeout every generation.
//  - A struck worker gets no requests while an unstruck one is live, across batches, until a
//    valid result from it arrives (even one that came too late to count).
//  - A result counts only if it is for this run and generation, names the worker the request
//    went to and the genome it carried, and is plausible (scores in [0, 10], finite non-negative
//    metrics); the first answer per genome wins. Everything else is counted and ignored.
// A trial is a pure function of its genome, so the outcome does not depend on who ran what.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>

namespace taugait::evolution_service {

struct DispatchSettings {
  std::string run_id;
  std::string method;
  double trial_duration = 6.0;
  double control_rate = 160.0;
  std::string setup_fingerprint;  // sent with every request; workers with other configs refuse
  std::chrono::milliseconds worker_timeout{3000};
  std::chrono::milliseconds request_timeout{120000};
  std::chrono::milliseconds min_request_timeout{3000};
  std::uint32_t max_worker_capacity = 64;
  double max_fitness = 10;  // sim::max_plausible_fitness of the trial: a result above it is refused
};

struct DispatchCounters {
  std::uint64_t sent = 0, redispatched = 0, backups = 0, duplicates = 0, stale = 0, foreign = 0, rejected = 0,
                workers_lost = 0, mismatched_workers = 0, unreachable_workers = 0;
};

// One result as it arrives; `outcome` is a gait::Score's (gait/score.hpp: F, then F_d, F_m, distance, phi_i per leg,
// fell).
struct ArrivedResult {
  std::string run_id;
  std::uint32_t generation = 0;
  std::uint64_t request_id = 0;
  std::uint64_t genome_id = 0;
  std::string worker;
  evolution::Outcome outcome;
  double wall_time = 0;  // s the worker says it spent on the request (its busy time)
};

// What one worker did for this dispatcher, over all its batches: for dispatch efficiency (busy
// time over wall time) and the time to match workers. Only results of requests it was sent count.
struct WorkerRecord {
  std::string host;
  std::chrono::steady_clock::time_point joined;  // first usable announcement
  std::uint64_t results = 0;                     // results that counted (first answer for a genome)
  std::uint64_t late_copies = 0;                 // valid answers to requests already answered
  double busy_seconds = 0;                       // its reported wall time, over both
  double wasted_seconds = 0;                     // of which on late copies
};

// A request to write: genome `index` of the batch to `worker`.
struct Dispatch {
  std::uint64_t request_id = 0;
  std::size_t index = 0;
  std::string worker;
};

class Dispatcher {
 public:
  using Clock = std::chrono::steady_clock;
  using Time = Clock::time_point;

  explicit Dispatcher(DispatchSettings settings);

  // Starts a batch: genome ids in batch order. Workers and round-trip history carry over.
  void begin(std::uint32_t generation, std::vector<std::uint64_t> genome_ids);
  // A worker's announcement. One whose set-up fingerprint differs from the service's (both
  // non-empty) gets no requests: it would score another problem. Named once, with the files.
  void worker_seen(const std::string& worker, std::uint32_t capacity, Time now, const std::string& host = "",
                   const std::string& fingerprint = "");
  // An announcement from a worker our requests cannot reach yet (the shell's request writer has
  // no matched reader in its participant): it is not a worker. Named and counted once if it stays
  // so for worker_timeout (a one-way network, or a process that only announces).
  void worker_unreachable(const std::string& worker, Time now, const std::string& host = "");
  void result(const ArrivedResult& r, Time now);
  // Lost workers, timeouts, then dispatch and backups: the requests to write now.
  [[nodiscard]] std::vector<Dispatch> tick(Time now);

  bool done() const { return done_ == outcomes_.size(); }
  // The batch's outcomes (once done()).
  std::vector<evolution::Outcome> outcomes() const;
  const std::string& answered_by(std::size_t index) const { return answered_by_.at(index); }
  const DispatchCounters& counters() const { return counters_; }
  // Every worker that was ever usable, by id (kept after it is lost).
  const std::map<std::string, WorkerRecord>& worker_records() const { return records_; }
  const DispatchSettings& settings() const { return settings_; }
  std::size_t live_workers() const { return workers_.size(); }
  std::chrono::milliseconds request_timeout() const;
  std::chrono::milliseconds backup_delay() const;
  // Why this batch can never finish, or "": every worker that announced itself has other configs,
  // none with ours has been heard for worker_timeout, and the first refusal is that old too. The
  // shell stops the run with this reason instead of waiting for ever.
  std::string stalled(Time now) const;

  // Why an outcome cannot be a trial's ("" if it can): F and F_d in [0, max_fitness], F_m in
  // [0, 10], every metric finite and not negative, and as many as a gait score has.
  static std::string implausible(const evolution::Outcome& o, double max_fitness = 10);

 private:
  struct Worker {
    std::uint32_t capacity = 1;
    Time last_seen;
  };
  struct InFlight {
    std::size_t index;
    std::string worker;
    Time sent;
  };
  std::uint32_t load(const std::string& worker) const;
  bool usable(const std::string& worker) const;
  void send(std::size_t index, const std::string& worker, Time now, std::vector<Dispatch>& out);
  // `factor` x the slowest round trip seen, or nothing before the first result.
  std::optional<std::chrono::milliseconds> times_slowest(double factor) const;

  DispatchSettings settings_;
  DispatchCounters counters_;
  std::map<std::string, Worker> workers_;
  std::map<std::string, WorkerRecord> records_;
  std::set<std::string> mismatched_;  // workers refused for their configs
  std::string mismatch_files_;        // what differed, for the reason a run stops
  std::optional<Time> first_mismatch_, last_usable_;
  std::map<std::string, Time> unreachable_since_;
  std::set<std::string> unreachable_named_;
  std::deque<double> round_trips_;  // s, of the last 256 counted results
  std::uint64_t next_request_ = 1;
  // This batch:
  std::uint32_t generation_ = 0;
  std::vector<std::uint64_t> genome_ids_;
  std::vector<std::optional<evolution::Outcome>> outcomes_;
  std::vector<std::string> answered_by_;
  std::size_t done_ = 0;
  std::deque<std::size_t> queue_;
  std::map<std::uint64_t, InFlight> in_flight_;                        // by request id
  std::map<std::uint64_t, std::pair<std::size_t, std::string>> sent_;  // every request: genome index, worker
  std::set<std::uint64_t> answered_;
  std::set<std::size_t> backed_up_;  // genome indices with a backup copy out
  std::set<std::string> struck_;     // across batches
};

}  // namespace taugait::evolution_service
