// The trial signals file: what is written reads back bit for bit, old files still read, and a
// bad one is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <taugait/sim/signals_csv.hpp>

using namespace taugait;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

const std::vector<std::string> kNames(std::begin(robot::kQuadratotJointNames), std::end(robot::kQuadratotJointNames));

sim::TrialSignals sample() {
  sim::TrialSignals s;
  for (int k = 0; k < 5; ++k) {
    s.time.push_back(k / 160.0);
    robot::JointArray c(robot::kQuadratotJoints), p(robot::kQuadratotJoints);
    for (std::size_t j = 0; j < c.size(); ++j) {
      const auto x = static_cast<double>(j);
      c[j] = std::sin(0.1 * k + x) / 3, p[j] = std::cos(0.3 * k * x) / 7;
    }
    s.command.push_back(c);
    s.position.push_back(p);
    s.base_position.push_back({0.001 * k, -0.1 / 3 * k, 0.14});
    const double a = 0.01 * k;
    s.base_orientation.push_back({0, 0, std::sin(a / 2), std::cos(a / 2)});
  }
  return s;
}

std::string write(const sim::TrialSignals& s) {
  const std::string path = ::testing::TempDir() + "/signals_roundtrip.csv";
  std::ofstream out(path);
  sim::write_signals_csv(out, s, kNames);
  return path;
}

}  // namespace

TEST(SignalsCsv, WhatIsWrittenReadsBackBitForBit) {
  const auto s = sample();
  const auto f = sim::read_signals_csv(write(s), kNames);
  EXPECT_TRUE(f.has_command && f.has_base && f.has_orientation);
  EXPECT_EQ(f.signals.time, s.time);
  EXPECT_EQ(f.signals.command, s.command);
  EXPECT_EQ(f.signals.position, s.position);
  EXPECT_EQ(f.signals.base_position, s.base_position);
  EXPECT_EQ(f.signals.base_orientation, s.base_orientation);
}

TEST(SignalsCsv, AFileWithoutTheQuaternionReadsWithTheIdentity) {
  const std::string path = ::testing::TempDir() + "/signals_old.csv";
  {
    std::ofstream f(path);
    f << "time";
    for (const auto& n : kNames) f << ",command_" << n;
    for (const auto& n : kNames) f << ",position_" << n;
    f << ",base_x,base_y,base_z\n0";
    for (int i = 0; i < 18; ++i) f << "," << i;
    f << ",1,2,3\n";
  }
  const auto f = sim::read_signals_csv(path, kNames);
  EXPECT_FALSE(f.has_orientation);
  ASSERT_EQ(f.signals.time.size(), 1u);
  EXPECT_EQ(f.signals.position[0][8], 17);
  EXPECT_EQ(f.signals.base_position[0], (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(f.signals.base_orientation[0], (std::array<double, 4>{0, 0, 0, 1}));
}

TEST(SignalsCsv, ABadFileIsNamedWithItsLineAndColumn) {
  const std::string path = write(sample());
  std::ofstream(path, std::ios::app) << "0.5,x\n";
  EXPECT_THAT([&] { sim::read_signals_csv(path, kNames); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr(path + ":7: 2 cells, the header has 26: no value for 'position_upper_left_hip'")));
  EXPECT_THROW(sim::read_signals_csv(path, {"a", "b"}), std::invalid_argument);  // no position_a column
  EXPECT_THROW(sim::read_signals_csv(::testing::TempDir() + "/no-such.csv", kNames), std::invalid_argument);
}

TEST(SignalsCsv, RowsOutOfTimeOrderOrSpanningMoreThanADayAreRefused) {
  auto refusal = [](double second_time) {
    sim::TrialSignals s = sample();
    s.time[1] = second_time;
    try {
      sim::read_signals_csv(write(s), kNames);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal(-1).find(":3: time -1 is before the previous row's 0"), std::string::npos) << refusal(-1);
  EXPECT_NE(refusal(1e308).find("more than 86400 s after the first row's"), std::string::npos) << refusal(1e308);
  EXPECT_EQ(refusal(0.5 / 160), "");
  EXPECT_THAT([&] { sim::read_signals_csv("/dev/zero", kNames); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("is a character device, not a regular file")))
      << "a device was read";
}
