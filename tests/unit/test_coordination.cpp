// The gait-coordination metric on signals whose answer is known: legs in phase, in anti-phase
// pairs (a trot), in a quarter-phase sequence (a four-beat walk), with a still leg, with noise.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <taugait/experiment/coordination.hpp>

using taugait::experiment::measure_coordination;
using taugait::experiment::pair_index;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

constexpr double kRate = 160, kFrequency = 1.32, kPi = std::numbers::pi;

// Four legs, 6 s at 160 Hz: a_k cos(2 pi f t + phi_k) + offset_k.
std::vector<std::vector<double>> legs(const std::vector<double>& phase, const std::vector<double>& amplitude = {},
                                      double noise = 0) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0, noise > 0 ? noise : 1);
  std::vector<std::vector<double>> out(phase.size());
  for (std::size_t k = 0; k < phase.size(); ++k) {
    const double a = amplitude.empty() ? 0.3 : amplitude[k];
    for (int i = 0; i < 960; ++i) {
      const double t = i / kRate;
      out[k].push_back(a * std::cos(2 * kPi * kFrequency * t + phase[k]) - 0.4 + 0.1 * static_cast<double>(k) +
                       (noise > 0 ? n(rng) : 0));
    }
  }
  return out;
}

double lag(const taugait::experiment::Coordination& c, std::size_t i, std::size_t j) {
  return c.pair_lag[pair_index(i, j, 4)];
}

}  // namespace

TEST(Coordination, LegsInPhaseAreSynchronous) {
  const auto c = measure_coordination(legs({0, 0, 0, 0}), kRate);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.frequency, kFrequency, 0.01);
  EXPECT_NEAR(c.synchrony, 1, 1e-6);
  EXPECT_NEAR(c.phase_shift(), 0, 1e-6);
  for (double l : c.pair_lag) EXPECT_NEAR(l, 0, 1e-6);
  for (double a : c.amplitude) EXPECT_NEAR(a, 0.3, 0.01);
}

TEST(Coordination, TrotHasAntiPhasePairsAndNoSynchrony) {
  // Legs 0 and 2 (a diagonal) together, 1 and 3 half a cycle later.
  const auto c = measure_coordination(legs({0, kPi, 0, kPi}), kRate);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.synchrony, 0, 1e-3);
  EXPECT_NEAR(lag(c, 0, 1), 0.5, 1e-3);
  EXPECT_NEAR(lag(c, 0, 2), 0.0, 1e-3);
  EXPECT_NEAR(lag(c, 1, 3), 0.0, 1e-3);
  EXPECT_NEAR(lag(c, 2, 3), 0.5, 1e-3);
  EXPECT_NEAR(c.mean_pair_lag, 4 * 0.5 / 6, 1e-3);
}

TEST(Coordination, QuarterPhaseWalk) {
  const auto c = measure_coordination(legs({0, kPi / 2, kPi, 3 * kPi / 2}), kRate);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.synchrony, 0, 1e-3);
  EXPECT_NEAR(lag(c, 0, 1), 0.25, 1e-3);
  EXPECT_NEAR(lag(c, 0, 2), 0.5, 1e-3);
  EXPECT_NEAR(lag(c, 0, 3), 0.25, 1e-3);  // three quarters one way is one quarter the other
  EXPECT_NEAR(lag(c, 1, 2), 0.25, 1e-3);
  EXPECT_NEAR(c.phase[1], kPi / 2, 1e-3);   // relative to leg 0,
  EXPECT_NEAR(c.phase[3], -kPi / 2, 1e-3);  // wrapped into (-pi, pi]
}

TEST(Coordination, TwoLegsAQuarterApartHaveSynchronyCos45) {
  const auto c = measure_coordination(legs({0, kPi / 2}), kRate);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(lag(c, 0, 1), 0.25, 1e-3);
  EXPECT_NEAR(c.synchrony, std::cos(kPi / 4), 1e-3);
}

TEST(Coordination, AStillLegTakesNoPart) {
  const auto c = measure_coordination(legs({0, 0, kPi, 0}, {0.3, 0.0, 0.3, 0.3}), kRate);
  ASSERT_TRUE(c.valid);
  EXPECT_FALSE(c.moving[1]);
  EXPECT_TRUE(std::isnan(lag(c, 0, 1)));
  EXPECT_NEAR(lag(c, 0, 2), 0.5, 1e-3);
  EXPECT_NEAR(c.synchrony, 1.0 / 3, 1e-3);  // |1 - 1 + 1| / 3
}

TEST(Coordination, NoiseMovesTheAnswerLittle) {
  const auto c = measure_coordination(legs({0, kPi, 0, kPi}, {}, 0.05), kRate);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.frequency, kFrequency, 0.02);
  EXPECT_NEAR(lag(c, 0, 1), 0.5, 0.02);
  EXPECT_LT(c.synchrony, 0.05);
}

TEST(Coordination, UnequalAmplitudesWeighTheSynchrony) {
  // A big pair in phase, a small pair against it: mostly synchronous.
  const auto c = measure_coordination(legs({0, 0, kPi, kPi}, {0.3, 0.3, 0.1, 0.1}), kRate);
  EXPECT_NEAR(c.synchrony, 0.4 / 0.8, 1e-3);
}

TEST(Coordination, FindsAnotherFrequency) {
  std::vector<std::vector<double>> s(2);
  for (int i = 0; i < 960; ++i) {
    s[0].push_back(std::sin(2 * kPi * 2.5 * i / kRate));
    s[1].push_back(-std::sin(2 * kPi * 2.5 * i / kRate));
  }
  const auto c = measure_coordination(s, kRate);
  EXPECT_NEAR(c.frequency, 2.5, 0.01);
  EXPECT_NEAR(c.pair_lag[0], 0.5, 1e-3);
}

TEST(Coordination, NothingMovesIsNotValid) {
  const auto c = measure_coordination(legs({0, 0, 0, 0}, {0, 0, 0, 0}), kRate);
  EXPECT_FALSE(c.valid);
}

TEST(Coordination, TooShortIsNotValid) {
  std::vector<std::vector<double>> s(2, std::vector<double>(100, 0.0));  // 0.6 s, all of it the transient
  EXPECT_FALSE(measure_coordination(s, kRate).valid);
}

TEST(Coordination, BadInputIsNamed) {
  EXPECT_THROW(measure_coordination({}, kRate), std::invalid_argument);
  auto ragged = legs({0, 0});
  ragged[1].pop_back();
  EXPECT_THAT([&] { measure_coordination(ragged, kRate); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("leg 1 has 959 samples")));
  auto nan = legs({0, 0});
  nan[0][5] = std::nan("");
  EXPECT_THROW(measure_coordination(nan, kRate), std::invalid_argument);
  EXPECT_THROW(measure_coordination(legs({0, 0}), 0), std::invalid_argument);
}

TEST(Coordination, PairIndexEnumeratesPairsInOrder) {
  std::size_t expected = 0;
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t j = i + 1; j < 5; ++j) EXPECT_EQ(pair_index(i, j, 5), expected++);
}
