// What discovery has seen: every remote writer and reader, by topic, with type names, QoS and
// (when the writer sent one) its type object. Built from DomainParticipantListener callbacks,
// so it includes participants of any vendor on the same domain and profile.
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fastrtps/qos/WriterQos.h>
#include <fastrtps/types/TypeIdentifier.h>
#include <fastrtps/types/TypeObject.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace taugait::dds {

struct DiscoveredWriter {
  std::string guid;
  std::string topic;
  std::string type_name;
  eprosima::fastrtps::WriterQos qos;
  std::optional<eprosima::fastrtps::types::TypeIdentifier> type_identifier;
  std::optional<eprosima::fastrtps::types::TypeObject> type_object;
};

struct TopicSummary {
  std::string name;
  std::set<std::string> type_names;
  int writers = 0;
  int readers = 0;
  bool type_object_seen = false;  // some writer sent a type object
};

class DiscoveryGraph : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // Endpoints of the participant with this GUID prefix (the tool itself) are ignored.
  void ignore_participant(const std::string& guid_prefix);

  std::vector<TopicSummary> topics() const;
  // The first writer seen on `topic`, waiting up to `timeout` for one.
  std::optional<DiscoveredWriter> wait_for_writer(const std::string& topic, std::chrono::milliseconds timeout) const;

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

 private:
  struct Reader {
    std::string topic;
    std::string type_name;
  };
  bool ignored(const std::string& guid) const;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::string ignored_prefix_;
  std::map<std::string, DiscoveredWriter> writers_;  // by GUID
  std::map<std::string, Reader> readers_;
};

}  // namespace taugait::dds
