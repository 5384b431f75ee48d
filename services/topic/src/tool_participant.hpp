// What every `taugait topic` tool and the recorder share: a participant that records discovery
// (minus its own endpoints), and a reader QoS that matches a discovered writer.
#pragma once

#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <sstream>
#include <string>

#include <taugait/dds/discovery_graph.hpp>
#include <taugait/dds/participant.hpp>

namespace taugait::topic {

struct ToolParticipant {
  dds::DiscoveryGraph graph;
  dds::Participant participant;
  ToolParticipant(const dds::DdsOptions& o, const std::string& name)
      : participant(dds::for_component(monitor(o), "taugait " + name, "monitor"), &graph) {
    std::ostringstream prefix;
    prefix << participant.native().guid().guidPrefix;
    graph.ignore_participant(prefix.str());
  }
  static dds::DdsOptions monitor(dds::DdsOptions o) {
    o.monitor = true;
    return o;
  }
};

// Mirrors the writer's QoS where matching depends on it, asking for at least what it offers.
inline eprosima::fastdds::dds::DataReaderQos reader_qos_matching(const dds::DiscoveredWriter& writer,
                                                                 int history_depth) {
  namespace fdds = eprosima::fastdds::dds;
  fdds::DataReaderQos qos;
  qos.reliability().kind = writer.qos.m_reliability.kind;
  qos.durability().kind = writer.qos.m_durability.kind;
  qos.ownership().kind = writer.qos.m_ownership.kind;
  // Exclusive ownership moves to a stronger writer that appears later only for a reader with a
  // finite deadline (Fast DDS 2.9): request the writer's own deadline.
  qos.deadline().period = writer.qos.m_deadline.period;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = history_depth;
  qos.data_sharing().off();
  return qos;
}

}  // namespace taugait::topic
