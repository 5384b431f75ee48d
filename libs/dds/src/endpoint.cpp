#include <taugait/dds/endpoint.hpp>

#include <atomic>

#include <fastdds/dds/topic/ContentFilteredTopic.hpp>

#include <spdlog/spdlog.h>

#include <thread>

namespace taugait::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

msg::QosRole resolve_role(std::string_view topic, const std::optional<msg::QosRole>& role) {
  if (role) return *role;
  if (const auto* info = msg::find_topic(topic)) return info->role;
  throw DdsError("topic '" + std::string(topic) + "' is not a taugait topic; give its QoS role explicitly");
}

// Everything but data availability: data is taken by the owner's thread through the
// StatusCondition, never inside a listener.
fdds::StatusMask event_mask() {
  return fdds::StatusMask::all() >> fdds::StatusMask::data_available() >> fdds::StatusMask::data_on_readers();
}

const char* policy_name(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::DURABILITY_QOS_POLICY_ID: return "durability";
    case fdds::DEADLINE_QOS_POLICY_ID: return "deadline";
    case fdds::LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case fdds::RELIABILITY_QOS_POLICY_ID: return "reliability";
    case fdds::OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID: return "destination order";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID: return "data representation";
    default: return "a QoS policy";
  }
}

bool wait_until(const std::atomic<std::int32_t>& value, int count, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (value.load() < count) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace

WriterEndpoint::WriterEndpoint(Participant& participant, std::string_view topic, const fdds::TypeSupport& type,
                               const WriterOptions& options)
    : participant_(participant), topic_name_(topic) {
  fdds::DataWriterQos qos = participant.writer_qos(resolve_role(topic, options.role));
  if (options.ownership_strength)
    qos.ownership_strength().value = static_cast<std::uint32_t>(*options.ownership_strength);
  if (options.adjust) options.adjust(qos);
  fdds::Topic& t = participant.topic(topic, type);
  writer_ = participant.publisher().create_datawriter(&t, qos, this, event_mask());
  if (!writer_) throw DdsError("cannot create a writer on '" + topic_name_ + "' (see the Fast DDS log above)");
}

WriterEndpoint::~WriterEndpoint() {
  writer_->set_listener(nullptr);
  participant_.publisher().delete_datawriter(writer_);
}

bool WriterEndpoint::write_raw(void* sample) {
  if (writer_->write(sample)) return true;
  spdlog::warn("{}: write refused by Fast DDS", topic_name_);
  return false;
}

bool WriterEndpoint::wait_for_readers(int count, std::chrono::milliseconds timeout) const {
  return wait_until(counters_.matched, count, timeout);
}

void WriterEndpoint::on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) {
  counters_.matched = status.current_count;
  {
    eprosima::fastrtps::rtps::GUID_t reader;
    eprosima::fastrtps::rtps::iHandle2GUID(reader, status.last_subscription_handle);
    std::lock_guard<std::mutex> lock(matched_mutex_);
    if (status.current_count_change > 0) {
      matched_readers_.insert(reader.guidPrefix);
    } else if (status.current_count_change < 0) {
      if (auto it = matched_readers_.find(reader.guidPrefix); it != matched_readers_.end()) matched_readers_.erase(it);
    }
  }
  spdlog::debug("{}: {} reader(s) matched", topic_name_, status.current_count);
}

bool WriterEndpoint::reaches_participant_of(const fdds::InstanceHandle_t& remote_endpoint) const {
  eprosima::fastrtps::rtps::GUID_t endpoint;
  eprosima::fastrtps::rtps::iHandle2GUID(endpoint, remote_endpoint);
  std::lock_guard<std::mutex> lock(matched_mutex_);
  return matched_readers_.count(endpoint.guidPrefix) > 0;
}

void WriterEndpoint::on_offered_deadline_missed(fdds::DataWriter*, const fdds::OfferedDeadlineMissedStatus& status) {
  counters_.deadline_missed = status.total_count;
  spdlog::debug("{}: offered deadline missed ({} so far)", topic_name_, status.total_count);
}

void WriterEndpoint::on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& status) {
  counters_.incompatible_qos = status.total_count;
  spdlog::warn("{}: a reader requested incompatible QoS ({})", topic_name_, policy_name(status.last_policy_id));
}

void WriterEndpoint::on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& status) {
  counters_.liveliness_changes = status.total_count;
  spdlog::warn("{}: liveliness lost", topic_name_);
}

ReaderEndpoint::ReaderEndpoint(Participant& participant, std::string_view topic, const fdds::TypeSupport& type,
                               fdds::DataReaderQos qos, ReaderOptions options)
    : participant_(participant), topic_name_(topic), options_(std::move(options)) {
  if (options_.adjust) options_.adjust(qos);
  fdds::Topic& t = participant.topic(topic, type);
  fdds::TopicDescription* description = &t;
  if (const auto& f = options_.content_filter) {
    // Each filtered view has a name of its own within the participant.
    static std::atomic<unsigned> views{0};
    const std::string name = topic_name_ + "/filtered/" + std::to_string(views++);
    filtered_ =
        participant.native().create_contentfilteredtopic(name, &t, f->expression, f->parameters, f->class_name.c_str());
    if (!filtered_)
      throw DdsError("cannot create the content filter '" + f->class_name + "' on '" + topic_name_ +
                     "' (is its factory registered? see the Fast DDS log above)");
    description = filtered_;
  }
  reader_ = participant.subscriber().create_datareader(description, qos, this, event_mask());
  if (!reader_) throw DdsError("cannot create a reader on '" + topic_name_ + "' (see the Fast DDS log above)");
  reader_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
}

ReaderEndpoint::ReaderEndpoint(Participant& participant, std::string_view topic, const fdds::TypeSupport& type,
                               ReaderOptions options)
    : ReaderEndpoint(participant, topic, type, participant.reader_qos(resolve_role(topic, options.role)),
                     std::move(options)) {}

ReaderEndpoint::~ReaderEndpoint() {
  reader_->set_listener(nullptr);
  participant_.subscriber().delete_datareader(reader_);
  if (filtered_) participant_.native().delete_contentfilteredtopic(filtered_);
}

bool ReaderEndpoint::take_into(void* sample, fdds::SampleInfo* info) {
  fdds::SampleInfo local;
  fdds::SampleInfo& si = info ? *info : local;
  while (reader_->take_next_sample(sample, &si) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (si.valid_data) return true;  // skip instance-state notifications
  }
  return false;
}

bool ReaderEndpoint::wait_for_writers(int count, std::chrono::milliseconds timeout) const {
  return wait_until(counters_.matched, count, timeout);
}

void ReaderEndpoint::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) {
  counters_.matched = status.current_count;
  spdlog::debug("{}: {} writer(s) matched", topic_name_, status.current_count);
}

void ReaderEndpoint::on_requested_deadline_missed(fdds::DataReader*,
                                                  const fdds::RequestedDeadlineMissedStatus& status) {
  counters_.deadline_missed = status.total_count;
  spdlog::debug("{}: requested deadline missed ({} so far)", topic_name_, status.total_count);
  if (options_.on_deadline_missed) options_.on_deadline_missed();
}

void ReaderEndpoint::on_requested_incompatible_qos(fdds::DataReader*,
                                                   const fdds::RequestedIncompatibleQosStatus& status) {
  counters_.incompatible_qos = status.total_count;
  spdlog::warn("{}: a writer offers incompatible QoS ({})", topic_name_, policy_name(status.last_policy_id));
}

void ReaderEndpoint::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) {
  counters_.samples_lost = static_cast<std::uint64_t>(status.total_count);
}

void ReaderEndpoint::on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& status) {
  counters_.samples_rejected = status.total_count;
  spdlog::warn("{}: sample rejected (resource limits)", topic_name_);
}

void ReaderEndpoint::on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) {
  ++counters_.liveliness_changes;
  spdlog::debug("{}: liveliness changed: {} alive, {} not alive", topic_name_, status.alive_count,
                status.not_alive_count);
}

}  // namespace taugait::dds
