#include "guarded_transport.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <chrono>
#include <cstring>
#include <mutex>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

namespace taugait::dds {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::octet;

namespace {

// One line per kind of drop, then at most one per 10 s per kind with the count so far: a node
// under attack says so without flooding its log.
class DropLog {
 public:
  void note(GuardVerdict verdict, std::span<const octet> datagram, const RtpsGuard& guard) {
    const auto kind = static_cast<std::size_t>(verdict);
    std::lock_guard lock(mutex_);
    ++dropped_[kind];
    const auto now = std::chrono::steady_clock::now();
    if (noted_[kind] && now - last_[kind] < std::chrono::seconds(10)) return;
    GuidPrefix from{};
    if (datagram.size() >= 20) std::memcpy(from.data(), &datagram[8], from.size());
    // A peer leaving cleanly sends such a dispose too: only the alert that follows a forged one warns.
    const auto level =
        verdict == GuardVerdict::spdp_dispose_of_authenticated_participant ? spdlog::level::debug : spdlog::level::warn;
    spdlog::log(level, "DDS Security: dropped {} from {} ({} such datagram(s) so far; docs/security.md)",
                describe(verdict), guard.who(from), dropped_[kind]);
    last_[kind] = now;
    noted_[kind] = true;
  }

 private:
  static constexpr std::size_t kKinds = 6;
  std::mutex mutex_;
  std::array<std::size_t, kKinds> dropped_{};
  std::array<bool, kKinds> noted_{};
  std::array<std::chrono::steady_clock::time_point, kKinds> last_{};
};

struct GuardedDescriptor : rtps::ChainingTransportDescriptor {
  GuardedDescriptor(std::shared_ptr<rtps::TransportDescriptorInterface> low, std::shared_ptr<RtpsGuard> g)
      : ChainingTransportDescriptor(std::move(low)), guard(std::move(g)), log(std::make_shared<DropLog>()) {}
  rtps::TransportInterface* create_transport() const override;
  std::shared_ptr<RtpsGuard> guard;
  std::shared_ptr<DropLog> log;
};

class GuardedTransport : public rtps::ChainingTransport {
 public:
  explicit GuardedTransport(const GuardedDescriptor& d) : ChainingTransport(d), descriptor_(d) {}
  rtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool send(eprosima::fastrtps::rtps::SenderResource* low, const octet* buffer, std::uint32_t size,
            eprosima::fastrtps::rtps::LocatorsIterator* begin, eprosima::fastrtps::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    return low->send(buffer, size, begin, end, timeout);
  }

  void receive(rtps::TransportReceiverInterface* next, const octet* buffer, std::uint32_t size, const Locator_t& local,
               const Locator_t& remote) override {
    const std::span<const octet> datagram(buffer, size);
    const GuardVerdict v = descriptor_.guard->inspect(datagram, std::chrono::steady_clock::now());
    if (v == GuardVerdict::pass) {
      next->OnDataReceived(buffer, size, local, remote);
    } else {
      descriptor_.log->note(v, datagram, *descriptor_.guard);
    }
    if (descriptor_.guard->has_alerts()) {
      for (const auto& alert : descriptor_.guard->take_alerts())
        spdlog::warn("DDS Security: participant {}: {} (docs/security.md)", descriptor_.guard->who(alert.about),
                     alert.what);
    }
  }

 private:
  GuardedDescriptor descriptor_;
};

rtps::TransportInterface* GuardedDescriptor::create_transport() const {
  return new GuardedTransport(*this);
}

}  // namespace

void guard_transports(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::shared_ptr<RtpsGuard>& guard) {
  auto& transport = qos.transport();
  if (transport.use_builtin_transports) {
    transport.user_transports.push_back(std::make_shared<rtps::UDPv4TransportDescriptor>());
    transport.user_transports.push_back(std::make_shared<rtps::SharedMemTransportDescriptor>());
    transport.use_builtin_transports = false;
  }
  for (auto& t : transport.user_transports) t = std::make_shared<GuardedDescriptor>(t, guard);
}

}  // namespace taugait::dds
