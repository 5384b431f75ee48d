// The delay ablation's substrates: zeroed, shuffled and redrawn delays change the delays only,
// each as its contract says, reproducibly from a seed; and its exact sign test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <taugait/experiment/delay_ablation.hpp>

using namespace taugait;
using experiment::DelayAblation;

namespace {

evolution::SubstrateSpec sample() {
  evolution::SubstrateSpec s;
  s.num_inputs = 4, s.num_hidden = 3, s.num_outputs = 2, s.max_delay = 10;
  for (std::uint32_t i = 0; i < 4; ++i)
    for (std::uint32_t h = 0; h < 3; ++h) s.input_hidden.push_back({i, h, 0.1 * (i + 1) - 0.05 * h, (i * 3 + h) % 11});
  for (std::uint32_t h = 0; h < 3; ++h)
    for (std::uint32_t o = 0; o < 2; ++o) s.hidden_output.push_back({h, o, -0.2 * (h + 1), (h * 2 + o) * 2 % 11});
  return s;
}

std::vector<std::uint32_t> delays(const std::vector<evolution::SubstrateLink>& links) {
  std::vector<std::uint32_t> d;
  for (const auto& l : links) d.push_back(l.delay);
  return d;
}

// Everything but the delays.
void expect_same_network(const evolution::SubstrateSpec& a, const evolution::SubstrateSpec& b) {
  ASSERT_EQ(a.input_hidden.size(), b.input_hidden.size());
  ASSERT_EQ(a.hidden_output.size(), b.hidden_output.size());
  for (std::size_t i = 0; i < a.input_hidden.size(); ++i) {
    EXPECT_EQ(a.input_hidden[i].source, b.input_hidden[i].source);
    EXPECT_EQ(a.input_hidden[i].target, b.input_hidden[i].target);
    EXPECT_EQ(a.input_hidden[i].weight, b.input_hidden[i].weight);
  }
  for (std::size_t i = 0; i < a.hidden_output.size(); ++i)
    EXPECT_EQ(a.hidden_output[i].weight, b.hidden_output[i].weight);
}

}  // namespace

TEST(DelayAblation, ZeroedShuffledAndRedrawnChangeOnlyTheDelaysAsSaid) {
  const auto spec = sample();
  evolution::Rng rng(7);
  const auto evolved = experiment::ablate_delays(spec, DelayAblation::evolved, rng);
  EXPECT_EQ(delays(evolved.input_hidden), delays(spec.input_hidden));

  const auto zeroed = experiment::ablate_delays(spec, DelayAblation::zeroed, rng);
  expect_same_network(zeroed, spec);
  for (const auto* links : {&zeroed.input_hidden, &zeroed.hidden_output})
    for (const auto& l : *links) EXPECT_EQ(l.delay, 0u);

  // A shuffle keeps each stage's delays, on other links.
  const auto shuffled = experiment::ablate_delays(spec, DelayAblation::shuffled, rng);
  expect_same_network(shuffled, spec);
  for (auto [a, b] : {std::pair{&shuffled.input_hidden, &spec.input_hidden},
                      std::pair{&shuffled.hidden_output, &spec.hidden_output}}) {
    auto x = delays(*a), y = delays(*b);
    std::sort(x.begin(), x.end()), std::sort(y.begin(), y.end());
    EXPECT_EQ(x, y);
  }
  EXPECT_NE(delays(shuffled.input_hidden), delays(spec.input_hidden));

  // Redrawn delays stay within 0..max_delay and take more than one value.
  const auto redrawn = experiment::ablate_delays(spec, DelayAblation::redrawn, rng);
  expect_same_network(redrawn, spec);
  const auto d = delays(redrawn.input_hidden);
  EXPECT_LE(*std::max_element(d.begin(), d.end()), spec.max_delay);
  EXPECT_NE(*std::min_element(d.begin(), d.end()), *std::max_element(d.begin(), d.end()));

  // The same seed, the same draws.
  evolution::Rng again(7);
  experiment::ablate_delays(spec, DelayAblation::zeroed, again);
  EXPECT_EQ(delays(experiment::ablate_delays(spec, DelayAblation::shuffled, again).input_hidden),
            delays(shuffled.input_hidden));
}

TEST(DelayAblation, TheSignTestIsTheExactBinomialTail) {
  EXPECT_DOUBLE_EQ(experiment::sign_test_p(0, 10), 2.0 / 1024);
  EXPECT_DOUBLE_EQ(experiment::sign_test_p(10, 10), 2.0 / 1024);
  EXPECT_NEAR(experiment::sign_test_p(2, 10), 2.0 * (1 + 10 + 45) / 1024, 1e-12);
  EXPECT_NEAR(experiment::sign_test_p(8, 10), 2.0 * (1 + 10 + 45) / 1024, 1e-12);
  EXPECT_DOUBLE_EQ(experiment::sign_test_p(5, 10), 1.0);
  EXPECT_DOUBLE_EQ(experiment::sign_test_p(3, 7), 1.0);  // 3 or 4 of 7: the middle, both tails
  EXPECT_NEAR(experiment::sign_test_p(1, 7), 2.0 * (1 + 7) / 128, 1e-12);
  EXPECT_DOUBLE_EQ(experiment::sign_test_p(0, 0), 1.0);
}
