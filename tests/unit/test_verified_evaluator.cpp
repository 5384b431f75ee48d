// The best of a batch is always a locally computed outcome: forged results are replaced until
// the top one is confirmed.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include <taugait/evolution/verified_evaluator.hpp>

using namespace taugait::evolution;

namespace {
// The honest score of a genome is its id / 10; `forged` ids come back from the "remote" as 9.9.
struct Remote : BatchEvaluator {
  std::map<std::uint64_t, double> forged;
  std::vector<Outcome> evaluate(std::span<const Genome> batch) override {
    std::vector<Outcome> out;
    for (const auto& g : batch) {
      auto f = forged.find(g.id);
      out.push_back({f != forged.end() ? f->second : static_cast<double>(g.id) / 10, {}, ""});
    }
    return out;
  }
};
std::vector<Genome> genomes(int n) {
  std::vector<Genome> v(n);
  for (int i = 0; i < n; ++i) v[i].id = static_cast<std::uint64_t>(i);
  return v;
}
}  // namespace

TEST(BestVerifiedEvaluator, HonestResultsCostOneLocalTrial) {
  Remote remote;
  int local_calls = 0;
  BestVerifiedEvaluator e(remote, [&](const Genome& g) {
    ++local_calls;
    return Outcome{static_cast<double>(g.id) / 10, {}, ""};
  });
  const auto batch = genomes(10);
  const auto out = e.evaluate(batch);
  EXPECT_EQ(local_calls, 1);
  EXPECT_EQ(e.contradicted(), 0u);
  EXPECT_DOUBLE_EQ(out[9].fitness, 0.9);
}

TEST(BestVerifiedEvaluator, ForgedTopResultsAreReplacedUntilTheBestIsConfirmed) {
  Remote remote;
  remote.forged = {{2, 9.9}, {5, 9.8}, {7, 1e3}};
  std::vector<std::size_t> reported;
  BestVerifiedEvaluator e(
      remote,
      [](const Genome& g) {
        return Outcome{static_cast<double>(g.id) / 10, {}, ""};
      },
      [&](std::size_t i, const Outcome& remote_outcome, const Outcome& local) {
        reported.push_back(i);
        EXPECT_GT(remote_outcome.fitness, local.fitness);
      });
  const auto out = e.evaluate(genomes(10));
  EXPECT_EQ(reported, (std::vector<std::size_t>{7, 2, 5}));  // in order of the forged score
  EXPECT_EQ(e.rescored(), 4u);                               // the three forgeries and genome 9
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_DOUBLE_EQ(out[i].fitness, static_cast<double>(i) / 10);
}

TEST(BestVerifiedEvaluator, ALocalFailureContradictsARemoteScore) {
  Remote remote;
  BestVerifiedEvaluator e(remote, [](const Genome& g) -> Outcome {
    if (g.id == 3) throw std::runtime_error("cannot decode");
    return Outcome{static_cast<double>(g.id) / 10, {}, ""};
  });
  const auto out = e.evaluate(genomes(4));
  EXPECT_EQ(out[3].error, "cannot decode");
  EXPECT_EQ(out[3].fitness, 0);
  EXPECT_EQ(e.contradicted(), 1u);
  EXPECT_TRUE(same_outcome(Outcome{0, {}, "a"}, Outcome{0, {}, "b"}));
  EXPECT_FALSE(same_outcome(Outcome{1, {}, ""}, Outcome{1 + 1e-6, {}, ""}));
}
