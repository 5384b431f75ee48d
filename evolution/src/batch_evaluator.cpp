#include <taugait/evolution/batch_evaluator.hpp>

#include <atomic>
#include <exception>
#include <thread>

namespace taugait::evolution {

namespace {
Outcome guarded(const GenomeEvaluator& fn, const Genome& g) {
  try {
    return fn(g);
  } catch (const std::exception& e) {
    Outcome o;
    o.error = e.what();
    return o;
  }
}
}  // namespace

std::vector<Outcome> SerialEvaluator::evaluate(std::span<const Genome> batch) {
  std::vector<Outcome> out;
  out.reserve(batch.size());
  for (const auto& g : batch) out.push_back(guarded(fn_, g));
  return out;
}

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) fn(i);
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads && t < n; ++t) pool.emplace_back(work);
  work();
}  // the pool joins here

ThreadPoolEvaluator::ThreadPoolEvaluator(GenomeEvaluator fn, unsigned threads)
    : fn_(std::move(fn)), threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())) {}

std::vector<Outcome> ThreadPoolEvaluator::evaluate(std::span<const Genome> batch) {
  std::vector<Outcome> out(batch.size());
  parallel_for(batch.size(), threads_, [&](std::size_t i) { out[i] = guarded(fn_, batch[i]); });
  return out;
}

}  // namespace taugait::evolution
