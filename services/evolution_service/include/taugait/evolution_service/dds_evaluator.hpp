// The evolution core's BatchEvaluator over DDS workers. Work is pulled, not pre-split: each live
// worker is kept at its announced capacity plus one queued request, so fast workers take more and
// none idles through a round trip. A worker silent for
// `worker_timeout` (no status) is presumed gone and its requests go to others, as does a request
// unanswered for `request_timeout`. Results for another run (several services may share the
// workers, as in a study), from an earlier generation, or for a request already answered, are
// ignored and counted; so are results no trial can produce (NaN or out-of-range scores). Since a trial is a pure
// function of its genome, the outcome of a generation does not depend on which worker ran what, or in which order.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <taugait/dds/participant.hpp>
#include <taugait/evolution/batch_evaluator.hpp>

namespace taugait::evolution_service {

struct DispatchSettings {
  std::string run_id;
  std::string method;
  double trial_duration = 6.0;
  double control_rate = 160.0;
  std::chrono::milliseconds worker_timeout{3000};
  std::chrono::milliseconds request_timeout{120000};
};

struct DispatchCounters {
  std::uint64_t sent = 0, redispatched = 0, duplicates = 0, stale = 0, foreign = 0, rejected = 0, workers_lost = 0;
};

class DdsEvaluator : public evolution::BatchEvaluator {
 public:
  DdsEvaluator(dds::Participant& participant, DispatchSettings settings);
  ~DdsEvaluator() override;
  void set_generation(std::uint32_t generation);
  std::vector<evolution::Outcome> evaluate(std::span<const evolution::Genome> batch) override;
  const DispatchCounters& counters() const;
  std::size_t live_workers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taugait::evolution_service
