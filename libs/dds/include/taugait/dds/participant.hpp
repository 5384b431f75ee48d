// One DDS participant of a taugait process, created from a named profile. It owns every entity
// it creates (publisher, subscriber, topics) and deletes them on destruction, so a process that
// leaves its Participant's scope leaves nothing behind on the wire or in /dev/shm.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <taugait/dds/authentication_log.hpp>
#include <taugait/dds/options.hpp>
#include <taugait/dds/rtps_guard.hpp>
#include <taugait/msg/topics.hpp>

namespace taugait::dds {

class Participant {
 public:
  // Loads the profiles, registers every taugait type object (before any endpoint exists, so type
  // information goes on the wire), and creates the participant. `listener` (optional, not owned,
  // must outlive this object) receives discovery callbacks. A secured participant runs every
  // received datagram through an RtpsGuard (forged submessages and spoofed discovery dropped) and
  // its callbacks through an AuthenticationLog (refused peers logged) before `listener`. Logs
  // once per process whether DDS Security is on. Throws DdsError.
  explicit Participant(const DdsOptions& options,
                       eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant& native() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }
  const DdsOptions& options() const { return options_; }
  bool secured() const { return options_.security_dir.has_value(); }
  // The handshake counts and the guard's, when secured (else nullptr).
  const AuthenticationLog* authentication() const { return authentication_.get(); }
  const RtpsGuard* guard() const { return guard_.get(); }

  // The topic `name` of `type`, created on first use. The type is registered under its own name.
  // Asking for an existing topic with another type name is a DdsError.
  eprosima::fastdds::dds::Topic& topic(std::string_view name, const eprosima::fastdds::dds::TypeSupport& type);

  // QoS of a role's "<role>_writer" / "<role>_reader" profile.
  eprosima::fastdds::dds::DataWriterQos writer_qos(msg::QosRole role);
  eprosima::fastdds::dds::DataReaderQos reader_qos(msg::QosRole role);

 private:
  DdsOptions options_;
  std::shared_ptr<RtpsGuard> guard_;                   // shared with the transports
  std::unique_ptr<AuthenticationLog> authentication_;  // before participant_: it outlives it
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*, std::less<>> topics_;
};

}  // namespace taugait::dds
