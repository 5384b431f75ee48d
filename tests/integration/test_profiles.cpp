// Named participant profiles and per-role QoS: every profile creates a participant, a bad name
// or file fails with a message that says what is wrong.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <taugait/dds/participant.hpp>
#include <taugait/dds/profiles.hpp>

namespace tdds = taugait::dds;
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::DiscoveryProtocol_t;

namespace {

tdds::DdsOptions with_profile(const std::string& name) {
  auto o = tdds::options_from_environment();
  o.profile = name;
  return o;
}

std::string error_of(const tdds::DdsOptions& o) {
  try {
    tdds::Participant p(o);
  } catch (const tdds::DdsError& e) {
    return e.what();
  }
  return "(no error)";
}

struct EnvGuard {
  std::string name;
  EnvGuard(const char* n, const char* v) : name(n) { ::setenv(n, v, 1); }
  ~EnvGuard() { ::unsetenv(name.c_str()); }
};

}  // namespace

TEST(Profiles, LoopbackIsTheDefaultAndUsesItsOwnTransports) {
  tdds::Participant p(tdds::options_from_environment());
  const auto qos = p.native().get_qos();
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  EXPECT_EQ(qos.transport().user_transports.size(), 2u);  // UDPv4 on 127.0.0.1 + SHM
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol, DiscoveryProtocol_t::SIMPLE);
}

TEST(Profiles, LanCreatesAParticipant) {
  tdds::Participant p(with_profile("lan"));
  EXPECT_EQ(p.native().get_qos().wire_protocol().builtin.discovery_config.discoveryProtocol,
            DiscoveryProtocol_t::SIMPLE);
}

TEST(Profiles, DiscoveryServerTakesTheServerFromTheEnvironment) {
  EnvGuard env("TAUGAIT_DISCOVERY_SERVER", "127.0.0.1:11900");
  tdds::Participant client(with_profile("discovery-server"));
  const auto& dc = client.native().get_qos().wire_protocol().builtin.discovery_config;
  EXPECT_EQ(dc.discoveryProtocol, DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(dc.m_DiscoveryServers.size(), 1u);
  ASSERT_FALSE(dc.m_DiscoveryServers.front().metatrafficUnicastLocatorList.empty());
  EXPECT_EQ(dc.m_DiscoveryServers.front().metatrafficUnicastLocatorList.begin()->port, 11900u);

  auto tool = with_profile("discovery-server");
  tool.monitor = true;
  tdds::Participant monitor(tool);
  EXPECT_EQ(monitor.native().get_qos().wire_protocol().builtin.discovery_config.discoveryProtocol,
            DiscoveryProtocol_t::SUPER_CLIENT);
}

TEST(Profiles, DiscoveryServerWithoutAnAddressSaysWhatIsMissing) {
  ::unsetenv("TAUGAIT_DISCOVERY_SERVER");
  EXPECT_NE(error_of(with_profile("discovery-server")).find("needs TAUGAIT_DISCOVERY_SERVER=host:port"),
            std::string::npos);
  EnvGuard env("TAUGAIT_DISCOVERY_SERVER", "127.0.0.1:99999");
  EXPECT_NE(error_of(with_profile("discovery-server")).find("'99999' is not a port"), std::string::npos);
}

TEST(Profiles, UnknownNameListsTheKnownOnes) {
  const std::string e = error_of(with_profile("lopback"));
  EXPECT_NE(e.find("unknown DDS profile 'lopback'"), std::string::npos) << e;
  EXPECT_NE(e.find("loopback, lan, discovery-server"), std::string::npos) << e;
}

TEST(Profiles, UnreadableOrMalformedFilesAreNamed) {
  auto o = with_profile("loopback");
  o.profiles_file = "/nonexistent/profiles.xml";
  EXPECT_NE(error_of(o).find("cannot read DDS profiles file '/nonexistent/profiles.xml'"), std::string::npos);

  const std::string bad = ::testing::TempDir() + "/bad_profiles.xml";
  std::ofstream(bad) << "<dds><profiles><participant profile_name='x'></profiles>";
  o.profiles_file = bad;
  EXPECT_NE(error_of(o).find("is not well-formed XML"), std::string::npos) << error_of(o);
}

TEST(Profiles, AUserFileAddsProfiles) {
  const std::string file = ::testing::TempDir() + "/custom_profiles.xml";
  std::ofstream(file) << R"(<?xml version="1.0"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <participant profile_name="custom-shm-only"><rtps><name>custom</name>
    <userTransports><transport_id>taugait_shm</transport_id></userTransports>
    <useBuiltinTransports>false</useBuiltinTransports></rtps></participant>
</profiles></dds>)";
  auto o = with_profile("custom-shm-only");
  o.profiles_file = file;
  tdds::Participant p(o);
  EXPECT_EQ(p.native().get_qos().transport().user_transports.size(), 1u);
  const auto names = tdds::participant_profile_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "custom-shm-only"), names.end());
}

TEST(Profiles, AUserFileCannotSilentlyRedefineABuiltInProfile) {
  const std::string file = ::testing::TempDir() + "/redefining_profiles.xml";
  std::ofstream(file) << R"(<?xml version="1.0"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <participant profile_name="loopback"><rtps><name>mine</name></rtps></participant>
</profiles></dds>)";
  auto o = with_profile("loopback");
  o.profiles_file = file;
  EXPECT_NE(error_of(o).find("participant profile 'loopback' is defined already"), std::string::npos) << error_of(o);
}

TEST(Profiles, RoleQosMatchesTheDesign) {
  tdds::Participant p(tdds::options_from_environment());
  using taugait::msg::QosRole;
  const auto cmd = p.writer_qos(QosRole::command);
  EXPECT_EQ(cmd.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(cmd.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(cmd.history().depth, 1);
  EXPECT_EQ(cmd.ownership().kind, fdds::EXCLUSIVE_OWNERSHIP_QOS);
  EXPECT_EQ(cmd.deadline().period, eprosima::fastrtps::Duration_t(0, 12500000));
  const auto state = p.reader_qos(QosRole::state);
  EXPECT_EQ(state.ownership().kind, fdds::EXCLUSIVE_OWNERSHIP_QOS);
  EXPECT_EQ(state.deadline().period, eprosima::fastrtps::Duration_t(0, 12500000));
  const auto rel = p.writer_qos(QosRole::reliable);
  EXPECT_EQ(rel.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(rel.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(rel.resource_limits().max_samples, 2048);
  const auto latched = p.reader_qos(QosRole::latched);
  EXPECT_EQ(latched.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(latched.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  const auto presence = p.writer_qos(QosRole::presence);
  EXPECT_EQ(presence.liveliness().lease_duration, eprosima::fastrtps::Duration_t(2, 0));
}

TEST(Profiles, BadDomainInTheEnvironmentIsAnError) {
  const char* old = std::getenv("TAUGAIT_DOMAIN");
  const std::string saved = old ? old : "";
  ::setenv("TAUGAIT_DOMAIN", "7x", 1);
  EXPECT_THROW(tdds::options_from_environment(), tdds::DdsError);
  ::setenv("TAUGAIT_DOMAIN", "300", 1);
  EXPECT_THROW(tdds::options_from_environment(), tdds::DdsError);
  ::setenv("TAUGAIT_DOMAIN", saved.c_str(), 1);
}
