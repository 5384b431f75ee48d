#include <taugait/evolution_service/dds_evaluator.hpp>

#include <spdlog/spdlog.h>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution_service/addressee_filter.hpp>
#include <taugait/gait/evaluation_msg.hpp>
#include <taugait/gait/genome_msg.hpp>

namespace taugait::evolution_service {

using Clock = Dispatcher::Clock;

namespace {
// The one conversion of a result message into the core's terms.
ArrivedResult arrived(const msg::EvaluationResult& r) {
  ArrivedResult a;
  a.run_id = r.run_id().to_string();
  a.generation = r.generation();
  a.request_id = r.request_id();
  a.genome_id = r.genome_id();
  a.worker = r.worker_id().to_string();
  a.outcome = gait::outcome_of(r);
  a.wall_time = r.wall_time();
  return a;
}
}  // namespace

struct DdsEvaluator::Impl {
  Dispatcher core;  // holds the settings too
  dds::Writer<msg::EvaluationRequest> requests;
  dds::Reader<msg::EvaluationResult> results;
  dds::Reader<msg::WorkerStatus> statuses;
  std::uint32_t generation = 0;
  Clock::time_point listening_since = Clock::now();
  EvaluatingSpan evaluating;

  static dds::ReaderOptions deep() {
    dds::ReaderOptions o;
    o.adjust = [](eprosima::fastdds::dds::DataReaderQos& q) { q.history().depth = 256; };
    return o;
  }
  // The writer filters for each worker's reader (addressee_filter.hpp), for as many workers as
  // the dispatcher may use at once and more (Fast DDS's default allows 32).
  static dds::WriterOptions filtering(dds::Participant& p) {
    register_addressee_filter(p);
    dds::WriterOptions o;
    o.adjust = [](eprosima::fastdds::dds::DataWriterQos& q) {
      q.writer_resource_limits().reader_filters_allocation = {0, 1024, 1};
    };
    return o;
  }
  Impl(dds::Participant& p, DispatchSettings s)
      : core(std::move(s)),
        requests(p, msg::kEvaluationRequestTopic, filtering(p)),
        results(p, msg::kEvaluationResultTopic),
        statuses(p, msg::kWorkerStatusTopic, deep()) {}
};

DdsEvaluator::DdsEvaluator(dds::Participant& participant, DispatchSettings settings)
    : impl_(std::make_unique<Impl>(participant, std::move(settings))) {}
DdsEvaluator::~DdsEvaluator() = default;

void DdsEvaluator::set_generation(std::uint32_t generation) {
  impl_->generation = generation;
}
const DispatchCounters& DdsEvaluator::counters() const {
  return impl_->core.counters();
}
const std::map<std::string, WorkerRecord>& DdsEvaluator::worker_records() const {
  return impl_->core.worker_records();
}
Dispatcher::Time DdsEvaluator::listening_since() const {
  return impl_->listening_since;
}
const DdsEvaluator::EvaluatingSpan& DdsEvaluator::evaluating() const {
  return impl_->evaluating;
}
std::size_t DdsEvaluator::live_workers() const {
  return impl_->core.live_workers();
}
const std::string& DdsEvaluator::answered_by(std::size_t index) const {
  return impl_->core.answered_by(index);
}

std::vector<evolution::Outcome> DdsEvaluator::evaluate(std::span<const evolution::Genome> batch) {
  Impl& m = *impl_;
  const auto wall_start = std::chrono::system_clock::now();
  const auto start = Clock::now();
  if (m.evaluating.from == std::chrono::system_clock::time_point{}) m.evaluating.from = wall_start;
  // Counted however evaluate() ends (a shutdown throws out of it).
  struct Span {
    EvaluatingSpan& span;
    Clock::time_point start;
    ~Span() {
      span.until = std::chrono::system_clock::now();
      span.seconds += std::chrono::duration<double>(Clock::now() - start).count();
    }
  } span{m.evaluating, start};
  std::vector<msg::Genome> wire;
  std::vector<std::uint64_t> ids;
  for (const auto& g : batch) {
    wire.push_back(gait::to_msg(g, m.core.settings().method));
    ids.push_back(g.id);
  }
  m.core.begin(m.generation, std::move(ids));
  auto last_wait_note = Clock::now();
  dds::TakeLoop loop;
  loop.add(m.results, [] {});
  loop.add(m.statuses, [] {});
  while (!m.core.done()) {
    if (auto* s = dds::Shutdown::instance(); s && s->requested()) {
      throw dds::ShutdownRequested("interrupted during generation " + std::to_string(m.generation));
    }
    msg::WorkerStatus st;
    eprosima::fastdds::dds::SampleInfo info;
    while (m.statuses.take(st, &info)) {
      // Not yet a worker to send to: a request written now would be lost. It announces again.
      if (!m.requests.reaches_participant_of(info.publication_handle)) {
        m.core.worker_unreachable(st.worker_id().to_string(), Clock::now(), st.host().to_string());
        continue;
      }
      m.core.worker_seen(st.worker_id().to_string(), st.capacity(), Clock::now(), st.host().to_string(),
                         st.setup_fingerprint().to_string());
    }
    if (const std::string why = m.core.stalled(Clock::now()); !why.empty())
      throw BadInput("generation " + std::to_string(m.generation) + " cannot be evaluated: " + why);
    for (const Dispatch& d : m.core.tick(Clock::now())) {
      msg::EvaluationRequest r;
      r.run_id(m.core.settings().run_id);
      r.generation(m.generation);
      r.request_id(d.request_id);
      r.worker_id(d.worker);
      r.genome(wire[d.index]);
      r.trial_duration(m.core.settings().trial_duration);
      r.control_rate(m.core.settings().control_rate);
      r.setup_fingerprint(m.core.settings().setup_fingerprint);
      m.requests.write(r);
    }
    if (m.core.live_workers() == 0 && Clock::now() - last_wait_note > std::chrono::seconds(5)) {
      spdlog::info("waiting for workers (start some with `taugait worker`)");
      last_wait_note = Clock::now();
    }
    loop.run_once(std::chrono::milliseconds(20));
    msg::EvaluationResult r;
    while (m.results.take(r)) m.core.result(arrived(r), Clock::now());
  }
  return m.core.outcomes();
}

}  // namespace taugait::evolution_service
