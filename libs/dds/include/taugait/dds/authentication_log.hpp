// What a secured participant learns from DDS Security's handshakes: who authenticated, and who
// tried and was refused (another CA, an expired or revoked identity, a forged certificate). The
// refusals are logged (one line, then at most one per 10 s with the count so far), so a node
// that is being probed, or that itself belongs to no one's CA, says so. It tells the
// participant's RtpsGuard who authenticated, what they are called and when they are gone, and
// passes every discovery callback on to the listener the participant's owner gave.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <taugait/dds/rtps_guard.hpp>

namespace taugait::dds {

class AuthenticationLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // `inner` (optional, not owned) gets every callback after this has seen it.
  explicit AuthenticationLog(eprosima::fastdds::dds::DomainParticipantListener* inner = nullptr,
                             std::shared_ptr<RtpsGuard> guard = nullptr)
      : inner_(inner), guard_(std::move(guard)) {}

  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_type_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                         const eprosima::fastrtps::rtps::SampleIdentity& request_sample_id,
                         const eprosima::fastrtps::string_255& topic,
                         const eprosima::fastrtps::types::TypeIdentifier* identifier,
                         const eprosima::fastrtps::types::TypeObject* object,
                         eprosima::fastrtps::types::DynamicType_ptr dyn_type) override;
  void on_type_dependencies_reply(eprosima::fastdds::dds::DomainParticipant* participant,
                                  const eprosima::fastrtps::rtps::SampleIdentity& request_sample_id,
                                  const eprosima::fastrtps::types::TypeIdentifierWithSizeSeq& dependencies) override;
  void on_type_information_received(eprosima::fastdds::dds::DomainParticipant* participant,
                                    const eprosima::fastrtps::string_255 topic_name,
                                    const eprosima::fastrtps::string_255 type_name,
                                    const eprosima::fastrtps::types::TypeInformation& type_information) override;

  std::size_t authorized() const { return authorized_; }
  std::size_t refused() const { return refused_; }

 private:
  eprosima::fastdds::dds::DomainParticipantListener* inner_;
  std::shared_ptr<RtpsGuard> guard_;
  std::atomic<std::size_t> authorized_{0}, refused_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_note_{};
  std::size_t noted_ = 0;
};

}  // namespace taugait::dds
