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
#include <set>
#include <thread>

#include "process.hpp"
#include "secured_cli.hpp"

using taugait::test::all_roles;
using taugait::test::plain;
using taugait::test::Process;
using taugait::test::secured;
using taugait::test::security_dir;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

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
                                            "500",
                                            "--wait-readers",
                                            "1"};
    Process sim(secure ? secured("", sim_args, "loopback-udp") : plain(sim_args, "loopback-udp"));
    EXPECT_TRUE(wait_for_err(sim, "taugait sim up", 30s)) << sim.err();
    // The writer waits for the simulator's reader: with none matched yet, nothing goes on the wire
    // and the plaintext witness would find no marker (seen once under full load).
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

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// A copy of the monitor's directory whose `file` (governance.smime or permissions.smime) is
// `xml` signed by the test CA: a CA operator's mistake, not a forgery.
fs::path monitor_dir_with(const std::string& name, const std::string& file, const std::string& xml) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::copy(security_dir() / "monitor", dir);
  const fs::path source = dir / "source.xml";
  std::ofstream(source) << xml;
  const fs::path ca = security_dir() / "ca";
  Process sign({"/usr/bin/openssl", "smime", "-sign", "-in", source.string(), "-text", "-out", (dir / file).string(),
                "-signer", (ca / "ca.cert.pem").string(), "-inkey", (ca / "ca.key.pem").string()});
  EXPECT_EQ(sign.wait(30s).value_or(-1), 0) << sign.err();
  fs::remove(source);
  return dir;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

// `security check DIR` on the test domain (24), and a monitor started with DIR: both name `problem`.
void expect_refused(const fs::path& dir, const std::string& problem) {
  Process check({taugait::test::taugait_bin(), "security", "check", dir.string()});
  EXPECT_EQ(check.wait(30s).value_or(-1), 1) << check.out();
  EXPECT_NE(check.out().find(problem), std::string::npos) << check.out();
  Process list(secured("monitor", {"topic", "list", "--wait", "1"}, "loopback", dir));
  EXPECT_EQ(list.wait(30s).value_or(-1), 1) << list.err();
  EXPECT_NE(list.err().find(problem), std::string::npos) << list.err();
}

}  // namespace

TEST(Security, TheDomainTheGrantsValidityTheCaKeyAndKeyModesAreChecked) {
  const std::string governance = read_text(std::string(TAUGAIT_SOURCE_DIR) + "/configs/dds/security/governance.xml");
  const std::string permissions = read_text(security_dir() / "ca" / "permissions.xml");
  const std::string all_domains = "<id_range><min>0</min><max>232</max></id_range>";
  // Governance and grants re-issued for domain 5 only, run on domain 24: refused with the domain named.
  expect_refused(
      monitor_dir_with("taugait_gov_domain5", "governance.smime", replaced(governance, all_domains, "<id>5</id>")),
      "governance.smime: no domain_rule covers domain 24 (it covers 5)");
  expect_refused(monitor_dir_with("taugait_perm_domain5", "permissions.smime",
                                  replaced(permissions, all_domains, "<id_range><min>3</min><max>5</max></id_range>")),
                 "permissions.smime: grant 'taugait_monitor' allows nothing on domain 24 (its allow rules cover 3..5)");
  // Grants that expired, or are not valid yet.
  expect_refused(monitor_dir_with("taugait_perm_expired", "permissions.smime",
                                  replaced(permissions, "2036-01-01T00:00:00", "2021-01-01T00:00:00")),
                 "permissions.smime: grant 'taugait_monitor' expired on 2021-01-01T00:00:00");
  expect_refused(monitor_dir_with("taugait_perm_future", "permissions.smime",
                                  replaced(permissions, "2020-01-01T00:00:00", "2099-01-01T00:00:00")),
                 "permissions.smime: grant 'taugait_monitor' is not valid before 2099-01-01T00:00:00");
  // A governance the guard cannot enforce, and one Fast DDS 2.9.1 breaks.
  expect_refused(monitor_dir_with("taugait_gov_clear", "governance.smime",
                                  replaced(governance, "<metadata_protection_kind>SIGN_WITH_ORIGIN_AUTHENTICATION",
                                           "<metadata_protection_kind>NONE")),
                 "governance.smime: topic rule '*' has metadata_protection_kind NONE");
  expect_refused(
      monitor_dir_with("taugait_gov_datasign", "governance.smime",
                       replaced(governance, "<data_protection_kind>NONE", "<data_protection_kind>SIGN")),
      "governance.smime: topic rule '*' has data_protection_kind SIGN, which Fast DDS 2.9.1 delivers no sample of");
  // The CA's key under another name.
  const fs::path renamed = fs::path(::testing::TempDir()) / "taugait_ca_key_renamed";
  fs::remove_all(renamed);
  fs::copy(security_dir() / "monitor", renamed);
  fs::copy_file(security_dir() / "ca" / "ca.key.pem", renamed / "backup.pem");
  {
    Process check({taugait::test::taugait_bin(), "security", "check", renamed.string()});
    EXPECT_EQ(check.wait(30s).value_or(-1), 1);
    EXPECT_NE(check.out().find("holds backup.pem, the CA's private key"), std::string::npos) << check.out();
    Process list(secured("monitor", {"topic", "list", "--wait", "1"}, "loopback", renamed));
    EXPECT_EQ(list.wait(30s).value_or(-1), 1);
    EXPECT_NE(list.err().find("backup.pem' is the CA's private key"), std::string::npos) << list.err();
  }
  // A role key others can read.
  const fs::path readable = fs::path(::testing::TempDir()) / "taugait_key_readable";
  fs::remove_all(readable);
  fs::copy(security_dir() / "monitor", readable);
  fs::permissions(readable / "monitor.key.pem",
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  expect_refused(readable, "monitor.key.pem: readable or writable by others (mode 0644)");
  // The shipped material passes, on the test domain.
  Process ok({taugait::test::taugait_bin(), "security", "check", (security_dir() / "monitor").string()});
  EXPECT_EQ(ok.wait(30s).value_or(-1), 0) << ok.out();
  EXPECT_NE(ok.out().find("(for domain 24)"), std::string::npos) << ok.out();
}

// `evolve` on one host with per-process identities: the service runs as evolution, each worker
// as worker, the progress reader as monitor, each from its own directory of evolve-host/.
TEST(Security, EvolveRunsWithOneIdentityPerProcess) {
  const fs::path host = security_dir() / "evolve-host";
  std::set<std::string> roles;
  for (const auto& e : fs::directory_iterator(host)) roles.insert(e.path().filename().string());
  EXPECT_EQ(roles, (std::set<std::string>{"evolution", "monitor", "worker"}));
  Process check({taugait::test::taugait_bin(), "security", "check", host.string()});
  EXPECT_EQ(check.wait(30s).value_or(-1), 0) << check.out();
  const fs::path out = fs::path(::testing::TempDir()) / "taugait_secured_evolve";
  fs::remove_all(out);
  Process evolve(secured("",
                         {"evolve", "--generations", "1", "--population", "8", "--workers", "1", "--out", out.string()},
                         "loopback", host));
  ASSERT_EQ(evolve.wait(120s).value_or(-1), 0) << evolve.err();
  EXPECT_NE(evolve.out().find("champion: fitness"), std::string::npos) << evolve.out();
  const std::string log = [&] {
    std::ifstream in(out / "processes.log");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  for (const std::string role : {"evolution", "worker"})
    EXPECT_NE(log.find("identity '" + role + "' (" + (host / role / (role + ".cert.pem")).string()), std::string::npos)
        << role << "\n"
        << log;
  EXPECT_NE(evolve.err().find("identity 'monitor' (" + (host / "monitor" / "monitor.cert.pem").string()),
            std::string::npos)
      << evolve.err();
  // The CA's directory beside the role directories: refused.
  Process whole(secured("", {"topic", "list", "--wait", "1"}, "loopback", security_dir()));
  EXPECT_EQ(whole.wait(30s).value_or(-1), 1);
  EXPECT_NE(whole.err().find("holds the CA's directory"), std::string::npos) << whole.err();
}
