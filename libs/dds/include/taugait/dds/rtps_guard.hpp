// The receive-side filter every secured participant runs before Fast DDS parses a datagram. It
// closes three holes that Debian's Fast DDS 2.9.1 leaves open against anyone who can send a UDP
// packet (docs/security.md, "What holds on Fast DDS 2.9.1"):
//  - clear submessages on protected endpoints: 2.9.1 accepts a DATA, HEARTBEAT, GAP or ACKNACK of
//    a signed or encrypted endpoint even when it arrives without its SEC_PREFIX/SEC_POSTFIX
//    wrapper (fixed upstream in 2.10.3), so a captured sample with its wrapper stripped could be
//    altered, replayed, or given a sequence number that silences the writer. Every user endpoint
//    and every secure builtin endpoint is protected under taugait's governance, so such a
//    submessage is always a forgery: the datagram is dropped;
//  - spoofed discovery: SPDP is unauthenticated by design, and 2.9.1 lets one SPDP dispose (or an
//    announcement with a 1 ms lease) naming an authenticated participant remove it for good
//    (fixed upstream in 2.13). Once a participant has authenticated, its SPDP announcement is
//    frozen: a dispose, or any announcement whose content differs, naming it is dropped. A genuine
//    dispose cannot be told from a forged one when it arrives, but a forged one is followed by the
//    participant's next announcement: that raises an alert naming it. The cost: a peer that
//    leaves cleanly is forgotten when its lease ends, not at once;
//  - discovery floods: at most `max_pending` participants that have not (yet) authenticated are
//    let through to Fast DDS at any time, each for as long as it keeps announcing, and an
//    announced lease over `max_lease` is refused, so memory and pending handshakes stay bounded.
// The core is a pure function of the bytes and a clock; guarded_transport wires it into Fast DDS.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace taugait::dds {

using GuidPrefix = std::array<std::uint8_t, 12>;
std::string to_string(const GuidPrefix& prefix);  // 24 hex digits, as Fast DDS prints it

enum class GuardVerdict {
  pass,
  clear_submessage_on_protected_endpoint,
  spdp_dispose_of_authenticated_participant,
  spdp_change_of_authenticated_participant,
  spdp_lease_too_long,
  too_many_pending_participants,
};
std::string_view describe(GuardVerdict verdict);

struct GuardLimits {
  std::size_t max_pending = 64;           // unauthenticated participants let through
  std::chrono::seconds max_lease{300};    // longest SPDP lease accepted
  std::chrono::seconds pending_grace{2};  // kept past its lease since its last announcement
};

// Something the guard found that a person should hear of, with whom it concerns.
struct GuardAlert {
  GuidPrefix about{};
  std::string what;
};

struct GuardCounts {
  std::size_t passed = 0;
  std::size_t clear_submessages = 0;  // datagrams dropped for a clear submessage on a protected endpoint
  std::size_t spdp_disposes = 0, spdp_changes = 0, long_leases = 0, over_pending_cap = 0;
};

class RtpsGuard {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RtpsGuard(GuardLimits limits = {}) : limits_(limits) {}

  // What to do with one received datagram (an RTPS message). Anything that is not an RTPS
  // message passes: Fast DDS drops it itself.
  GuardVerdict inspect(std::span<const std::uint8_t> datagram, Clock::time_point now);

  // Discovery events, from the participant's listener. A participant that authenticated has its
  // latest SPDP announcement frozen; one that Fast DDS removed (lease expired) is forgotten.
  void authenticated(const GuidPrefix& prefix);
  void named(const GuidPrefix& prefix, std::string name);
  void removed(const GuidPrefix& prefix);

  GuardCounts counts() const;
  std::size_t pending() const;
  // Alerts raised since the last call (cheap to ask when there are none).
  bool has_alerts() const { return has_alerts_.load(std::memory_order_relaxed); }
  std::vector<GuardAlert> take_alerts();
  // The name a participant announced, or its prefix when it gave none.
  std::string who(const GuidPrefix& prefix) const;

 private:
  struct Peer {
    std::uint64_t announcement = 0;  // hash of its latest (pending) or frozen (authenticated) SPDP payload
    bool authenticated = false;
    bool dispose_dropped = false;  // since its last announcement
    Clock::time_point expires{};   // pending only: last announcement + its lease + grace
    std::string name;
  };
  GuardVerdict inspect_spdp(const GuidPrefix& subject, bool alive, std::optional<std::uint64_t> payload_hash,
                            std::optional<std::chrono::nanoseconds> lease, Clock::time_point now);
  void expire_pending(Clock::time_point now);

  GuardLimits limits_;
  mutable std::mutex mutex_;
  std::map<GuidPrefix, Peer> peers_;
  std::size_t pending_ = 0;
  GuardCounts counts_;
  std::vector<GuardAlert> alerts_;
  std::atomic<bool> has_alerts_{false};
};

}  // namespace taugait::dds
