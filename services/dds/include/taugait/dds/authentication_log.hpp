// What a secured participant learns from DDS Security's handshakes: who authenticated, and who
// tried and was refused (another CA, an expired or revoked identity, a forged certificate). The
// refusals are logged (one line, then at most one per 10 s with the count so far), so a node
// that is being probed, or that itself belongs to no one's CA, says so.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace taugait::dds {

class AuthenticationLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  std::size_t authorized() const { return authorized_; }
  std::size_t refused() const { return refused_; }

 private:
  std::atomic<std::size_t> authorized_{0}, refused_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_note_{};
  std::size_t noted_ = 0;
};

}  // namespace taugait::dds
