#include <taugait/dds/rtps_guard.hpp>

#include <cstring>
#include <utility>

#include <taugait/config/fnv1a.hpp>

namespace taugait::dds {

namespace {

// RTPS 2.3 submessage ids (9.4.5.1) and DDS Security 1.1 ones (7.3.6).
constexpr std::uint8_t kAckNack = 0x06, kHeartbeat = 0x07, kGap = 0x08, kInfoSrc = 0x0c, kNackFrag = 0x12,
                       kHeartbeatFrag = 0x13, kData = 0x15, kDataFrag = 0x16, kSecBody = 0x30, kSecPrefix = 0x31,
                       kSecPostfix = 0x32, kSrtpsPrefix = 0x33;
// Parameter ids (9.6.2.2.2, 9.6.3.9).
constexpr std::uint16_t kPidSentinel = 0x0001, kPidLease = 0x0002, kPidParticipantGuid = 0x0050, kPidKeyHash = 0x0070,
                        kPidStatusInfo = 0x0071;
constexpr std::uint8_t kSpdpWriter[4] = {0x00, 0x01, 0x00, 0xc2};

// A user entity (kind's top two bits 00), or a secure builtin one (key starting 0xff: secure
// SEDP, secure participant message and volatile message endpoints). ENTITYID_UNKNOWN is neither.
bool protected_entity(const std::uint8_t* id) {
  const bool unknown = id[0] == 0 && id[1] == 0 && id[2] == 0 && id[3] == 0;
  return !unknown && ((id[3] & 0xC0) == 0x00 || id[0] == 0xff);
}

std::uint16_t u16(const std::uint8_t* p, bool little) {
  return little ? static_cast<std::uint16_t>(p[0] | (p[1] << 8)) : static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}
std::uint32_t u32(const std::uint8_t* p, bool little) {
  return little
             ? (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24)
             : (std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[0]} << 24);
}

// What one SPDP DATA says: about whom, whether it is alive, its payload and its lease.
struct SpdpData {
  std::optional<GuidPrefix> key_hash, guid;  // PID_KEY_HASH (inline QoS), PID_PARTICIPANT_GUID (payload)
  bool alive = true;
  std::optional<std::uint64_t> payload_hash;
  std::optional<std::chrono::nanoseconds> lease;
};

// Walks a parameter list; `on(pid, value)` for each parameter. Returns the size of the list up to
// and including its sentinel, or nullopt when it is malformed.
template <class F>
std::optional<std::size_t> parameters(std::span<const std::uint8_t> list, bool little, F on) {
  std::size_t o = 0;
  while (o + 4 <= list.size()) {
    const std::uint16_t pid = u16(&list[o], little) & 0x3fff;  // without the vendor/must-understand bits
    const std::uint16_t length = u16(&list[o + 2], little);
    if (pid == kPidSentinel) return o + 4;
    if (o + 4 + length > list.size()) return std::nullopt;
    on(pid, list.subspan(o + 4, length));
    o += 4 + length;
  }
  return std::nullopt;
}

SpdpData read_spdp(std::span<const std::uint8_t> sub, std::uint8_t flags) {
  SpdpData d;
  const bool little = flags & 0x01, inline_qos = flags & 0x02, data = flags & 0x04, key = flags & 0x08;
  d.alive = data && !key;
  if (sub.size() < 24) return d;
  std::size_t o = 8 + u16(&sub[6], little);  // octetsToInlineQos counts from after itself
  auto prefix_of = [](std::span<const std::uint8_t> v) {
    GuidPrefix p{};
    std::memcpy(p.data(), v.data(), p.size());
    return p;
  };
  if (inline_qos && o <= sub.size()) {
    const auto size = parameters(sub.subspan(o), little, [&](std::uint16_t pid, std::span<const std::uint8_t> v) {
      if (pid == kPidKeyHash && v.size() >= 16) d.key_hash = prefix_of(v);
      if (pid == kPidStatusInfo && v.size() >= 4 && (v[3] & 0x03) != 0) d.alive = false;  // disposed, unregistered
    });
    if (!size) return d;
    o += *size;
  }
  if ((data || key) && o + 4 <= sub.size()) {
    const std::span<const std::uint8_t> payload = sub.subspan(o);
    d.payload_hash = config::fnv1a64_add(config::kFnv1aBasis, payload);
    const bool payload_little = payload[1] & 0x01;  // PL_CDR_LE 0x0003, PL_CDR_BE 0x0002
    parameters(payload.subspan(4), payload_little, [&](std::uint16_t pid, std::span<const std::uint8_t> v) {
      if (pid == kPidParticipantGuid && v.size() >= 16) d.guid = prefix_of(v);
      if (pid == kPidLease && v.size() >= 8) {
        const auto seconds = static_cast<std::int32_t>(u32(v.data(), payload_little));
        const std::uint32_t fraction = u32(v.data() + 4, payload_little);
        d.lease = std::chrono::seconds(seconds) +
                  std::chrono::nanoseconds((static_cast<std::uint64_t>(fraction) * 1'000'000'000ull) >> 32);
      }
    });
  }
  return d;
}

}  // namespace

std::string to_string(const GuidPrefix& prefix) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (i > 0 && i % 4 == 0) s += '.';
    s += hex[prefix[i] >> 4];
    s += hex[prefix[i] & 0x0f];
  }
  return s;
}

std::string_view describe(GuardVerdict verdict) {
  switch (verdict) {
    case GuardVerdict::pass: return "passed";
    case GuardVerdict::clear_submessage_on_protected_endpoint:
      return "a clear (unsigned, unencrypted) submessage on a protected endpoint";
    case GuardVerdict::spdp_dispose_of_authenticated_participant:
      return "an unauthenticated SPDP dispose naming an authenticated participant";
    case GuardVerdict::spdp_change_of_authenticated_participant:
      return "an SPDP announcement that changes an authenticated participant's";
    case GuardVerdict::spdp_lease_too_long: return "an SPDP announcement with a lease over the limit";
    case GuardVerdict::too_many_pending_participants:
      return "an SPDP announcement of a new participant while the unauthenticated ones are at their cap";
  }
  return "?";
}

GuardVerdict RtpsGuard::inspect(std::span<const std::uint8_t> m, Clock::time_point now) {
  auto verdict = [&](GuardVerdict v) {
    std::lock_guard lock(mutex_);
    switch (v) {
      case GuardVerdict::pass: ++counts_.passed; break;
      case GuardVerdict::clear_submessage_on_protected_endpoint: ++counts_.clear_submessages; break;
      case GuardVerdict::spdp_dispose_of_authenticated_participant: ++counts_.spdp_disposes; break;
      case GuardVerdict::spdp_change_of_authenticated_participant: ++counts_.spdp_changes; break;
      case GuardVerdict::spdp_lease_too_long: ++counts_.long_leases; break;
      case GuardVerdict::too_many_pending_participants: ++counts_.over_pending_cap; break;
    }
    return v;
  };
  if (m.size() < 20 || std::memcmp(m.data(), "RTPS", 4) != 0) return verdict(GuardVerdict::pass);
  GuidPrefix source{};
  std::memcpy(source.data(), &m[8], source.size());
  std::size_t o = 20;
  bool wrapped = false;  // between a SEC_PREFIX and its SEC_POSTFIX
  std::optional<SpdpData> spdp;
  std::optional<GuidPrefix> spdp_source;
  while (o + 4 <= m.size()) {
    const std::uint8_t id = m[o], flags = m[o + 1];
    const bool little = flags & 0x01;
    std::size_t length = u16(&m[o + 2], little);
    if (length == 0 && id != 0x01 && id != 0x09) length = m.size() - o - 4;  // the last submessage (8.3.3.2.3)
    if (o + 4 + length > m.size()) break;                                    // truncated: Fast DDS drops it
    const std::span<const std::uint8_t> sub = m.subspan(o, 4 + length);
    if (id == kSrtpsPrefix && o == 20) return verdict(GuardVerdict::pass);  // a whole protected message
    if (id == kSecPrefix) {
      wrapped = true;
    } else if (id == kSecPostfix) {
      wrapped = false;
    } else if (id == kInfoSrc && sub.size() >= 24) {
      std::memcpy(source.data(), &sub[12], source.size());
    } else if (!wrapped && id != kSecBody) {
      // reader and writer ids: at 4 and 8 in ACKNACK, HEARTBEAT, GAP, NACK_FRAG, HEARTBEAT_FRAG;
      // at 8 and 12 in DATA and DATA_FRAG (after extraFlags and octetsToInlineQos).
      std::size_t ids = 0;
      if (id == kAckNack || id == kHeartbeat || id == kGap || id == kNackFrag || id == kHeartbeatFrag) ids = 4;
      if (id == kData || id == kDataFrag) ids = 8;
      if (ids != 0 && sub.size() >= ids + 8) {
        if (protected_entity(&sub[ids]) || protected_entity(&sub[ids + 4]))
          return verdict(GuardVerdict::clear_submessage_on_protected_endpoint);
        if (id == kData && std::memcmp(&sub[ids + 4], kSpdpWriter, 4) == 0 && !spdp) {
          spdp = read_spdp(sub, flags);
          spdp_source = source;
        }
      }
    }
    o += 4 + length;
  }
  if (!spdp) return verdict(GuardVerdict::pass);
  // About whom: the participant it names (a discovery server relays others' announcements), else
  // its sender. Fast DDS takes the name from the key hash for a dispose and from the payload for
  // an announcement, so when the two differ the authenticated one decides.
  GuidPrefix subject = spdp->guid.value_or(spdp->key_hash.value_or(*spdp_source));
  if (spdp->key_hash && spdp->guid && *spdp->key_hash != *spdp->guid) {
    std::lock_guard lock(mutex_);
    auto it = peers_.find(*spdp->key_hash);
    if (it != peers_.end() && it->second.authenticated) subject = *spdp->key_hash;
  }
  return verdict(inspect_spdp(subject, spdp->alive, spdp->payload_hash, spdp->lease, now));
}

GuardVerdict RtpsGuard::inspect_spdp(const GuidPrefix& subject, bool alive, std::optional<std::uint64_t> payload_hash,
                                     std::optional<std::chrono::nanoseconds> lease, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  auto it = peers_.find(subject);
  if (it != peers_.end() && it->second.authenticated) {
    Peer& peer = it->second;
    if (!alive) {
      peer.dispose_dropped = true;
      return GuardVerdict::spdp_dispose_of_authenticated_participant;
    }
    if (payload_hash != peer.announcement) return GuardVerdict::spdp_change_of_authenticated_participant;
    if (peer.dispose_dropped) {  // it is still there: the dispose was not its own
      peer.dispose_dropped = false;
      alerts_.push_back({subject, "a forged SPDP dispose named it; it was dropped, and the participant is still here"});
      has_alerts_ = true;
    }
    return GuardVerdict::pass;
  }
  if (!alive) {  // a pending participant leaving: nothing to protect
    if (it != peers_.end()) {
      peers_.erase(it);
      --pending_;
    }
    return GuardVerdict::pass;
  }
  const auto lease_ns = lease.value_or(std::chrono::seconds(20));  // Fast DDS's default when absent
  if (lease_ns > limits_.max_lease) return GuardVerdict::spdp_lease_too_long;
  if (it == peers_.end()) {
    expire_pending(now);
    if (pending_ >= limits_.max_pending) return GuardVerdict::too_many_pending_participants;
    it = peers_.emplace(subject, Peer{}).first;
    ++pending_;
  }
  it->second.announcement = payload_hash.value_or(0);
  it->second.expires = now + std::chrono::duration_cast<Clock::duration>(lease_ns) + limits_.pending_grace;
  return GuardVerdict::pass;
}

void RtpsGuard::expire_pending(Clock::time_point now) {
  for (auto it = peers_.begin(); it != peers_.end();) {
    if (!it->second.authenticated && it->second.expires < now) {
      it = peers_.erase(it);
      --pending_;
    } else {
      ++it;
    }
  }
}

void RtpsGuard::authenticated(const GuidPrefix& prefix) {
  std::lock_guard lock(mutex_);
  auto [it, inserted] = peers_.try_emplace(prefix);
  if (!inserted && !it->second.authenticated) --pending_;
  it->second.authenticated = true;
}

void RtpsGuard::named(const GuidPrefix& prefix, std::string name) {
  std::lock_guard lock(mutex_);
  if (auto it = peers_.find(prefix); it != peers_.end()) it->second.name = std::move(name);
}

void RtpsGuard::removed(const GuidPrefix& prefix) {
  std::lock_guard lock(mutex_);
  auto it = peers_.find(prefix);
  if (it == peers_.end()) return;
  if (!it->second.authenticated) --pending_;
  peers_.erase(it);
}

std::vector<GuardAlert> RtpsGuard::take_alerts() {
  std::lock_guard lock(mutex_);
  has_alerts_ = false;
  return std::exchange(alerts_, {});
}

GuardCounts RtpsGuard::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

std::size_t RtpsGuard::pending() const {
  std::lock_guard lock(mutex_);
  return pending_;
}

std::string RtpsGuard::who(const GuidPrefix& prefix) const {
  std::lock_guard lock(mutex_);
  auto it = peers_.find(prefix);
  if (it != peers_.end() && !it->second.name.empty()) return "'" + it->second.name + "' (" + to_string(prefix) + ")";
  return to_string(prefix);
}

}  // namespace taugait::dds
