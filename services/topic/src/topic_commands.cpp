#include <taugait/topic/topic_commands.hpp>

#include <fastrtps/types/DynamicData.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>

#include <ostream>
#include <sstream>
#include <thread>

#include <taugait/dds/discovery_graph.hpp>
#include <taugait/dds/dynamic_sample.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/topic/rate_meter.hpp>

#include "tool_participant.hpp"

namespace taugait::topic {

namespace fdds = eprosima::fastdds::dds;
namespace ft = eprosima::fastrtps::types;
using namespace std::chrono_literals;

namespace {

std::chrono::milliseconds to_ms(double s) {
  return s <= 0 ? std::chrono::hours(24 * 365) : std::chrono::milliseconds(static_cast<long>(s * 1000));
}

bool interrupted() {
  auto* s = dds::Shutdown::instance();
  return s && s->requested();
}

// A reader of whatever type a discovered writer publishes, with QoS that matches it.
struct Subscription {
  dds::DynamicTopicType type;
  std::unique_ptr<dds::ReaderEndpoint> reader;
};

std::optional<Subscription> subscribe(ToolParticipant& tool, const std::string& topic, double timeout_s) {
  spdlog::info("waiting for a writer on {}", topic);
  std::optional<dds::DiscoveredWriter> writer;
  const auto deadline = std::chrono::steady_clock::now() + to_ms(timeout_s);
  while (!writer && !interrupted() && std::chrono::steady_clock::now() < deadline) {
    writer = tool.graph.wait_for_writer(topic, 200ms);
  }
  if (!writer) {
    if (!interrupted()) spdlog::error("no writer appeared on '{}' within {} s", topic, timeout_s);
    return std::nullopt;
  }
  auto type = dds::dynamic_type_for(writer->type_name);
  if (!type && writer->type_identifier && writer->type_object) {
    type = dds::dynamic_type_from(writer->type_name, *writer->type_identifier, *writer->type_object);
  }
  if (!type) {
    spdlog::error("type '{}' of '{}' is not a taugait type and its writer sent no type object", writer->type_name,
                  topic);
    return std::nullopt;
  }
  const fdds::DataReaderQos qos = reader_qos_matching(*writer, 100);
  Subscription sub{*type, nullptr};
  sub.reader =
      std::make_unique<dds::ReaderEndpoint>(tool.participant, topic, sub.type.support, qos, dds::ReaderOptions{});
  return sub;
}

}  // namespace

int topic_list(const dds::DdsOptions& options, const ListOptions& list, std::ostream& out) {
  ToolParticipant tool(options, "topic list");
  std::this_thread::sleep_for(to_ms(list.wait_s));
  const auto topics = tool.graph.topics();
  std::size_t width = 0;
  for (const auto& t : topics) width = std::max(width, t.name.size());
  for (const auto& t : topics) {
    std::string types;
    for (const auto& n : t.type_names) types += (types.empty() ? "" : ", ") + n;
    out << fmt::format("{:<{}}  {}  {} writer{}, {} reader{}{}\n", t.name, width, types, t.writers,
                       t.writers == 1 ? "" : "s", t.readers, t.readers == 1 ? "" : "s",
                       t.type_object_seen ? "  (type object)" : "");
  }
  out.flush();
  return 0;
}

int topic_echo(const dds::DdsOptions& options, const EchoOptions& echo, std::ostream& out) {
  ToolParticipant tool(options, "topic echo");
  auto sub = subscribe(tool, echo.topic, echo.writer_timeout_s);
  if (!sub) return interrupted() ? 0 : 1;
  auto data = dds::make_data(sub->type.type);
  std::size_t printed = 0;
  dds::TakeLoop loop;
  loop.add(*sub->reader, [&] {
    fdds::SampleInfo info;
    while (sub->reader->take_into(data.get(), &info)) {
      if (echo.json) {
        out << dds::to_json(*data, sub->type.type) << '\n';
      } else {
        out << dds::to_yaml(*data, sub->type.type) << "\n---\n";
      }
      out.flush();
      if (echo.count && ++printed >= echo.count) {
        loop.stop();
        return;
      }
    }
  });
  loop.run();
  return 0;
}

int topic_hz(const dds::DdsOptions& options, const HzOptions& hz, std::ostream& out) {
  ToolParticipant tool(options, "topic hz");
  auto sub = subscribe(tool, hz.topic, hz.writer_timeout_s);
  if (!sub) return interrupted() ? 0 : 1;
  auto data = dds::make_data(sub->type.type);
  RateMeter meter(hz.window);
  std::size_t reports = 0;
  auto next_report = std::chrono::steady_clock::now() + 1s;
  dds::TakeLoop loop;
  loop.add(*sub->reader, [&] {
    fdds::SampleInfo info;
    while (sub->reader->take_into(data.get(), &info)) meter.add(std::chrono::steady_clock::now());
  });
  loop.run(50ms, [&] {
    if (std::chrono::steady_clock::now() < next_report) return;
    next_report += 1s;
    const RateStats s = meter.stats();
    if (s.samples < 2) {
      out << "no samples yet\n";
    } else {
      out << fmt::format(
          "average rate: {:.3f} Hz  min: {:.3f} ms  max: {:.3f} ms  jitter (std): {:.3f} ms  window: {}\n", s.rate_hz,
          s.min_period_s * 1e3, s.max_period_s * 1e3, s.jitter_s * 1e3, s.samples);
    }
    out.flush();
    if (hz.reports && ++reports >= hz.reports) loop.stop();
  });
  return 0;
}

int topic_pub(const dds::DdsOptions& options, const PubOptions& pub, std::ostream& out) {
  const msg::TopicInfo* known = msg::find_topic(pub.topic);
  if (!known) {
    spdlog::error("'{}' is not a taugait topic (see `taugait topic list`); pub publishes taugait types only",
                  pub.topic);
    return kExitBadInput;
  }
  if (!(pub.rate_hz > 0)) {
    spdlog::error("rate must be positive, got {}", pub.rate_hz);
    return kExitBadInput;
  }
  YAML::Node values;
  try {
    values = YAML::Load(pub.values);
  } catch (const YAML::Exception& e) {
    spdlog::error("values are not YAML/JSON: {}", e.what());
    return kExitBadInput;
  }
  if (values.IsNull()) values = YAML::Node(YAML::NodeType::Map);
  dds::Participant participant(dds::for_component(ToolParticipant::monitor(options), "taugait topic pub", "monitor"));
  auto type = dds::dynamic_type_for(std::string(known->type_name));
  if (!type) {
    spdlog::error("no type object for {}", known->type_name);
    return 1;
  }
  auto data = dds::make_data(type->type);
  try {
    dds::from_yaml(values, *data, type->type);
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return kExitBadInput;
  }
  const bool auto_stamp = data->get_member_id_by_name("stamp_sec") != MEMBER_ID_INVALID && !values["stamp_sec"];
  const bool auto_seq = data->get_member_id_by_name("seq") != MEMBER_ID_INVALID && !values["seq"];
  dds::WriterOptions wo;
  wo.role = pub.role ? *pub.role : known->role;
  dds::WriterEndpoint writer(participant, pub.topic, type->support, wo);
  if (pub.wait_readers > 0 && !writer.wait_for_readers(pub.wait_readers, 10s)) {
    spdlog::warn("{}: fewer than {} reader(s) after 10 s; publishing anyway", pub.topic, pub.wait_readers);
  } else if (pub.wait_readers > 0 && participant.secured()) {
    // With DDS Security the writer matches before the reader holds the writer's key material,
    // which is sent just after the match: a sample written at once can be dropped by the reader
    // (seen under load: the first of 40). A moment lets the tokens arrive first.
    std::this_thread::sleep_for(300ms);
  }
  const auto period =
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / pub.rate_hz));
  auto next = std::chrono::steady_clock::now();
  std::uint64_t seq = 0;
  auto* shutdown = dds::Shutdown::instance();
  while (!interrupted() && (pub.count == 0 || seq < pub.count)) {
    ++seq;
    if (auto_seq) data->set_uint64_value(seq, data->get_member_id_by_name("seq"));
    if (auto_stamp) {
      timespec ts{};
      clock_gettime(CLOCK_REALTIME, &ts);
      data->set_int32_value(static_cast<std::int32_t>(ts.tv_sec), data->get_member_id_by_name("stamp_sec"));
      data->set_uint32_value(static_cast<std::uint32_t>(ts.tv_nsec), data->get_member_id_by_name("stamp_nanosec"));
    }
    if (!writer.native().write(data.get())) spdlog::warn("{}: sample {} refused", pub.topic, seq);
    next += period;
    if (shutdown) {
      shutdown->wait_for(
          std::chrono::duration_cast<std::chrono::milliseconds>(next - std::chrono::steady_clock::now()));
    } else {
      std::this_thread::sleep_until(next);
    }
  }
  out << "published " << seq << " sample(s) on " << pub.topic << '\n';
  // Give best-effort samples in flight a moment before the writer disappears.
  std::this_thread::sleep_for(100ms);
  // Secured, refused by every peer that answered, accepted by none: nothing reached anyone.
  if (const auto* auth = participant.authentication(); auth && auth->authorized() == 0 && auth->refused() > 0) {
    spdlog::error("{}: no participant accepted this identity ({} refused the handshake): nothing was delivered",
                  pub.topic, auth->refused());
    return 1;
  }
  return 0;
}

}  // namespace taugait::topic
