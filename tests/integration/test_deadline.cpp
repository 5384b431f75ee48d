// A reader on a deadline topic hears about it when its writer stops: this is what lets the
// controller hold its last command and the ownership fail over to the simulator.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>

namespace msg = taugait::msg;
namespace tdds = taugait::dds;
using namespace std::chrono_literals;

TEST(Deadline, MissedDeadlineIsReportedWhenTheWriterStops) {
  auto options = tdds::options_from_environment();
  tdds::Participant a(options), b(options);
  std::atomic<int> callbacks{0};
  tdds::ReaderOptions ro;
  ro.on_deadline_missed = [&] { ++callbacks; };
  tdds::Reader<msg::JointState> reader(b, msg::kJointStateTopic, ro);
  tdds::Writer<msg::JointState> writer(a, msg::kJointStateTopic);
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));

  msg::JointState s;
  s.source("sim");
  msg::JointState got;
  int received = 0;
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < 80; ++i) {  // 0.5 s at 160 Hz
    s.seq(i + 1);
    writer.write(s);
    while (reader.take(got)) ++received;
    next += 6250us;
    std::this_thread::sleep_until(next);
  }
  EXPECT_GT(received, 40);
  const auto missed_while_writing = reader.counters().deadline_missed.load();

  // Silence: the 12.5 ms deadline must be reported within a few periods.
  const auto stop = std::chrono::steady_clock::now();
  while (reader.counters().deadline_missed.load() == missed_while_writing &&
         std::chrono::steady_clock::now() - stop < 1s) {
    std::this_thread::sleep_for(1ms);
  }
  const auto detection = std::chrono::steady_clock::now() - stop;
  EXPECT_GT(reader.counters().deadline_missed.load(), missed_while_writing);
  EXPECT_LT(detection, 100ms);
  EXPECT_GT(callbacks.load(), 0);
  // The writer's own deadline timer fires independently of the reader's: give it a moment.
  for (int i = 0; i < 200 && writer.counters().deadline_missed.load() == 0; ++i) std::this_thread::sleep_for(1ms);
  EXPECT_GT(writer.counters().deadline_missed.load(), 0u);  // the writer knows it missed its offer too
}
