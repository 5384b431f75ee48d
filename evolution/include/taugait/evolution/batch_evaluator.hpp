// The evaluation seam: a batch of genomes in, one outcome per genome out, in the same order.
// Evolution never sees how (in this thread, a thread pool, DDS workers on other hosts); the
// evaluator never sees the population. The genome evaluator must be a pure function of the
// genome (and its own fixed settings), so that the order and place of evaluation do not matter.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include <taugait/evolution/genome.hpp>

namespace taugait::evolution {

struct Outcome {
  double fitness = 0;
  std::vector<double> metrics;  // evaluator-defined extras (fitness parts, distance, ...)
  std::string error;            // non-empty when the genome could not be evaluated (fitness 0)
};

using GenomeEvaluator = std::function<Outcome(const Genome&)>;

// Calls fn(i) for every i in [0, n) on `threads` threads (0 = hardware concurrency, this one
// among them), each taking the next index from a shared counter; returns when all are done. fn
// must be thread-safe and must not throw.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn);

class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  virtual std::vector<Outcome> evaluate(std::span<const Genome> batch) = 0;
};

class SerialEvaluator : public BatchEvaluator {
 public:
  explicit SerialEvaluator(GenomeEvaluator fn) : fn_(std::move(fn)) {}
  std::vector<Outcome> evaluate(std::span<const Genome> batch) override;

 private:
  GenomeEvaluator fn_;
};

// `threads` workers (0 = hardware concurrency) take genomes from a shared counter; each call of
// the evaluator may run on any of them, so it must be thread-safe. An exception from the
// evaluator becomes that genome's Outcome::error.
class ThreadPoolEvaluator : public BatchEvaluator {
 public:
  ThreadPoolEvaluator(GenomeEvaluator fn, unsigned threads = 0);
  std::vector<Outcome> evaluate(std::span<const Genome> batch) override;
  unsigned threads() const { return threads_; }

 private:
  GenomeEvaluator fn_;
  unsigned threads_;
};

}  // namespace taugait::evolution
