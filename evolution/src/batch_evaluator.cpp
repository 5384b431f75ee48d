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

ThreadPoolEvaluator::ThreadPoolEvaluator(GenomeEvaluator fn, unsigned threads)
    : fn_(std::move(fn)), threads_(threads ? threads : std::max(1u, std::thread::hardware_concurrency())) {}

std::vector<Outcome> ThreadPoolEvaluator::evaluate(std::span<const Genome> batch) {
  std::vector<Outcome> out(batch.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < batch.size(); i = next++) out[i] = guarded(fn_, batch[i]);
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads_ && t < batch.size(); ++t) pool.emplace_back(work);
  work();
  pool.clear();  // joins
  return out;
}

}  // namespace taugait::evolution
