#include <taugait/dds/authentication_log.hpp>

#include <spdlog/spdlog.h>

#include <sstream>

namespace taugait::dds {

void AuthenticationLog::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                                    eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
  std::ostringstream guid;
  guid << info.guid.guidPrefix;
  if (info.status == Status::AUTHORIZED_PARTICIPANT) {
    ++authorized_;
    spdlog::debug("DDS Security: participant {} authenticated", guid.str());
    return;
  }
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

}  // namespace taugait::dds
