// Typed writers and readers over a Participant, with QoS from the topic's role profile and
// every QoS event logged and counted. Listener callbacks only log and count: they never block a
// Fast DDS thread. Data is taken by the owner's thread (see TakeLoop).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>

#include <taugait/dds/participant.hpp>
#include <taugait/msg/type_support.hpp>

namespace taugait::dds {

struct EndpointCounters {
  std::atomic<std::uint64_t> deadline_missed{0};
  std::atomic<std::uint64_t> incompatible_qos{0};
  std::atomic<std::int32_t> matched{0};  // current number of matched remote endpoints
  std::atomic<std::uint64_t> samples_lost{0};
  std::atomic<std::uint64_t> samples_rejected{0};
  std::atomic<std::uint64_t> liveliness_changes{0};
};

struct WriterOptions {
  std::optional<msg::QosRole> role;                // default: the topic's role in msg::known_topics()
  std::optional<std::int32_t> ownership_strength;  // exclusive-ownership topics only
  std::function<void(eprosima::fastdds::dds::DataWriterQos&)> adjust;  // last word on the QoS
};

// A reader on a content-filtered view of its topic: `class_name` names a filter factory that the
// participant has registered (register_content_filter_factory). A writer whose participant has the
// same factory filters for the reader before sending, so a sample the filter refuses never leaves
// the writer's host (Fast DDS 2.9: for readers without data sharing or multicast, and at most
// WriterResourceLimits' reader_filters_allocation of them per writer).
struct ContentFilter {
  std::string class_name;
  std::string expression;
  std::vector<std::string> parameters;
};

struct ReaderOptions {
  std::optional<msg::QosRole> role;
  std::function<void(eprosima::fastdds::dds::DataReaderQos&)> adjust;
  // Called on a Fast DDS thread when the requested deadline is missed; must not block.
  std::function<void()> on_deadline_missed;
  std::optional<ContentFilter> content_filter;  // a filtered view of the topic (above)
};

// Untyped writer: owns one DataWriter.
class WriterEndpoint : private eprosima::fastdds::dds::DataWriterListener {
 public:
  WriterEndpoint(Participant& participant, std::string_view topic, const eprosima::fastdds::dds::TypeSupport& type,
                 const WriterOptions& options);
  ~WriterEndpoint() override;
  WriterEndpoint(const WriterEndpoint&) = delete;
  WriterEndpoint& operator=(const WriterEndpoint&) = delete;

  eprosima::fastdds::dds::DataWriter& native() { return *writer_; }
  const EndpointCounters& counters() const { return counters_; }
  const std::string& topic_name() const { return topic_name_; }
  // Blocks up to `timeout` until at least `count` readers are matched.
  [[nodiscard]] bool wait_for_readers(int count, std::chrono::milliseconds timeout) const;
  // Whether a reader of the participant that owns `remote_endpoint` (any endpoint of it, e.g. the
  // publication handle of a sample it sent) is matched now. Discovery is not symmetric: hearing
  // from a participant does not mean our writer reaches its reader, and a volatile sample
  // written before that match never reaches it.
  bool reaches_participant_of(const eprosima::fastdds::dds::InstanceHandle_t& remote_endpoint) const;

 protected:
  bool write_raw(void* sample);

 private:
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& status) override;
  void on_offered_deadline_missed(eprosima::fastdds::dds::DataWriter*,
                                  const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& status) override;
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& status) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& status) override;

  Participant& participant_;
  std::string topic_name_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  EndpointCounters counters_;
  mutable std::mutex matched_mutex_;
  std::multiset<eprosima::fastrtps::rtps::GuidPrefix_t> matched_readers_;  // one entry per matched reader
};

// Untyped reader: owns one DataReader; its StatusCondition signals data_available.
class ReaderEndpoint : private eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderEndpoint(Participant& participant, std::string_view topic, const eprosima::fastdds::dds::TypeSupport& type,
                 eprosima::fastdds::dds::DataReaderQos qos, ReaderOptions options);
  ReaderEndpoint(Participant& participant, std::string_view topic, const eprosima::fastdds::dds::TypeSupport& type,
                 ReaderOptions options);
  ~ReaderEndpoint() override;
  ReaderEndpoint(const ReaderEndpoint&) = delete;
  ReaderEndpoint& operator=(const ReaderEndpoint&) = delete;

  eprosima::fastdds::dds::DataReader& native() { return *reader_; }
  eprosima::fastdds::dds::StatusCondition& data_condition() { return reader_->get_statuscondition(); }
  const EndpointCounters& counters() const { return counters_; }
  const std::string& topic_name() const { return topic_name_; }
  [[nodiscard]] bool wait_for_writers(int count, std::chrono::milliseconds timeout) const;

  // Takes the next valid sample into `sample`, which must be a sample of the reader's type
  // (a T for Reader<T>, a DynamicData for a dynamic type); false when none is left.
  bool take_into(void* sample, eprosima::fastdds::dds::SampleInfo* info);

 private:
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& status) override;
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override;
  void on_sample_rejected(eprosima::fastdds::dds::DataReader*,
                          const eprosima::fastdds::dds::SampleRejectedStatus& status) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;

  Participant& participant_;
  std::string topic_name_;
  ReaderOptions options_;
  eprosima::fastdds::dds::ContentFilteredTopic* filtered_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  EndpointCounters counters_;
};

template <class T>
class Writer : public WriterEndpoint {
 public:
  Writer(Participant& participant, std::string_view topic, const WriterOptions& options = {})
      : WriterEndpoint(participant, topic,
                       eprosima::fastdds::dds::TypeSupport(new typename msg::TypeSupport<T>::PubSubType()), options) {}
  // False (and logged) when Fast DDS refuses the sample.
  bool write(const T& sample) { return write_raw(const_cast<T*>(&sample)); }
};

template <class T>
class Reader : public ReaderEndpoint {
 public:
  Reader(Participant& participant, std::string_view topic, const ReaderOptions& options = {})
      : ReaderEndpoint(participant, topic,
                       eprosima::fastdds::dds::TypeSupport(new typename msg::TypeSupport<T>::PubSubType()), options) {}
  bool take(T& sample, eprosima::fastdds::dds::SampleInfo* info = nullptr) { return take_into(&sample, info); }
};

}  // namespace taugait::dds
