// The independent witness: Wireshark's RTPS dissector (tshark) sees our topic name, the ROS 2
// type name and the type object (PID_TYPE_OBJECTV1, 0x0072; tshark 4.0 labels it "Unknown")
// in the publication's DATA(w).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <thread>

#include "process.hpp"

using taugait::test::Process;
using namespace std::chrono_literals;

TEST(Wire, DiscoveryCarriesTopicTypeNameAndTypeObject) {
  ASSERT_TRUE(std::filesystem::exists("/usr/bin/tshark")) << "tshark is missing: run scripts/setup.sh";
  const std::string capture = ::testing::TempDir() + "/taugait_wire.pcapng";
  std::filesystem::remove(capture);
  Process tshark({"/usr/bin/tshark", "-i", "lo", "-q", "-w", capture});
  // tshark says "Capturing on 'Loopback: lo'" once it is listening.
  for (int i = 0; i < 100 && tshark.err().find("Capturing on") == std::string::npos; ++i) {
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_NE(tshark.err().find("Capturing on"), std::string::npos) << tshark.err();

  // Endpoint discovery (DATA(w)) is only sent to participants that were discovered: a subscriber
  // must be there, as it is in any real deployment.
  Process pub({taugait::test::taugait_bin(), "topic", "pub", "rt/taugait/joint_command", "{source: wire}", "-r", "20",
               "-n", "40"});
  Process echo({taugait::test::taugait_bin(), "topic", "echo", "rt/taugait/joint_command", "-n", "5"});
  ASSERT_EQ(echo.wait(30s).value_or(-1), 0) << echo.err();
  ASSERT_EQ(pub.wait(30s).value_or(-1), 0) << pub.err();
  tshark.signal(SIGINT);
  ASSERT_TRUE(tshark.wait(10s).has_value());

  Process read({"/usr/bin/tshark", "-r", capture, "-V", "-Y", "rtps.param.topicName == \"rt/taugait/joint_command\""});
  ASSERT_EQ(read.wait(60s).value_or(-1), 0) << read.err();
  const std::string& text = read.out();
  EXPECT_NE(text.find("topic: rt/taugait/joint_command"), std::string::npos);
  EXPECT_NE(text.find("typeName: taugait::msg::dds_::JointCommand_"), std::string::npos);
  EXPECT_NE(text.find("parameterId: Unknown (0x0072)"), std::string::npos) << "no type object in DATA(w)";
  EXPECT_NE(text.find("parameterId: Unknown (0x0069)"), std::string::npos) << "no type identifier in DATA(w)";
}
