// The thread-pool evaluator and parallel_for: every genome evaluated once, on several threads,
// each outcome in its genome's place, and an evaluator's exception kept as that genome's error.
// Also run under ThreadSanitizer (scripts/sanitize.sh thread).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>

using namespace taugait::evolution;
using namespace std::chrono_literals;

namespace {

std::vector<Genome> genomes(std::size_t n) {
  std::vector<Genome> g(n);
  for (std::size_t i = 0; i < n; ++i) g[i].id = 1000 + i;
  return g;
}

Outcome score(const Genome& g) {
  return {static_cast<double>(g.id % 97) / 10, {static_cast<double>(g.id)}, ""};
}

}  // namespace

TEST(ThreadPoolEvaluator, EachGenomeOnceInItsPlaceOnSeveralThreads) {
  const auto batch = genomes(300);
  std::vector<std::atomic<int>> calls(batch.size());
  std::mutex m;
  std::condition_variable cv;
  std::set<std::thread::id> threads;
  ThreadPoolEvaluator pool(
      [&](const Genome& g) {
        {
          std::unique_lock lock(m);
          threads.insert(std::this_thread::get_id());
          cv.notify_all();
          // The first genome waits (bounded) until a second thread has taken one, so the batch
          // is certainly shared.
          if (g.id == 1000) cv.wait_for(lock, 5s, [&] { return threads.size() > 1; });
        }
        ++calls[g.id - 1000];
        return score(g);
      },
      4);
  EXPECT_EQ(pool.threads(), 4u);
  const std::vector<Outcome> out = pool.evaluate(batch);
  const std::vector<Outcome> serial = SerialEvaluator(score).evaluate(batch);
  ASSERT_EQ(out.size(), batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(calls[i].load(), 1) << "genome " << batch[i].id;
    EXPECT_EQ(out[i].fitness, serial[i].fitness) << i;
    EXPECT_EQ(out[i].metrics, serial[i].metrics) << i;
  }
  EXPECT_GT(threads.size(), 1u);
  EXPECT_LE(threads.size(), 4u);
}

TEST(ThreadPoolEvaluator, AnEvaluatorsExceptionIsThatGenomesErrorAlone) {
  const auto batch = genomes(40);
  ThreadPoolEvaluator pool(
      [](const Genome& g) {
        if (g.id == 1007) throw std::runtime_error("no simulator for genome 1007");
        return score(g);
      },
      3);
  const std::vector<Outcome> out = pool.evaluate(batch);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (batch[i].id == 1007) {
      EXPECT_EQ(out[i].error, "no simulator for genome 1007");
      EXPECT_EQ(out[i].fitness, 0);
    } else {
      EXPECT_EQ(out[i].error, "") << i;
      EXPECT_EQ(out[i].fitness, score(batch[i]).fitness) << i;
    }
  }
}

TEST(ParallelFor, FewerItemsThanThreadsAndNoneAtAll) {
  std::vector<std::atomic<int>> hits(3);
  parallel_for(3, 8, [&](std::size_t i) { ++hits[i]; });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  std::atomic<int> none{0};
  parallel_for(0, 4, [&](std::size_t) { ++none; });
  EXPECT_EQ(none.load(), 0);
  EXPECT_TRUE(ThreadPoolEvaluator(score, 2).evaluate({}).empty());
}
