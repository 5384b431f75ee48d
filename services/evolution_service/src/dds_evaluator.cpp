#include <taugait/evolution_service/dds_evaluator.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <deque>
#include <map>
#include <set>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/gait/genome_msg.hpp>

namespace taugait::evolution_service {

using Clock = std::chrono::steady_clock;

namespace {
evolution::Outcome outcome_of(const msg::EvaluationResult& r) {
  evolution::Outcome o;
  o.fitness = r.error().to_string().empty() ? r.fitness() : 0.0;
  o.error = r.error().to_string();
  o.metrics = {r.fitness_distance(), r.fitness_frequency(), r.distance()};
  for (double phi : r.leg_frequency()) o.metrics.push_back(phi);
  o.metrics.push_back(r.fell() ? 1.0 : 0.0);
  return o;
}
// Why a result cannot be a trial's outcome ("" if it can): F, F_d and F_m lie in [0, 10], the
// distance and the leg frequencies are finite and not negative.
std::string implausible(const msg::EvaluationResult& r) {
  auto score = [](double v) { return std::isfinite(v) && v >= 0 && v <= 10; };
  if (!score(r.fitness())) return fmt::format("fitness {} outside [0, 10]", r.fitness());
  if (!score(r.fitness_distance())) return fmt::format("F_d {} outside [0, 10]", r.fitness_distance());
  if (!score(r.fitness_frequency())) return fmt::format("F_m {} outside [0, 10]", r.fitness_frequency());
  if (!std::isfinite(r.distance()) || r.distance() < 0) return fmt::format("distance {}", r.distance());
  for (double phi : r.leg_frequency())
    if (!std::isfinite(phi) || phi < 0) return fmt::format("leg frequency {}", phi);
  return "";
}
}  // namespace

struct DdsEvaluator::Impl {
  DispatchSettings settings;
  dds::Writer<msg::EvaluationRequest> requests;
  dds::Reader<msg::EvaluationResult> results;
  dds::Reader<msg::WorkerStatus> statuses;
  std::uint32_t generation = 0;
  std::uint64_t next_request = 1;
  DispatchCounters counters;
  struct Worker {
    std::uint32_t capacity = 1;
    Clock::time_point last_seen;
  };
  std::map<std::string, Worker> workers;

  static dds::ReaderOptions deep() {
    dds::ReaderOptions o;
    o.adjust = [](eprosima::fastdds::dds::DataReaderQos& q) { q.history().depth = 256; };
    return o;
  }
  Impl(dds::Participant& p, DispatchSettings s)
      : settings(std::move(s)),
        requests(p, msg::kEvaluationRequestTopic),
        results(p, msg::kEvaluationResultTopic),
        statuses(p, msg::kWorkerStatusTopic, deep()) {}

  void take_statuses() {
    msg::WorkerStatus st;
    while (statuses.take(st)) {
      auto [it, fresh] = workers.try_emplace(st.worker_id().to_string());
      it->second.capacity = std::max<std::uint32_t>(1, st.capacity());
      it->second.last_seen = Clock::now();
      if (fresh) spdlog::info("worker {} on {} joined (capacity {})", st.worker_id(), st.host(), st.capacity());
    }
  }
};

DdsEvaluator::DdsEvaluator(dds::Participant& participant, DispatchSettings settings)
    : impl_(std::make_unique<Impl>(participant, std::move(settings))) {}
DdsEvaluator::~DdsEvaluator() = default;

void DdsEvaluator::set_generation(std::uint32_t generation) {
  impl_->generation = generation;
}
const DispatchCounters& DdsEvaluator::counters() const {
  return impl_->counters;
}
std::size_t DdsEvaluator::live_workers() const {
  return impl_->workers.size();
}

std::vector<evolution::Outcome> DdsEvaluator::evaluate(std::span<const evolution::Genome> batch) {
  Impl& m = *impl_;
  std::vector<std::optional<evolution::Outcome>> outcomes(batch.size());
  std::vector<msg::Genome> wire;
  for (const auto& g : batch) wire.push_back(gait::to_msg(g, m.settings.method));
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < batch.size(); ++i) queue.push_back(i);
  struct InFlight {
    std::size_t index;
    std::string worker;
    Clock::time_point sent;
  };
  std::map<std::uint64_t, InFlight> in_flight;  // by request id
  std::set<std::uint64_t> answered;
  std::map<std::uint64_t, std::size_t> request_index;  // every request sent this generation -> genome
  std::size_t done = 0;
  auto last_wait_note = Clock::now();

  dds::TakeLoop loop;
  loop.add(m.results, [] {});
  loop.add(m.statuses, [] {});
  while (done < batch.size()) {
    if (auto* s = dds::Shutdown::instance(); s && s->requested()) {
      throw evolution::InvalidInput("interrupted during generation " + std::to_string(m.generation));
    }
    m.take_statuses();
    const auto now = Clock::now();
    // Lost workers: nothing heard for worker_timeout. Their requests go back in the queue.
    for (auto it = m.workers.begin(); it != m.workers.end();) {
      if (now - it->second.last_seen <= m.settings.worker_timeout) {
        ++it;
        continue;
      }
      spdlog::warn("worker {} silent for {} ms: presumed gone, its requests go to others", it->first,
                   m.settings.worker_timeout.count());
      ++m.counters.workers_lost;
      for (auto f = in_flight.begin(); f != in_flight.end();) {
        if (f->second.worker == it->first) {
          queue.push_front(f->second.index);
          ++m.counters.redispatched;
          f = in_flight.erase(f);
        } else {
          ++f;
        }
      }
      it = m.workers.erase(it);
    }
    for (auto f = in_flight.begin(); f != in_flight.end();) {
      if (now - f->second.sent > m.settings.request_timeout) {
        spdlog::warn("request {} to {} unanswered for {} s: sent again", f->first, f->second.worker,
                     m.settings.request_timeout.count() / 1000);
        queue.push_front(f->second.index);
        ++m.counters.redispatched;
        f = in_flight.erase(f);
      } else {
        ++f;
      }
    }
    // Keep every worker at its capacity, plus one request queued so it never waits for the round
    // trip between two trials.
    for (const auto& [id, w] : m.workers) {
      std::uint32_t load = 0;
      for (const auto& [rid, f] : in_flight) load += f.worker == id;
      while (load < w.capacity + 1 && !queue.empty()) {
        const std::size_t i = queue.front();
        queue.pop_front();
        if (outcomes[i]) continue;  // answered meanwhile (a late result from a presumed-gone worker)
        msg::EvaluationRequest r;
        r.run_id(m.settings.run_id);
        r.generation(m.generation);
        r.request_id(m.next_request++);
        r.worker_id(id);
        r.genome(wire[i]);
        r.trial_duration(m.settings.trial_duration);
        r.control_rate(m.settings.control_rate);
        r.seed(batch[i].id);
        m.requests.write(r);
        ++m.counters.sent;
        in_flight[r.request_id()] = {i, id, Clock::now()};
        request_index[r.request_id()] = i;
        ++load;
      }
    }
    if (m.workers.empty() && Clock::now() - last_wait_note > std::chrono::seconds(5)) {
      spdlog::info("waiting for workers (start some with `taugait worker`)");
      last_wait_note = Clock::now();
    }
    loop.run_once(std::chrono::milliseconds(20));
    msg::EvaluationResult r;
    while (m.results.take(r)) {
      if (r.run_id().to_string() != m.settings.run_id) {
        ++m.counters.foreign;  // another run's, on the shared workers
        continue;
      }
      if (r.generation() != m.generation) {
        ++m.counters.stale;
        continue;
      }
      if (const std::string why = implausible(r); !why.empty()) {
        // Not from an honest worker: whatever request it names stays in flight, to be answered
        // (or re-sent).
        if (m.counters.rejected++ % 100 == 0) {
          spdlog::warn("result for request {} from '{}' rejected: {} ({} rejected so far)", r.request_id(),
                       r.worker_id().to_string(), why, m.counters.rejected);
        }
        continue;
      }
      auto sent = request_index.find(r.request_id());
      if (sent == request_index.end() || !answered.insert(r.request_id()).second) {
        ++m.counters.duplicates;  // not ours, or answered already
        continue;
      }
      in_flight.erase(r.request_id());
      if (auto w = m.workers.find(r.worker_id().to_string()); w != m.workers.end()) w->second.last_seen = Clock::now();
      const std::size_t i = sent->second;
      if (outcomes[i]) {
        ++m.counters.duplicates;  // the same genome, sent twice, answered twice: first answer wins
        continue;
      }
      outcomes[i] = outcome_of(r);
      ++done;
    }
  }
  std::vector<evolution::Outcome> out;
  for (auto& o : outcomes) out.push_back(std::move(*o));
  return out;
}

}  // namespace taugait::evolution_service
