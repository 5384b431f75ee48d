// DDS Security, end to end with scripts/make_certs.sh's material and the signed governance and
// permissions: authentication keeps strangers out, permissions decide who may move the robot,
// joint values never cross the wire in the clear, and an expired identity is refused.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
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

// The directory for one host running every role (make_certs.sh's all-roles/).
fs::path all_roles() {
  return security_dir() / "all-roles";
}

// `taugait` with a security directory (all-roles unless `dir` is given), as `role` ("" = the
// command's default), on `profile`.
std::vector<std::string> secured(const std::string& role, std::vector<std::string> args,
                                 const std::string& profile = "loopback", const fs::path& dir = {}) {
  std::vector<std::string> a{taugait::test::taugait_bin(), "--dds-profile", profile, "--security-dir",
                             (dir.empty() ? all_roles() : dir).string()};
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

// One UDP datagram seen on lo, with where it was going.
struct Datagram {
  sockaddr_in to{};
  std::string payload;
};

// The first RTPS datagram on lo whose payload holds `marker` (little-endian double), within
// `timeout`: a raw capture, as an attacker on the path would take it.
std::optional<Datagram> capture_rtps_with(double marker, std::chrono::seconds timeout) {
  const int s = ::socket(AF_PACKET, SOCK_DGRAM, htons(ETH_P_IP));  // IP packets, link header removed
  if (s < 0) return std::nullopt;
  sockaddr_ll where{};
  where.sll_family = AF_PACKET;
  where.sll_protocol = htons(ETH_P_IP);
  where.sll_ifindex = static_cast<int>(::if_nametoindex("lo"));
  ::bind(s, reinterpret_cast<sockaddr*>(&where), sizeof where);
  char pattern[sizeof marker];
  std::memcpy(pattern, &marker, sizeof marker);
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::optional<Datagram> found;
  std::vector<unsigned char> buf(65536);
  while (!found && std::chrono::steady_clock::now() < end) {
    pollfd p{s, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(s, buf.data(), buf.size(), 0);
    if (n < 28 || (buf[0] >> 4) != 4 || buf[9] != IPPROTO_UDP) continue;
    const std::size_t ihl = (buf[0] & 0x0F) * 4u;
    if (static_cast<std::size_t>(n) < ihl + 8 + 20) continue;
    const std::string payload(reinterpret_cast<const char*>(buf.data()) + ihl + 8,
                              static_cast<std::size_t>(n) - ihl - 8);
    if (payload.rfind("RTPS", 0) != 0 || payload.find(std::string(pattern, sizeof pattern)) == std::string::npos)
      continue;
    Datagram d;
    d.to.sin_family = AF_INET;
    std::memcpy(&d.to.sin_addr, buf.data() + 16, 4);
    std::memcpy(&d.to.sin_port, buf.data() + ihl + 2, 2);
    d.payload = payload;
    found = d;
  }
  ::close(s);
  return found;
}

// The forgery: `marker` replaced by `forged`, and the DATA submessage's sequence number advanced
// by one (so the genuine next sample would be dropped as a duplicate). false if it has no DATA.
bool forge(std::string& rtps, double marker, double forged) {
  char from[sizeof marker], to[sizeof forged];
  std::memcpy(from, &marker, sizeof marker);
  std::memcpy(to, &forged, sizeof forged);
  const auto at = rtps.find(std::string(from, sizeof from));
  if (at == std::string::npos) return false;
  rtps.replace(at, sizeof to, std::string(to, sizeof to));
  for (std::size_t o = 20; o + 4 <= rtps.size();) {  // submessages after the 20-byte RTPS header
    const auto id = static_cast<unsigned char>(rtps[o]);
    const bool little = rtps[o + 1] & 1;
    const auto b2 = static_cast<unsigned char>(rtps[o + 2]), b3 = static_cast<unsigned char>(rtps[o + 3]);
    const std::size_t length = little ? (b2 | (b3 << 8)) : ((b2 << 8) | b3);
    if (id == 0x15 && little && o + 24 <= rtps.size()) {  // DATA: ... writerSN (high int32, low uint32)
      std::uint32_t low = 0;
      std::memcpy(&low, rtps.data() + o + 20, 4);
      ++low;
      std::memcpy(rtps.data() + o + 20, &low, 4);
      return true;
    }
    if (length == 0) break;
    o += 4 + length;
  }
  return false;
}

// Publishes 40 odometry samples (as sim) to a monitor's echo; injects one forged copy of a
// captured sample from a raw UDP socket; returns what the echo printed.
std::string echo_with_forgery(bool secure, bool& injected) {
  const double marker = 1234.5, forged = 4321.25;
  auto with = [&](const std::string& role, std::vector<std::string> args) {
    return secure ? secured(role, std::move(args), "loopback-udp") : plain(std::move(args), "loopback-udp");
  };
  Process echo(with("monitor", {"topic", "echo", "rt/taugait/odometry", "--json", "-n", "40", "--timeout", "30"}));
  std::this_thread::sleep_for(1s);
  Process pub(with("sim", {"topic", "pub", "rt/taugait/odometry", "{position: [1234.5, 0, 0]}", "-r", "5", "-n", "40",
                           "--wait-readers", "1"}));
  injected = false;
  if (auto d = capture_rtps_with(marker, 30s)) {
    std::string packet = d->payload;
    if (forge(packet, marker, forged)) {
      const int u = ::socket(AF_INET, SOCK_DGRAM, 0);
      injected = ::sendto(u, packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&d->to), sizeof d->to) ==
                 static_cast<ssize_t>(packet.size());
      ::close(u);
    }
  }
  pub.wait(60s);
  echo.wait(30s);
  return echo.out();
}
}  // namespace

TEST(Security, TheMaterialIsLaidOutPerHostAndTheCaKeyStaysInTheCaDirectory) {
  EXPECT_TRUE(fs::exists(security_dir() / "ca" / "ca.key.pem"));
  for (const char* f : {"ca.cert.pem", "governance.smime", "permissions.smime", "controller.cert.pem",
                        "controller.key.pem", "sim.cert.pem", "monitor.cert.pem"}) {
    EXPECT_TRUE(fs::exists(all_roles() / f)) << f;
  }
  EXPECT_FALSE(fs::exists(all_roles() / "expired.cert.pem"));  // the tests' expired identity has its own
  EXPECT_TRUE(fs::exists(security_dir() / "expired" / "expired.cert.pem"));
  for (const std::string role : {"evolution", "worker", "controller", "sim", "bridge", "monitor"}) {
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(security_dir() / role)) {
      files.insert(e.path().filename().string());
      EXPECT_EQ(fs::status(e.path()).permissions() & (fs::perms::group_all | fs::perms::others_all), fs::perms::none)
          << e.path();
    }
    EXPECT_EQ(files, (std::set<std::string>{"ca.cert.pem", "governance.smime", "permissions.smime", role + ".cert.pem",
                                            role + ".key.pem"}))
        << role;
  }
  for (const auto& e : fs::directory_iterator(security_dir() / "ca"))
    EXPECT_EQ(e.path().filename().string().find(".key.pem") == std::string::npos || e.path().filename() == "ca.key.pem",
              true)
        << "a role's private key left in the CA directory: " << e.path();
}

TEST(Security, FailsClosedAndSaysWhetherItIsSecured) {
  // A set but empty TAUGAIT_SECURITY_DIR is an error, not "no security".
  Process empty(plain({"topic", "list", "--wait", "1"}), {"TAUGAIT_SECURITY_DIR="});
  EXPECT_NE(empty.wait(30s).value_or(-1), 0);
  EXPECT_NE(empty.err().find("TAUGAIT_SECURITY_DIR is set but empty"), std::string::npos) << empty.err();
  // A directory holding the CA's key is refused.
  Process ca(secured("monitor", {"topic", "list", "--wait", "1"}, "loopback", security_dir() / "ca"));
  EXPECT_EQ(ca.wait(30s).value_or(-1), 1);
  EXPECT_NE(ca.err().find("holds the CA's private key (ca.key.pem); refusing to run with it"), std::string::npos)
      << ca.err();
  // --require-security without a directory refuses to start.
  Process required(plain({"--require-security", "topic", "list", "--wait", "1"}));
  EXPECT_EQ(required.wait(30s).value_or(-1), 1);
  EXPECT_NE(required.err().find("DDS Security is required"), std::string::npos) << required.err();
  Process required_env(plain({"topic", "list", "--wait", "1"}), {"TAUGAIT_REQUIRE_SECURITY=1"});
  EXPECT_EQ(required_env.wait(30s).value_or(-1), 1);
  // Each participant says whether it is secured.
  Process open(plain({"topic", "list", "--wait", "1"}));
  EXPECT_EQ(open.wait(30s).value_or(-1), 0) << open.err();
  EXPECT_NE(open.err().find("DDS Security off"), std::string::npos) << open.err();
  Process on(secured("monitor", {"topic", "list", "--wait", "1"}));
  EXPECT_EQ(on.wait(30s).value_or(-1), 0) << on.err();
  EXPECT_NE(on.err().find("DDS Security on: identity 'monitor'"), std::string::npos) << on.err();
}

TEST(Security, EachRoleRunsFromItsOwnDirectory) {
  Process sim(secured("", {"sim"}, "loopback", security_dir() / "sim"));
  ASSERT_TRUE(wait_for_err(sim, "taugait sim up", 30s)) << sim.err();
  EXPECT_NE(sim.err().find("DDS Security on: identity 'sim'"), std::string::npos) << sim.err();
  Process pub(secured("controller",
                      {"topic", "pub", "rt/taugait/joint_command",
                       "{source: controller, position: [0.4, 0, 0, 0, 0, 0, 0, 0, 0]}", "-r", "100", "-n", "100000"},
                      "loopback", security_dir() / "controller"));
  YAML::Node s;
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::this_thread::sleep_for(1s);
    Process echo(secured("monitor", {"topic", "echo", "rt/taugait/joint_state", "-n", "1", "--json", "--timeout", "20"},
                         "loopback", security_dir() / "monitor"));
    ASSERT_EQ(echo.wait(60s).value_or(-1), 0) << echo.err();
    s = YAML::Load(echo.out());
    if (s["position"][0].as<double>() > 0.2) break;
  }
  EXPECT_GT(s["position"][0].as<double>(), 0.2) << s;
  pub.signal(SIGTERM);
  // A host's directory holds its own role only.
  Process other(secured("controller", {"topic", "list", "--wait", "1"}, "loopback", security_dir() / "worker"));
  EXPECT_EQ(other.wait(30s).value_or(-1), 1);
  EXPECT_NE(other.err().find("controller.cert.pem' is missing"), std::string::npos) << other.err();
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

// The refused side says so and exits 1. (The other side hears nothing: Fast DDS 2.9 reports no
// authentication event for a peer whose identity fails validation before the handshake.)
TEST(Security, AnotherCasIdentityIsRefusedAndSaysSo) {
  const fs::path rogue = fs::path(::testing::TempDir()) / "taugait_rogue_ca";
  fs::remove_all(rogue);
  Process make({std::string(TAUGAIT_SOURCE_DIR) + "/scripts/make_certs.sh", rogue.string()});
  ASSERT_EQ(make.wait(60s).value_or(-1), 0) << make.err();
  Process sim(secured("", {"sim"}));
  ASSERT_TRUE(wait_for_err(sim, "taugait sim up", 30s)) << sim.err();
  Process pub(secured("controller",
                      {"topic", "pub", "rt/taugait/joint_command", "{position: [0.4, 0, 0, 0, 0, 0, 0, 0, 0]}", "-r",
                       "50", "-n", "150"},
                      "loopback", rogue / "controller"));
  EXPECT_EQ(pub.wait(60s).value_or(-1), 1) << pub.err();
  EXPECT_NE(pub.err().find("no participant accepted this identity"), std::string::npos) << pub.err();
  EXPECT_NE(pub.err().find("failed to authenticate"), std::string::npos) << pub.err();
  EXPECT_EQ(joint_state()["command_seq"].as<unsigned long long>(), 0u) << "the rogue command got through";
}

TEST(Security, AForgedSampleFromARawSocketIsRejectedAndTheGenuineOneDelivered) {
  // The witness: without security, the forged copy is taken (and the genuine sample with its
  // sequence number is dropped as a duplicate).
  bool injected = false;
  const std::string open = echo_with_forgery(false, injected);
  ASSERT_TRUE(injected) << "no RTPS DATA with the marker was captured on lo";
  EXPECT_NE(open.find("4321.25"), std::string::npos) << "the forgery did not work even without security:\n" << open;
  // Secured (the topic is signed): the forgery is dropped, every genuine sample arrives.
  const std::string signed_out = echo_with_forgery(true, injected);
  ASSERT_TRUE(injected);
  EXPECT_EQ(signed_out.find("4321.25"), std::string::npos) << "a forged sample was accepted:\n" << signed_out;
  std::size_t genuine = 0;
  for (std::size_t at = 0; (at = signed_out.find("1234.5", at)) != std::string::npos; ++at) ++genuine;
  EXPECT_EQ(genuine, 40u) << signed_out;
}

TEST(Security, AnExpiredCertificateIsRefusedWithTheReason) {
  Process list(secured("expired", {"topic", "list", "--wait", "1"}, "loopback", security_dir() / "expired"));
  EXPECT_EQ(list.wait(30s).value_or(-1), 1) << list.out();
  EXPECT_NE(list.err().find("expired.cert.pem: expired on Jan  2 00:00:00 2020 GMT"), std::string::npos) << list.err();
}

TEST(Security, CheckValidatesADirectoryAndNamesWhatIsWrong) {
  Process ok({taugait::test::taugait_bin(), "security", "check", (security_dir() / "sim").string()});
  EXPECT_EQ(ok.wait(30s).value_or(-1), 0) << ok.out() << ok.err();
  EXPECT_NE(ok.out().find("sim: CN=taugait sim,OU=sim,O=taugait,C=CL"), std::string::npos) << ok.out();
  EXPECT_NE(ok.out().find("publishes rt/taugait/joint_state rt/taugait/odometry"), std::string::npos) << ok.out();
  Process expired({taugait::test::taugait_bin(), "security", "check", (security_dir() / "expired").string()});
  EXPECT_EQ(expired.wait(30s).value_or(-1), 1);
  EXPECT_NE(expired.out().find("expired on"), std::string::npos) << expired.out();
  Process ca({taugait::test::taugait_bin(), "security", "check", (security_dir() / "ca").string()});
  EXPECT_EQ(ca.wait(30s).value_or(-1), 1);
  EXPECT_NE(ca.out().find("holds ca.key.pem"), std::string::npos) << ca.out();
  // A permissions document changed after signing: its signature no longer verifies.
  const fs::path tampered = fs::path(::testing::TempDir()) / "taugait_tampered";
  fs::remove_all(tampered);
  fs::copy(security_dir() / "monitor", tampered);
  {
    std::ifstream in(tampered / "permissions.smime");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find("<default>DENY</default>");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 23, "<default>ALLOW</default>");
    std::ofstream(tampered / "permissions.smime") << text;
  }
  Process bad({taugait::test::taugait_bin(), "security", "check", tampered.string()});
  EXPECT_EQ(bad.wait(30s).value_or(-1), 1);
  EXPECT_NE(bad.out().find("permissions.smime: its signature does not verify"), std::string::npos) << bad.out();
  // And a participant started with it is refused with that reason.
  Process list(secured("monitor", {"topic", "list", "--wait", "1"}, "loopback", tampered));
  EXPECT_EQ(list.wait(30s).value_or(-1), 1);
  EXPECT_NE(list.err().find("permissions.smime: its signature does not verify"), std::string::npos) << list.err();
}

TEST(Security, AMissingFileIsNamed) {
  Process list(secured("nobody", {"topic", "list", "--wait", "1"}));
  EXPECT_EQ(list.wait(30s).value_or(-1), 1);
  EXPECT_NE(list.err().find("nobody.cert.pem' is missing"), std::string::npos) << list.err();
}
