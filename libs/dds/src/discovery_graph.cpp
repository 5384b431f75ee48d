#include <taugait/dds/discovery_graph.hpp>

#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <sstream>

namespace taugait::dds {

namespace rtps = eprosima::fastrtps::rtps;

namespace {
template <class G>
std::string to_string(const G& g) {
  std::ostringstream s;
  s << g;
  return s.str();
}
}  // namespace

void DiscoveryGraph::ignore_participant(const std::string& guid_prefix) {
  std::lock_guard lock(mutex_);
  ignored_prefix_ = guid_prefix;
}

bool DiscoveryGraph::ignored(const std::string& guid) const {
  return !ignored_prefix_.empty() && guid.rfind(ignored_prefix_, 0) == 0;
}

void DiscoveryGraph::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                            rtps::WriterDiscoveryInfo&& info) {
  const std::string guid = to_string(info.info.guid());
  {
    std::lock_guard lock(mutex_);
    if (ignored(guid)) return;
    if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
      writers_.erase(guid);
    } else {
      DiscoveredWriter w;
      w.guid = guid;
      w.topic = info.info.topicName().to_string();
      w.type_name = info.info.typeName().to_string();
      w.qos = info.info.m_qos;
      if (info.info.has_type_id()) w.type_identifier = info.info.type_id().m_type_identifier;
      if (info.info.has_type()) w.type_object = info.info.type().m_type_object;
      writers_[guid] = std::move(w);
    }
  }
  changed_.notify_all();
}

void DiscoveryGraph::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                             rtps::ReaderDiscoveryInfo&& info) {
  const std::string guid = to_string(info.info.guid());
  {
    std::lock_guard lock(mutex_);
    if (ignored(guid)) return;
    if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) {
      readers_.erase(guid);
    } else {
      readers_[guid] = {info.info.topicName().to_string(), info.info.typeName().to_string()};
    }
  }
  changed_.notify_all();
}

std::vector<TopicSummary> DiscoveryGraph::topics() const {
  std::lock_guard lock(mutex_);
  std::map<std::string, TopicSummary> by_name;
  for (const auto& [g, w] : writers_) {
    auto& t = by_name[w.topic];
    t.name = w.topic;
    t.type_names.insert(w.type_name);
    ++t.writers;
    t.type_object_seen = t.type_object_seen || w.type_object.has_value();
  }
  for (const auto& [g, r] : readers_) {
    auto& t = by_name[r.topic];
    t.name = r.topic;
    t.type_names.insert(r.type_name);
    ++t.readers;
  }
  std::vector<TopicSummary> out;
  out.reserve(by_name.size());
  for (auto& [n, t] : by_name) out.push_back(std::move(t));
  return out;
}

std::optional<DiscoveredWriter> DiscoveryGraph::wait_for_writer(const std::string& topic,
                                                                std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  std::optional<DiscoveredWriter> found;
  changed_.wait_for(lock, timeout, [&] {
    for (const auto& [g, w] : writers_) {
      if (w.topic == topic) {
        found = w;
        return true;
      }
    }
    return false;
  });
  return found;
}

}  // namespace taugait::dds
