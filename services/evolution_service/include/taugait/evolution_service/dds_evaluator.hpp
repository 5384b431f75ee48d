// The evolution core's BatchEvaluator over DDS workers: a thin shell that writes the requests
// the dispatch core (dispatcher.hpp, where the rules are) asks for, and feeds it worker statuses,
// results and the time.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <taugait/dds/participant.hpp>
#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution_service/dispatcher.hpp>

namespace taugait::evolution_service {

class DdsEvaluator : public evolution::BatchEvaluator {
 public:
  DdsEvaluator(dds::Participant& participant, DispatchSettings settings);
  ~DdsEvaluator() override;
  void set_generation(std::uint32_t generation);
  std::vector<evolution::Outcome> evaluate(std::span<const evolution::Genome> batch) override;
  const DispatchCounters& counters() const;
  const std::map<std::string, WorkerRecord>& worker_records() const;
  // When this evaluator began to listen for workers (a worker's time to match is from here).
  Dispatcher::Time listening_since() const;
  // The wall-clock span of its evaluate() calls: from the first one's start to the last one's
  // end, and their total; what dispatch efficiency is measured over.
  struct EvaluatingSpan {
    std::chrono::system_clock::time_point from, until;
    double seconds = 0;
  };
  const EvaluatingSpan& evaluating() const;
  std::size_t live_workers() const;
  // The worker whose result the last batch used for genome `index`.
  const std::string& answered_by(std::size_t index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taugait::evolution_service
