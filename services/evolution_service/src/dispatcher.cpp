#include <taugait/evolution_service/dispatcher.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include <taugait/gait/score.hpp>
#include <taugait/gait/setup_fingerprint.hpp>

namespace taugait::evolution_service {

namespace {
double seconds(Dispatcher::Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}
}  // namespace

Dispatcher::Dispatcher(DispatchSettings settings) : settings_(std::move(settings)) {}

std::string Dispatcher::implausible(const evolution::Outcome& o, double max_fitness) {
  auto within = [](double v, double hi) { return std::isfinite(v) && v >= 0 && v <= hi; };
  if (!within(o.fitness, max_fitness)) return fmt::format("fitness {} outside [0, {}]", o.fitness, max_fitness);
  if (std::string shape = gait::outcome_shape_problem(o); !shape.empty()) return shape;
  const gait::Score score = gait::score_of(o);
  const double fd = score.fitness_distance, fm = score.fitness_frequency;
  if (!within(fd, max_fitness)) return fmt::format("F_d {} outside [0, {}]", fd, max_fitness);
  if (!within(fm, 10)) return fmt::format("F_m {} outside [0, 10]", fm);
  for (double m : o.metrics)
    if (!std::isfinite(m) || m < 0) return fmt::format("metric {} is negative or not finite", m);
  return "";
}

void Dispatcher::begin(std::uint32_t generation, std::vector<std::uint64_t> genome_ids) {
  generation_ = generation;
  genome_ids_ = std::move(genome_ids);
  outcomes_.assign(genome_ids_.size(), std::nullopt);
  answered_by_.assign(genome_ids_.size(), "");
  done_ = 0;
  queue_.clear();
  for (std::size_t i = 0; i < genome_ids_.size(); ++i) queue_.push_back(i);
  in_flight_.clear();
  sent_.clear();
  answered_.clear();
  backed_up_.clear();
}

void Dispatcher::worker_seen(const std::string& worker, std::uint32_t capacity, Time now, const std::string& host,
                             const std::string& fingerprint) {
  if (!fingerprint.empty() && !settings_.setup_fingerprint.empty()) {
    if (const std::string differ = gait::fingerprint_difference(fingerprint, settings_.setup_fingerprint);
        !differ.empty()) {
      if (!first_mismatch_) first_mismatch_ = now;
      mismatch_files_ = differ;
      if (mismatched_.insert(worker).second) {
        ++counters_.mismatched_workers;
        spdlog::warn("worker {} on {} has other configs ({} differ): it gets no requests of this run", worker, host,
                     differ);
      }
      return;
    }
  }
  unreachable_since_.erase(worker);
  last_usable_ = now;
  auto [it, fresh] = workers_.try_emplace(worker);
  const std::uint32_t believed = std::clamp<std::uint32_t>(capacity, 1, settings_.max_worker_capacity);
  // A capacity beyond any host's is a claim to take the whole generation: bounded, said once.
  if (capacity > believed && (fresh || it->second.capacity != believed))
    spdlog::warn("worker {} announces capacity {}; it gets at most {}", worker, capacity, believed);
  it->second.capacity = believed;
  it->second.last_seen = now;
  if (fresh) spdlog::info("worker {} on {} joined (capacity {})", worker, host, capacity);
  if (auto [r, first] = records_.try_emplace(worker); first) {
    r->second.host = host;
    r->second.joined = now;
  }
}

void Dispatcher::worker_unreachable(const std::string& worker, Time now, const std::string& host) {
  const auto since = unreachable_since_.try_emplace(worker, now).first->second;
  if (now - since < settings_.worker_timeout || workers_.count(worker) || !unreachable_named_.insert(worker).second)
    return;
  ++counters_.unreachable_workers;
  spdlog::warn(
      "worker {} on {} announces itself, but for {:.1f} s no reader of its has matched our requests: it gets "
      "none (a network that passes one direction only?)",
      worker, host, seconds(now - since));
}

std::string Dispatcher::stalled(Time now) const {
  if (!workers_.empty() || !first_mismatch_ || now - *first_mismatch_ < settings_.worker_timeout) return "";
  if (last_usable_ && now - *last_usable_ < settings_.worker_timeout) return "";
  return fmt::format(
      "every worker that answered has other configs than this run ({} worker(s); {} differ), and none with this "
      "run's configs was heard for {:.1f} s: start workers with this run's configs",
      mismatched_.size(), mismatch_files_, seconds(settings_.worker_timeout));
}

std::optional<std::chrono::milliseconds> Dispatcher::times_slowest(double factor) const {
  if (round_trips_.empty()) return std::nullopt;
  const double slowest = *std::max_element(round_trips_.begin(), round_trips_.end());
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(1000 * factor * slowest)));
}

std::chrono::milliseconds Dispatcher::request_timeout() const {
  const auto adaptive = times_slowest(30);
  if (!adaptive) return settings_.request_timeout;
  return std::clamp(*adaptive, settings_.min_request_timeout, settings_.request_timeout);
}

std::chrono::milliseconds Dispatcher::backup_delay() const {
  // Never before a dead worker would be noticed as such: its requests are re-sent, not copied.
  const auto floor = std::max(settings_.min_request_timeout, 2 * settings_.worker_timeout);
  return std::max(times_slowest(5).value_or(floor), floor);
}

void Dispatcher::result(const ArrivedResult& r, Time now) {
  if (r.run_id != settings_.run_id) {
    ++counters_.foreign;  // another run's, on the shared workers
    return;
  }
  if (r.generation != generation_) {
    ++counters_.stale;
    return;
  }
  if (const std::string why = implausible(r.outcome, settings_.max_fitness); !why.empty()) {
    // Not from an honest worker: whatever request it names stays in flight, to be answered (or re-sent).
    if (counters_.rejected++ % 100 == 0) {
      spdlog::warn("result for request {} from '{}' rejected: {} ({} rejected so far)", r.request_id, r.worker, why,
                   counters_.rejected);
    }
    return;
  }
  const auto sent = sent_.find(r.request_id);
  if (sent == sent_.end()) {
    ++counters_.duplicates;  // not a request of this batch
    return;
  }
  const auto& [index, worker] = sent->second;
  // Only the worker a request went to answers it, for the genome it carried.
  if (r.worker != worker || r.genome_id != genome_ids_[index]) {
    if (counters_.rejected++ % 100 == 0) {
      spdlog::warn(
          "result for request {} claims worker '{}' and genome {}; it went to '{}' with genome {}: rejected ({} "
          "rejected so far)",
          r.request_id, r.worker, r.genome_id, worker, genome_ids_[index], counters_.rejected);
    }
    return;
  }
  if (struck_.erase(r.worker)) spdlog::info("worker {} answers again: it gets requests again", r.worker);
  if (auto w = workers_.find(r.worker); w != workers_.end()) w->second.last_seen = now;
  WorkerRecord* record = nullptr;
  // A worker's own claim, so bounded: a NaN or a year would make the efficiency meaningless.
  const double busy = std::isfinite(r.wall_time) && r.wall_time > 0 ? std::min(r.wall_time, 3600.0) : 0.0;
  if (auto w = records_.find(r.worker); w != records_.end()) {
    record = &w->second;
    record->busy_seconds += busy;
  }
  if (!answered_.insert(r.request_id).second || outcomes_[index]) {
    ++counters_.duplicates;  // answered already (the same request twice, or another copy first)
    if (record) {
      ++record->late_copies;
      record->wasted_seconds += busy;
    }
    in_flight_.erase(r.request_id);
    return;
  }
  std::optional<Time> sent_at;
  if (auto f = in_flight_.find(r.request_id); f != in_flight_.end()) {
    sent_at = f->second.sent;
    round_trips_.push_back(seconds(now - f->second.sent));
    if (round_trips_.size() > 256) round_trips_.pop_front();
    in_flight_.erase(f);
  }
  outcomes_[index] = r.outcome;
  answered_by_[index] = r.worker;
  ++done_;
  if (record) ++record->results;
  // The other copies of this genome no longer count as anyone's load; a worker that held one
  // since before the winning copy was sent was beaten by a backup.
  for (auto f = in_flight_.begin(); f != in_flight_.end();) {
    if (f->second.index != index) {
      ++f;
      continue;
    }
    if (sent_at && f->second.sent < *sent_at && struck_.insert(f->second.worker).second) {
      spdlog::warn(
          "worker {} held request {} for {:.1f} s and a backup copy answered first: {} gets no requests "
          "until it answers",
          f->second.worker, f->first, seconds(now - f->second.sent), f->second.worker);
    }
    f = in_flight_.erase(f);
  }
}

std::uint32_t Dispatcher::load(const std::string& worker) const {
  std::uint32_t n = 0;
  for (const auto& [rid, f] : in_flight_) n += f.worker == worker;
  return n;
}

bool Dispatcher::usable(const std::string& worker) const {
  if (!struck_.count(worker)) return true;
  // Struck workers only while no other worker is live.
  return std::all_of(workers_.begin(), workers_.end(), [&](const auto& w) { return struck_.count(w.first) > 0; });
}

void Dispatcher::send(std::size_t index, const std::string& worker, Time now, std::vector<Dispatch>& out) {
  const std::uint64_t rid = next_request_++;
  in_flight_[rid] = {index, worker, now};
  sent_[rid] = {index, worker};
  ++counters_.sent;
  out.push_back({rid, index, worker});
}

std::vector<Dispatch> Dispatcher::tick(Time now) {
  std::vector<Dispatch> out;
  // Lost workers: nothing heard for worker_timeout. Their requests go back in the queue.
  for (auto it = workers_.begin(); it != workers_.end();) {
    if (now - it->second.last_seen <= settings_.worker_timeout) {
      ++it;
      continue;
    }
    spdlog::warn("worker {} silent for {} ms: presumed gone, its requests go to others", it->first,
                 settings_.worker_timeout.count());
    ++counters_.workers_lost;
    for (auto f = in_flight_.begin(); f != in_flight_.end();) {
      if (f->second.worker == it->first) {
        queue_.push_front(f->second.index);
        ++counters_.redispatched;
        f = in_flight_.erase(f);
      } else {
        ++f;
      }
    }
    it = workers_.erase(it);
  }
  const auto timeout = request_timeout();
  for (auto f = in_flight_.begin(); f != in_flight_.end();) {
    if (now - f->second.sent <= timeout) {
      ++f;
      continue;
    }
    spdlog::warn("request {} to {} unanswered for {:.1f} s: sent again; {} gets no requests until it answers", f->first,
                 f->second.worker, std::chrono::duration<double>(timeout).count(), f->second.worker);
    struck_.insert(f->second.worker);
    queue_.push_front(f->second.index);
    ++counters_.redispatched;
    f = in_flight_.erase(f);
  }
  // Keep every usable worker at its capacity, plus one queued request so it never waits for the
  // round trip between two trials.
  for (const auto& [id, w] : workers_) {
    if (!usable(id)) continue;
    for (std::uint32_t l = load(id); l < w.capacity + 1 && !queue_.empty();) {
      const std::size_t i = queue_.front();
      queue_.pop_front();
      if (outcomes_[i]) continue;  // answered meanwhile (a late result from a presumed-gone worker)
      send(i, id, now, out);
      ++l;
    }
  }
  if (!queue_.empty()) return out;
  // Backups: room left and nothing queued; copy the oldest requests waiting too long elsewhere.
  const auto delay = backup_delay();
  for (const auto& [id, w] : workers_) {
    if (!usable(id)) continue;
    for (std::uint32_t l = load(id); l < w.capacity + 1; ++l) {
      const InFlight* oldest = nullptr;
      std::uint64_t oldest_id = 0;
      for (const auto& [rid, f] : in_flight_) {
        if (f.worker == id || backed_up_.count(f.index) || now - f.sent <= delay) continue;
        if (!oldest || f.sent < oldest->sent) {
          oldest = &f;
          oldest_id = rid;
        }
      }
      if (!oldest) break;
      spdlog::info("request {} has waited {:.1f} s at {}: a backup copy goes to {}", oldest_id,
                   seconds(now - oldest->sent), oldest->worker, id);
      backed_up_.insert(oldest->index);
      ++counters_.backups;
      send(oldest->index, id, now, out);
    }
  }
  return out;
}

std::vector<evolution::Outcome> Dispatcher::outcomes() const {
  std::vector<evolution::Outcome> out;
  for (const auto& o : outcomes_) out.push_back(o.value_or(evolution::Outcome{0, {}, "not evaluated"}));
  return out;
}

}  // namespace taugait::evolution_service
