// DDS Security, end to end with scripts/make_certs.sh's material and the signed governance and
// permissions: authentication keeps strangers out, permissions decide who may move the robot,
// joint values never cross the wire in the clear, and an expired identity is refused.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "process.hpp"

using taugait::test::Process;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const fs::path& security_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(::testing::TempDir()) / "taugait_security";
    fs::remove_all(d);
    Process make({std::string(TAUGAIT_SOURCE_DIR) + "/scripts/make_certs.sh", d.string()});
    EXPECT_EQ(make.wait(60s).value_or(-1), 0) << make.err();
    return d;
  }();
  return dir;
}

// `taugait` with the security directory, as `role` ("" = the command's default), on `profile`.
std::vector<std::string> secured(const std::string& role, std::vector<std::string> args,
                                 const std::string& profile = "loopback") {
  std::vector<std::string> a{taugait::test::taugait_bin(), "--dds-profile", profile, "--security-dir",
                             security_dir().string()};
  if (!role.empty()) a.insert(a.end(), {"--security-role", role});
  a.insert(a.end(), args.begin(), args.end());
  return a;
}

std::vector<std::string> plain(std::vector<std::string> args, const std::string& profile = "loopback") {
  std::vector<std::string> a{taugait::test::taugait_bin(), "--dds-profile", profile};
  a.insert(a.end(), args.begin(), args.end());
  return a;
}

bool wait_for_err(Process& p, const std::string& needle, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (p.err().find(needle) == std::string::npos) {
    if (std::chrono::steady_clock::now() > end) return false;
    p.wait(20ms);
  }
  return true;
}

// One joint_state sample, read by a permitted monitor.
YAML::Node joint_state(const std::string& profile = "loopback") {
  Process echo(
      secured("monitor", {"topic", "echo", "rt/taugait/joint_state", "-n", "1", "--json", "--timeout", "20"}, profile));
  EXPECT_EQ(echo.wait(60s).value_or(-1), 0) << echo.err();
  return YAML::Load(echo.out());
}

// Does the capture hold the 8 bytes of `value` (little-endian double, as CDR sends it)?
bool capture_holds(const fs::path& capture, double value) {
  std::ifstream in(capture, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  char pattern[sizeof value];
  std::memcpy(pattern, &value, sizeof value);
  return bytes.find(std::string(pattern, sizeof pattern)) != std::string::npos;
}

}  // namespace

TEST(Security, MaterialIsMadeAndSigned) {
  for (const char* f : {"ca.cert.pem", "governance.smime", "permissions.smime", "controller.cert.pem",
                        "controller.key.pem", "sim.cert.pem", "monitor.cert.pem", "expired.cert.pem"}) {
    EXPECT_TRUE(fs::exists(security_dir() / f)) << f;
  }
}

TEST(Security, AParticipantWithoutACertificateDiscoversAndReceivesNothing) {
  Process sim(secured("", {"sim"}));
  ASSERT_TRUE(wait_for_err(sim, "taugait sim up", 30s)) << sim.err();
  EXPECT_TRUE(joint_state()["position"].IsSequence());  // a permitted reader gets states
  Process echo(plain({"topic", "echo", "rt/taugait/joint_state", "-n", "1", "--timeout", "4"}));
  EXPECT_EQ(echo.wait(30s).value_or(-1), 1);
  EXPECT_NE(echo.err().find("no writer appeared"), std::string::npos) << echo.err();
  EXPECT_TRUE(echo.out().empty()) << echo.out();
  Process list(plain({"topic", "list", "--wait", "3"}));
  ASSERT_EQ(list.wait(30s).value_or(-1), 0) << list.err();
  EXPECT_EQ(list.out().find("rt/taugait/joint_state"), std::string::npos) << list.out();
}

TEST(Security, OnlyTheControllerMayMoveTheSimulator) {
  Process sim(secured("", {"sim"}));
  ASSERT_TRUE(wait_for_err(sim, "taugait sim up", 30s)) << sim.err();
  const std::string command = "{source: intruder, position: [0.4, 0, 0, 0, 0, 0, 0, 0, 0]}";
  {
    // A valid identity (monitor) whose grant does not include publishing joint commands.
    Process pub(secured("monitor", {"topic", "pub", "rt/taugait/joint_command", command, "-r", "100", "-n", "200"}));
    pub.wait(30s);
    std::cout << "monitor publishing joint_command: exit " << pub.wait(1s).value_or(-1) << "; "
              << pub.err().substr(0, 300) << "\n";
    EXPECT_NE(pub.err().find("rt/taugait/joint_command topic not found in allow rule"), std::string::npos) << pub.err();
    const YAML::Node s = joint_state();
    EXPECT_EQ(s["command_seq"].as<unsigned long long>(), 0u) << "a command got through";
    EXPECT_LT(std::abs(s["position"][0].as<double>()), 0.05);
  }
  // The controller's identity may: the same command moves the joint (within 20 s even on a
  // loaded machine, where secure discovery and the real-time simulator may be slow).
  Process pub(secured("controller",
                      {"topic", "pub", "rt/taugait/joint_command",
                       "{source: controller, position: [0.4, 0, 0, 0, 0, 0, 0, 0, 0]}", "-r", "100", "-n", "100000"}));
  YAML::Node s;
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::this_thread::sleep_for(1s);
    s = joint_state();
    if (s["position"][0].as<double>() > 0.2) break;
  }
  EXPECT_GT(s["command_seq"].as<unsigned long long>(), 0u);
  EXPECT_GT(s["position"][0].as<double>(), 0.2) << s;
  pub.signal(SIGTERM);
}

TEST(Security, NoJointValueCrossesTheWireInTheClear) {
  ASSERT_TRUE(fs::exists("/usr/bin/tshark")) << "tshark is missing: run scripts/setup.sh";
  const double marker = 0.123456789012345;  // a commanded position no one else sends
  auto capture_run = [&](bool secure) {
    const fs::path capture = fs::path(::testing::TempDir()) / (secure ? "secure.pcapng" : "plain.pcapng");
    fs::remove(capture);
    Process tshark({"/usr/bin/tshark", "-i", "lo", "-q", "-w", capture.string()});
    EXPECT_TRUE(wait_for_err(tshark, "Capturing on", 10s)) << tshark.err();
    const std::vector<std::string> sim_args{"sim"};
    const std::vector<std::string> pub_args{"topic",
                                            "pub",
                                            "rt/taugait/joint_command",
                                            "{source: marker, position: [0.123456789012345, 0, 0, 0, 0, 0, 0, 0, 0]}",
                                            "-r",
                                            "100",
                                            "-n",
                                            "500"};
    Process sim(secure ? secured("", sim_args, "loopback-udp") : plain(sim_args, "loopback-udp"));
    EXPECT_TRUE(wait_for_err(sim, "taugait sim up", 30s)) << sim.err();
    Process pub(secure ? secured("controller", pub_args, "loopback-udp") : plain(pub_args, "loopback-udp"));
    EXPECT_EQ(pub.wait(30s).value_or(-1), 0) << pub.err();
    // The commands did reach the simulator (so an absent marker means encrypted, not unsent).
    if (secure) {
      EXPECT_GT(joint_state("loopback-udp")["command_seq"].as<unsigned long long>(), 0u);
    }
    sim.signal(SIGTERM);
    sim.wait(10s);
    tshark.signal(SIGINT);
    tshark.wait(10s);
    return capture;
  };
  // The witness works: without security the value is on the wire.
  EXPECT_TRUE(capture_holds(capture_run(false), marker));
  EXPECT_FALSE(capture_holds(capture_run(true), marker)) << "a joint value travelled in plaintext";
}

TEST(Security, AnExpiredCertificateIsRefused) {
  Process list(secured("expired", {"topic", "list", "--wait", "1"}));
  EXPECT_EQ(list.wait(30s).value_or(-1), 1) << list.out();
  EXPECT_NE(list.err().find("participant"), std::string::npos) << list.err();
}

TEST(Security, AMissingFileIsNamed) {
  Process list(secured("nobody", {"topic", "list", "--wait", "1"}));
  EXPECT_EQ(list.wait(30s).value_or(-1), 1);
  EXPECT_NE(list.err().find("nobody.cert.pem' is missing"), std::string::npos) << list.err();
}
