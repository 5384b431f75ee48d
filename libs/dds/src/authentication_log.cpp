#include <taugait/dds/authentication_log.hpp>

#include <spdlog/spdlog.h>

#include <cstring>
#include <sstream>

namespace taugait::dds {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps;

namespace {
GuidPrefix prefix_of(const frtps::rtps::GUID_t& guid) {
  GuidPrefix p{};
  std::memcpy(p.data(), guid.guidPrefix.value, p.size());
  return p;
}
}  // namespace

void AuthenticationLog::onParticipantAuthentication(fdds::DomainParticipant* participant,
                                                    frtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = frtps::rtps::ParticipantAuthenticationInfo;
  std::ostringstream guid;
  guid << info.guid.guidPrefix;
  if (info.status == Status::AUTHORIZED_PARTICIPANT) {
    ++authorized_;
    if (guard_) guard_->authenticated(prefix_of(info.guid));
    spdlog::debug("DDS Security: participant {} authenticated", guid.str());
  } else {
    const std::size_t n = ++refused_;
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (noted_ == 0 || now - last_note_ > std::chrono::seconds(10)) {
      spdlog::warn(
          "DDS Security: participant {} failed to authenticate (another CA, an expired or invalid identity, "
          "or no permissions to join); {} refusal(s) so far",
          guid.str(), n);
      last_note_ = now;
      ++noted_;
    }
  }
  if (inner_) inner_->onParticipantAuthentication(participant, std::move(info));
}

void AuthenticationLog::on_participant_discovery(fdds::DomainParticipant* participant,
                                                 frtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = frtps::rtps::ParticipantDiscoveryInfo;
  if (guard_) {
    const GuidPrefix prefix = prefix_of(info.info.m_guid);
    if (info.status == Status::DISCOVERED_PARTICIPANT) guard_->named(prefix, info.info.m_participantName.to_string());
    if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
      spdlog::debug("DDS Security: participant {} is gone", guard_->who(prefix));
      guard_->removed(prefix);
    }
  }
  if (inner_) inner_->on_participant_discovery(participant, std::move(info));
}

void AuthenticationLog::on_subscriber_discovery(fdds::DomainParticipant* participant,
                                                frtps::rtps::ReaderDiscoveryInfo&& info) {
  if (inner_) inner_->on_subscriber_discovery(participant, std::move(info));
}

void AuthenticationLog::on_publisher_discovery(fdds::DomainParticipant* participant,
                                               frtps::rtps::WriterDiscoveryInfo&& info) {
  if (inner_) inner_->on_publisher_discovery(participant, std::move(info));
}

void AuthenticationLog::on_type_discovery(fdds::DomainParticipant* participant,
                                          const frtps::rtps::SampleIdentity& request_sample_id,
                                          const frtps::string_255& topic,
                                          const frtps::types::TypeIdentifier* identifier,
                                          const frtps::types::TypeObject* object,
                                          frtps::types::DynamicType_ptr dyn_type) {
  if (inner_) inner_->on_type_discovery(participant, request_sample_id, topic, identifier, object, dyn_type);
}

void AuthenticationLog::on_type_dependencies_reply(fdds::DomainParticipant* participant,
                                                   const frtps::rtps::SampleIdentity& request_sample_id,
                                                   const frtps::types::TypeIdentifierWithSizeSeq& dependencies) {
  if (inner_) inner_->on_type_dependencies_reply(participant, request_sample_id, dependencies);
}

void AuthenticationLog::on_type_information_received(fdds::DomainParticipant* participant,
                                                     const frtps::string_255 topic_name,
                                                     const frtps::string_255 type_name,
                                                     const frtps::types::TypeInformation& type_information) {
  if (inner_) inner_->on_type_information_received(participant, topic_name, type_name, type_information);
}

}  // namespace taugait::dds
