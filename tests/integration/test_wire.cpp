// The independent witness: Wireshark's RTPS dissector (tshark) sees our topic name, the ROS 2
// type name and the type object (PID_TYPE_OBJECTV1, 0x0072; tshark 4.0 labels it "Unknown")
// in the publication's DATA(w).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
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

namespace {
// What each publication (DATA(w)) in a capture announces: topic -> "type durability reliability".
std::map<std::string, std::string> announced_publications(const std::string& capture) {
  Process read({"/usr/bin/tshark", "-r", capture, "-V", "-Y", "rtps.param.topicName"});
  EXPECT_EQ(read.wait(60s).value_or(-1), 0) << read.err();
  std::map<std::string, std::string> out;
  const std::string& text = read.out();
  for (std::size_t at = text.find("submessageId: DATA"); at != std::string::npos;) {
    const std::size_t next = text.find("submessageId: DATA", at + 1);
    const std::string sm = text.substr(at, next == std::string::npos ? std::string::npos : next - at);
    at = next;
    const std::size_t payload = sm.find("serializedData");
    if (payload == std::string::npos ||
        sm.substr(0, payload).find("ENTITYID_BUILTIN_PUBLICATIONS_WRITER") == std::string::npos)
      continue;
    auto value = [&](const std::string& key) {
      const std::size_t k = sm.find(key);
      return k == std::string::npos ? std::string() : sm.substr(k + key.size(), sm.find('\n', k) - k - key.size());
    };
    const std::string durability =
        sm.find("TRANSIENT_LOCAL_DURABILITY_QOS") != std::string::npos ? "transient_local" : "volatile";
    const std::string reliability =
        sm.find("RELIABLE_RELIABILITY_QOS") != std::string::npos ? "reliable" : "best_effort";
    out[value("topic: ")] = value("typeName: ") + " " + durability + " " + reliability;
  }
  return out;
}
}  // namespace

TEST(Wire, TheRosMirrorsAnnounceRosTypeNamesAndQos) {
  // What a stock RViz2 or foxglove_bridge matches on: the ROS 2 type names and the QoS of
  // robot_state_publisher (joint_states and tf reliable and volatile, robot_description reliable
  // and transient local), as Wireshark's dissector reads them from taugait sim's DATA(w).
  ASSERT_TRUE(std::filesystem::exists("/usr/bin/tshark")) << "tshark is missing: run scripts/setup.sh";
  // A capture that holds no publication announcement at all missed the traffic (under load the
  // packet socket can drop; "Capturing on" can come before it captures): that says nothing about
  // the product, so it is taken again, up to three times. A capture with announcements is judged.
  std::map<std::string, std::string> pubs;
  for (int attempt = 1; attempt <= 3 && pubs.empty(); ++attempt) {
    const std::string capture = ::testing::TempDir() + "/taugait_mirrors.pcapng";
    std::filesystem::remove(capture);
    Process tshark({"/usr/bin/tshark", "-i", "lo", "-q", "-w", capture});
    for (int i = 0; i < 100 && tshark.err().find("Capturing on") == std::string::npos; ++i)
      std::this_thread::sleep_for(100ms);
    ASSERT_NE(tshark.err().find("Capturing on"), std::string::npos) << tshark.err();
    Process sim({taugait::test::taugait_bin(), "sim", "--clock", "realtime"});
    Process echo({taugait::test::taugait_bin(), "topic", "echo", "rt/joint_states", "-n", "3"});
    ASSERT_EQ(echo.wait(30s).value_or(-1), 0) << echo.err();
    sim.signal(SIGINT);
    sim.wait(10s);
    tshark.signal(SIGINT);
    ASSERT_TRUE(tshark.wait(10s).has_value());
    pubs = announced_publications(capture);
    if (pubs.empty()) std::cerr << "capture " << attempt << " holds no publication announcement: taken again\n";
  }
  auto of = [&](const std::string& topic) {
    auto it = pubs.find(topic);
    return it == pubs.end() ? std::string("(not announced)") : it->second;
  };
  EXPECT_EQ(of("rt/joint_states"), "sensor_msgs::msg::dds_::JointState_ volatile reliable");
  EXPECT_EQ(of("rt/tf"), "tf2_msgs::msg::dds_::TFMessage_ volatile reliable");
  EXPECT_EQ(of("rt/robot_description"), "std_msgs::msg::dds_::String_ transient_local reliable");
  EXPECT_EQ(of("rt/taugait/joint_state").rfind("taugait::msg::dds_::JointState_ ", 0), 0u)
      << of("rt/taugait/joint_state");
}
