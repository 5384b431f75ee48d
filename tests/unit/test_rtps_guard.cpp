// The RtpsGuard on hand-built RTPS datagrams: which submessages are forgeries under taugait's
// governance, and how a participant's SPDP announcement is frozen once it has authenticated.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include <taugait/dds/rtps_guard.hpp>

using taugait::dds::GuardLimits;
using taugait::dds::GuardVerdict;
using taugait::dds::GuidPrefix;
using taugait::dds::RtpsGuard;
using Bytes = std::vector<std::uint8_t>;
using namespace std::chrono_literals;

namespace {

const std::uint8_t kUserWriter[4] = {0x00, 0x00, 0x12, 0x03}, kUserReader[4] = {0x00, 0x00, 0x13, 0x04},
                   kSpdpWriter[4] = {0x00, 0x01, 0x00, 0xc2}, kSpdpReader[4] = {0x00, 0x01, 0x00, 0xc7},
                   kSecureSedpWriter[4] = {0xff, 0x00, 0x03, 0xc2}, kUnknown[4] = {0, 0, 0, 0};

GuidPrefix prefix(std::uint8_t n) {
  GuidPrefix p{};
  p.fill(0x10);
  p[11] = n;
  return p;
}

void put(Bytes& b, const void* p, std::size_t n) {
  const auto* c = static_cast<const std::uint8_t*>(p);
  b.insert(b.end(), c, c + n);
}
void put16(Bytes& b, std::uint16_t v) {
  put(b, &v, 2);
}  // little-endian host, as the E flag says
void put32(Bytes& b, std::uint32_t v) {
  put(b, &v, 4);
}

Bytes header(const GuidPrefix& from) {
  Bytes b{'R', 'T', 'P', 'S', 2, 3, 0x01, 0x0f};
  put(b, from.data(), from.size());
  return b;
}

void submessage(Bytes& m, std::uint8_t id, std::uint8_t flags, const Bytes& body) {
  m.push_back(id);
  m.push_back(static_cast<std::uint8_t>(flags | 0x01));
  put16(m, static_cast<std::uint16_t>(body.size()));
  m.insert(m.end(), body.begin(), body.end());
}

Bytes data_body(const std::uint8_t* reader, const std::uint8_t* writer, std::uint32_t sn, const Bytes& after_sn) {
  Bytes b;
  put16(b, 0);   // extraFlags
  put16(b, 16);  // octetsToInlineQos
  put(b, reader, 4);
  put(b, writer, 4);
  put32(b, 0);
  put32(b, sn);
  b.insert(b.end(), after_sn.begin(), after_sn.end());
  return b;
}

Bytes ids_body(const std::uint8_t* reader, const std::uint8_t* writer) {
  Bytes b;
  put(b, reader, 4);
  put(b, writer, 4);
  for (int i = 0; i < 5; ++i) put32(b, 1);
  return b;
}

void parameter(Bytes& b, std::uint16_t pid, const Bytes& value) {
  put16(b, pid);
  put16(b, static_cast<std::uint16_t>(value.size()));
  b.insert(b.end(), value.begin(), value.end());
}

// An SPDP announcement of `who`: PL_CDR_LE with its GUID and lease.
Bytes announcement(const GuidPrefix& who, std::int32_t lease_s, std::uint32_t sn = 1) {
  Bytes payload{0x00, 0x03, 0x00, 0x00};
  Bytes guid(who.begin(), who.end());
  guid.insert(guid.end(), {0x00, 0x00, 0x01, 0xc1});
  parameter(payload, 0x0050, guid);
  Bytes lease;
  put32(lease, static_cast<std::uint32_t>(lease_s));
  put32(lease, 0);
  parameter(payload, 0x0002, lease);
  parameter(payload, 0x0001, {});
  Bytes m = header(who);
  submessage(m, 0x15, 0x04, data_body(kUnknown, kSpdpWriter, sn, payload));
  return m;
}

// An SPDP dispose of `who` sent by `from`: inline QoS with its key hash and status disposed|unregistered.
Bytes dispose(const GuidPrefix& who, const GuidPrefix& from) {
  Bytes qos;
  Bytes key(who.begin(), who.end());
  key.insert(key.end(), {0x00, 0x00, 0x01, 0xc1});
  parameter(qos, 0x0070, key);
  parameter(qos, 0x0071, {0, 0, 0, 0x03});
  parameter(qos, 0x0001, {});
  Bytes m = header(from);
  submessage(m, 0x15, 0x02, data_body(kUnknown, kSpdpWriter, 2, qos));
  return m;
}

GuardVerdict inspect(RtpsGuard& g, const Bytes& m, RtpsGuard::Clock::time_point t = {}) {
  return g.inspect(m, t);
}

}  // namespace

TEST(RtpsGuard, AClearDataOnAUserEndpointIsDroppedAndAWrappedOnePasses) {
  RtpsGuard g;
  Bytes clear = header(prefix(1));
  submessage(clear, 0x15, 0x04, data_body(kUnknown, kUserWriter, 14, {0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4}));
  EXPECT_EQ(inspect(g, clear), GuardVerdict::clear_submessage_on_protected_endpoint);
  Bytes wrapped = header(prefix(1));
  submessage(wrapped, 0x31, 0, Bytes(20, 0));  // SEC_PREFIX
  submessage(wrapped, 0x15, 0x04, data_body(kUnknown, kUserWriter, 14, {0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4}));
  submessage(wrapped, 0x32, 0, Bytes(20, 0));  // SEC_POSTFIX
  EXPECT_EQ(inspect(g, wrapped), GuardVerdict::pass);
  // After the postfix, protection ends: a clear DATA in the same message is still a forgery.
  submessage(wrapped, 0x15, 0x04, data_body(kUnknown, kUserWriter, 15, {}));
  EXPECT_EQ(inspect(g, wrapped), GuardVerdict::clear_submessage_on_protected_endpoint);
  EXPECT_EQ(g.counts().clear_submessages, 2u);
  EXPECT_EQ(g.counts().passed, 1u);
}

TEST(RtpsGuard, ClearHeartbeatsGapsAndAckNacksOnProtectedEndpointsAreDropped) {
  RtpsGuard g;
  const std::uint8_t kinds[] = {0x07, 0x08, 0x06, 0x12, 0x13};  // HEARTBEAT, GAP, ACKNACK, NACK_FRAG, HEARTBEAT_FRAG
  for (std::uint8_t id : kinds) {
    Bytes user = header(prefix(1));
    submessage(user, id, 0, ids_body(kUserReader, kUserWriter));
    EXPECT_EQ(inspect(g, user), GuardVerdict::clear_submessage_on_protected_endpoint) << int(id);
    Bytes secure_builtin = header(prefix(1));
    submessage(secure_builtin, id, 0, ids_body(kUnknown, kSecureSedpWriter));
    EXPECT_EQ(inspect(g, secure_builtin), GuardVerdict::clear_submessage_on_protected_endpoint) << int(id);
    Bytes spdp = header(prefix(1));  // the plain builtin endpoints are clear by design
    submessage(spdp, id, 0, ids_body(kSpdpReader, kSpdpWriter));
    EXPECT_EQ(inspect(g, spdp), GuardVerdict::pass) << int(id);
  }
}

TEST(RtpsGuard, WhatIsNotAnRtpsMessageIsLeftToFastDds) {
  RtpsGuard g;
  EXPECT_EQ(inspect(g, Bytes{'R', 'T', 'P'}), GuardVerdict::pass);
  EXPECT_EQ(inspect(g, Bytes(40, 0x55)), GuardVerdict::pass);
  Bytes truncated = header(prefix(1));
  submessage(truncated, 0x15, 0x04, data_body(kUnknown, kUserWriter, 1, {}));
  truncated[22] = 0xff;  // a length past the end: Fast DDS drops the message itself
  EXPECT_EQ(inspect(g, truncated), GuardVerdict::pass);
  Bytes whole = header(prefix(1));  // SRTPS_PREFIX: the whole message is protected
  submessage(whole, 0x33, 0, Bytes(20, 0));
  submessage(whole, 0x15, 0x04, data_body(kUnknown, kUserWriter, 1, {}));
  EXPECT_EQ(inspect(g, whole), GuardVerdict::pass);
}

TEST(RtpsGuard, AnAuthenticatedParticipantsAnnouncementIsFrozen) {
  RtpsGuard g;
  const GuidPrefix sim = prefix(7), attacker = prefix(99);
  ASSERT_EQ(inspect(g, announcement(sim, 20)), GuardVerdict::pass);
  EXPECT_EQ(g.pending(), 1u);
  EXPECT_EQ(inspect(g, dispose(sim, attacker)), GuardVerdict::pass) << "not yet authenticated: nothing to protect";
  EXPECT_EQ(g.pending(), 0u);
  ASSERT_EQ(inspect(g, announcement(sim, 20)), GuardVerdict::pass);
  g.authenticated(sim);
  g.named(sim, "sim");
  EXPECT_EQ(g.pending(), 0u);
  EXPECT_EQ(inspect(g, announcement(sim, 20, 5)), GuardVerdict::pass) << "its periodic re-announcement";
  EXPECT_EQ(inspect(g, dispose(sim, attacker)), GuardVerdict::spdp_dispose_of_authenticated_participant);
  EXPECT_EQ(inspect(g, dispose(sim, sim)), GuardVerdict::spdp_dispose_of_authenticated_participant);
  EXPECT_FALSE(g.has_alerts()) << "a dispose alone may be the participant's own";
  EXPECT_EQ(inspect(g, announcement(sim, 20, 6)), GuardVerdict::pass);
  ASSERT_TRUE(g.has_alerts()) << "it announced itself after the dispose: the dispose was forged";
  const auto alerts = g.take_alerts();
  ASSERT_EQ(alerts.size(), 1u);
  EXPECT_EQ(alerts[0].about, sim);
  EXPECT_NE(alerts[0].what.find("forged SPDP dispose"), std::string::npos);
  EXPECT_FALSE(g.has_alerts());
  EXPECT_EQ(inspect(g, announcement(sim, 0)), GuardVerdict::spdp_change_of_authenticated_participant)
      << "the replay with a short lease";
  EXPECT_EQ(g.who(sim), "'sim' (10101010.10101010.10101007)");
  // Gone for Fast DDS (its lease ended): forgotten, so a dispose naming it is harmless again.
  g.removed(sim);
  EXPECT_EQ(inspect(g, dispose(sim, attacker)), GuardVerdict::pass);
  const auto c = g.counts();
  EXPECT_EQ(c.spdp_disposes, 2u);
  EXPECT_EQ(c.spdp_changes, 1u);
}

TEST(RtpsGuard, AKeyOnlyDisposeCountsAsADispose) {
  RtpsGuard g;
  const GuidPrefix sim = prefix(7);
  inspect(g, announcement(sim, 20));
  g.authenticated(sim);
  Bytes m = announcement(sim, 20);
  m[21] = 0x08 | 0x01;  // K flag instead of D: a serialized key, not data
  EXPECT_EQ(inspect(g, m), GuardVerdict::spdp_dispose_of_authenticated_participant);
}

TEST(RtpsGuard, ADiscoveryServerMayRelayAnotherParticipantsAnnouncement) {
  RtpsGuard g;
  const GuidPrefix server = prefix(1), client = prefix(2);
  inspect(g, announcement(server, 20));
  g.authenticated(server);
  Bytes relayed = announcement(client, 20);
  std::memcpy(&relayed[8], server.data(), server.size());  // sent by the server, about the client
  EXPECT_EQ(inspect(g, relayed), GuardVerdict::pass);
  EXPECT_EQ(g.pending(), 1u);
}

TEST(RtpsGuard, UnauthenticatedParticipantsAreCappedForAsLongAsTheyAnnounce) {
  RtpsGuard g(GuardLimits{3, 300s, 2s});
  const RtpsGuard::Clock::time_point t0{};
  for (std::uint8_t n = 1; n <= 3; ++n) ASSERT_EQ(inspect(g, announcement(prefix(n), 10), t0), GuardVerdict::pass);
  EXPECT_EQ(inspect(g, announcement(prefix(4), 10), t0), GuardVerdict::too_many_pending_participants);
  // One that authenticates frees its place.
  g.authenticated(prefix(1));
  EXPECT_EQ(inspect(g, announcement(prefix(4), 10), t0), GuardVerdict::pass);
  EXPECT_EQ(inspect(g, announcement(prefix(5), 10), t0), GuardVerdict::too_many_pending_participants);
  // Re-announcing keeps a place; silence past lease + grace gives it up.
  EXPECT_EQ(inspect(g, announcement(prefix(2), 10), t0 + 9s), GuardVerdict::pass);
  EXPECT_EQ(inspect(g, announcement(prefix(5), 10), t0 + 11s), GuardVerdict::too_many_pending_participants);
  EXPECT_EQ(inspect(g, announcement(prefix(5), 10), t0 + 13s), GuardVerdict::pass) << "3 and 4 expired";
  EXPECT_EQ(g.pending(), 2u);
  EXPECT_EQ(inspect(g, announcement(prefix(6), 10), t0 + 22s), GuardVerdict::pass) << "2 expired too";
  EXPECT_EQ(g.pending(), 2u);
}

TEST(RtpsGuard, ALeaseOverTheLimitIsRefused) {
  RtpsGuard g(GuardLimits{64, 300s, 2s});
  EXPECT_EQ(inspect(g, announcement(prefix(1), 301)), GuardVerdict::spdp_lease_too_long);
  EXPECT_EQ(inspect(g, announcement(prefix(1), 300)), GuardVerdict::pass);
  EXPECT_EQ(g.counts().long_leases, 1u);
}
