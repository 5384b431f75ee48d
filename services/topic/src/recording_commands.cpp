#include <taugait/topic/recording_commands.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <thread>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/raw_type.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/recording/mcap.hpp>
#include <taugait/recording/ros2msg_schemas.hpp>
#include <taugait/robot_dds/legacy_joint_messages.hpp>

#include "tool_participant.hpp"

namespace taugait::topic {

namespace fdds = eprosima::fastdds::dds;
namespace rec = taugait::recording;
using Clock = std::chrono::steady_clock;

namespace {

bool interrupted() {
  auto* s = dds::Shutdown::instance();
  return s && s->requested();
}

std::uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<std::uint64_t>(t.seconds()) * 1000000000ull + t.nanosec();
}

// The writer QoS a channel needs to be replayed as it was offered; also what a reader of the
// file needs to know. Keys are taugait's own ("dds." prefix).
std::map<std::string, std::string> qos_metadata(const dds::DiscoveredWriter& w) {
  const auto& q = w.qos;
  std::map<std::string, std::string> m;
  m["dds.type"] = w.type_name;
  m["dds.reliability"] =
      q.m_reliability.kind == eprosima::fastrtps::RELIABLE_RELIABILITY_QOS ? "reliable" : "best_effort";
  m["dds.durability"] =
      q.m_durability.kind == eprosima::fastrtps::TRANSIENT_LOCAL_DURABILITY_QOS ? "transient_local" : "volatile";
  m["dds.ownership"] = q.m_ownership.kind == eprosima::fastrtps::EXCLUSIVE_OWNERSHIP_QOS ? "exclusive" : "shared";
  m["dds.ownership_strength"] = std::to_string(q.m_ownershipStrength.value);
  const auto& d = q.m_deadline.period;
  m["dds.deadline_ns"] = d == eprosima::fastrtps::c_TimeInfinite ? "infinite" : std::to_string(to_ns(d));
  return m;
}

// A recorded whole number, or an McapError naming the channel, the key and the text.
std::uint64_t metadata_number(const std::string& topic, const char* key, const std::string& text, std::uint64_t max) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v > max)
    throw rec::McapError("the recording's channel " + topic + " has metadata " + key + " = '" + text.substr(0, 40) +
                         "', not a whole number up to " + std::to_string(max));
  return v;
}

fdds::DataWriterQos writer_qos(const std::string& topic, const std::map<std::string, std::string>& m) {
  fdds::DataWriterQos qos;
  auto get = [&](const char* k, const char* fallback) {
    const auto it = m.find(k);
    return it == m.end() ? std::string(fallback) : it->second;
  };
  qos.reliability().kind = get("dds.reliability", "reliable") == "reliable" ? fdds::RELIABLE_RELIABILITY_QOS
                                                                            : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = get("dds.durability", "volatile") == "transient_local" ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                                 : fdds::VOLATILE_DURABILITY_QOS;
  qos.ownership().kind =
      get("dds.ownership", "shared") == "exclusive" ? fdds::EXCLUSIVE_OWNERSHIP_QOS : fdds::SHARED_OWNERSHIP_QOS;
  qos.ownership_strength().value = static_cast<std::uint32_t>(
      metadata_number(topic, "dds.ownership_strength", get("dds.ownership_strength", "0"), 0xffffffffu));
  const std::string deadline = get("dds.deadline_ns", "infinite");
  if (deadline != "infinite") {
    const auto ns = metadata_number(topic, "dds.deadline_ns", deadline, 0x7fffffffull * 1000000000ull);
    qos.deadline().period = eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000ull),
                                                           static_cast<std::uint32_t>(ns % 1000000000ull));
  }
  // Discovery does not carry the writer's history depth. A transient-local topic is a latched
  // one (a late joiner gets the last sample); a reliable volatile one keeps enough samples that
  // a slow reader's repairs are not overwritten at 160 Hz.
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth =
      qos.durability().kind == fdds::VOLATILE_DURABILITY_QOS && qos.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS
          ? 64
          : 1;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  qos.data_sharing().off();
  return qos;
}

// One recorded topic: its reader, channel and a sample buffer.
struct Recorded {
  std::string topic;
  std::uint16_t channel = 0;
  fdds::TypeSupport type;
  std::unique_ptr<dds::ReaderEndpoint> reader;
  dds::RawSample sample;
  std::uint32_t sequence = 0;
};

// A writer of serialized samples.
struct RawWriter : dds::WriterEndpoint {
  using WriterEndpoint::WriterEndpoint;
  bool write(dds::RawSample& bytes) { return write_raw(&bytes); }
};

bool wanted(const RecordOptions& o, const std::string& topic, const std::set<std::string>& types) {
  if (!o.topics.empty()) return std::find(o.topics.begin(), o.topics.end(), topic) != o.topics.end();
  return std::any_of(types.begin(), types.end(),
                     [](const std::string& t) { return rec::ros_type_name(t).has_value(); });
}

}  // namespace

int topic_record(const dds::DdsOptions& options, const RecordOptions& o, std::ostream& out) {
  rec::McapWriter writer(o.output, rec::parse_compression(o.compression), o.chunk_bytes);
  ToolParticipant tool(options, "record");
  std::map<std::string, std::unique_ptr<Recorded>> recorded;
  std::map<std::string, std::uint16_t> schema_ids;
  const auto started = Clock::now();

  auto subscribe_new_topics = [&] {
    for (const auto& t : tool.graph.topics()) {
      if (recorded.count(t.name) || t.writers == 0 || !wanted(o, t.name, t.type_names)) continue;
      auto w = tool.graph.wait_for_writer(t.name, std::chrono::milliseconds(0));
      if (!w) continue;
      std::uint16_t schema_id = 0;
      if (auto it = schema_ids.find(w->type_name); it != schema_ids.end()) {
        schema_id = it->second;
      } else if (auto schema = rec::ros2msg_schema(w->type_name)) {
        schema_id = schema_ids[w->type_name] = writer.add_schema(*schema);
      } else {
        spdlog::warn("no ros2msg definition for type '{}' of {}: recorded without a schema", w->type_name, t.name);
      }
      auto r = std::make_unique<Recorded>();
      r->topic = t.name;
      r->channel = writer.add_channel(rec::McapChannel{schema_id, t.name, "cdr", qos_metadata(*w)});
      r->type = fdds::TypeSupport(new dds::RawPubSubType(w->type_name));
      fdds::DataReaderQos qos = reader_qos_matching(*w, 64);
      qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
      r->reader = std::make_unique<dds::ReaderEndpoint>(tool.participant, t.name, r->type, qos, dds::ReaderOptions{});
      spdlog::info("recording {} ({})", t.name, w->type_name);
      recorded.emplace(t.name, std::move(r));
    }
  };

  // Polled every 20 ms rather than woken per sample: a 160 Hz topic then costs one wake-up per
  // batch, not per sample (the readers keep 64 samples, 0.4 s at 160 Hz). Each message's log
  // time is its reception time, so the timing survives the batching.
  auto drain = [&](Recorded& r) {
    fdds::SampleInfo info;
    while (r.reader->take_into(&r.sample, &info)) {
      if (!info.valid_data) continue;
      rec::McapMessage m{r.channel, ++r.sequence, to_ns(info.reception_timestamp), to_ns(info.source_timestamp), {}};
      m.data.swap(r.sample);
      writer.write(m);
      r.sample.swap(m.data);
    }
  };
  auto next_look = Clock::now();
  while (!interrupted() &&
         !(o.duration_s > 0 && Clock::now() - started >= std::chrono::duration<double>(o.duration_s))) {
    if (Clock::now() >= next_look) {
      subscribe_new_topics();
      next_look = Clock::now() + std::chrono::milliseconds(100);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (auto& [name, r] : recorded) drain(*r);
  }
  const std::size_t topics = recorded.size();
  std::vector<std::string> missing;
  for (const auto& t : o.topics) {
    if (!recorded.count(t)) missing.push_back(t);
  }
  recorded.clear();  // readers go before the file closes
  if (writer.message_count() == 0 && std::filesystem::exists(o.output)) {
    writer.abandon();
    spdlog::error("nothing was recorded: {} is left as it was", o.output);
    return 1;
  }
  writer.close();
  out << fmt::format("recorded {} messages on {} topics to {} ({} bytes, {:.1f} % of uncompressed)\n",
                     writer.message_count(), topics, o.output, writer.bytes_written(),
                     writer.uncompressed_bytes() ? 100.0 * static_cast<double>(writer.bytes_written()) /
                                                       static_cast<double>(writer.uncompressed_bytes())
                                                 : 100.0);
  for (const auto& t : missing) spdlog::warn("no writer of {} appeared: nothing recorded for it", t);
  return 0;
}

int topic_play(const dds::DdsOptions& options, const PlayOptions& o, std::ostream& out) {
  rec::McapContents file;
  try {
    file = rec::read_mcap(o.input);
  } catch (const rec::McapError& e) {
    spdlog::error("{} (`taugait record --recover {} -o FIXED.mcap` saves the readable part)", e.what(), o.input);
    return 1;
  }
  if (const auto up = robot_dds::upgrade_nine_array_recording(file); up.channels > 0)
    spdlog::info("{}: {} joint channels of the nine-array form: {} messages played in today's layout{}", o.input,
                 up.channels, up.messages,
                 up.failed ? fmt::format(", {} that did not decode played as recorded", up.failed) : "");
  if (!(o.rate >= kMinPlayRate && o.rate <= kMaxPlayRate)) {
    spdlog::error("--rate must be within [{}, {}], got {}", kMinPlayRate, kMaxPlayRate, o.rate);
    return 1;
  }
  dds::Participant participant(dds::for_component(options, "taugait play", "monitor"));
  struct Played {
    fdds::TypeSupport type;
    std::unique_ptr<RawWriter> writer;
  };
  std::map<std::uint16_t, Played> writers;
  for (const auto& [id, ch] : file.channels) {
    const auto type = ch.metadata.count("dds.type") ? ch.metadata.at("dds.type") : std::string();
    if (type.empty()) {
      spdlog::warn("channel {} ({}) names no DDS type: not played", id, ch.topic);
      continue;
    }
    if (const auto schema = file.schemas.find(ch.schema_id); schema != file.schemas.end()) {
      if (const auto why = rec::retired_schema(schema->second)) {
        spdlog::warn("channel {} ({}) is {}: not played", id, ch.topic, *why);
        continue;
      }
    }
    Played p{fdds::TypeSupport(new dds::RawPubSubType(type)), nullptr};
    dds::WriterOptions wo;
    wo.role = msg::QosRole::reliable;  // any role: the recorded QoS replaces it
    wo.adjust = [qos = writer_qos(ch.topic, ch.metadata)](fdds::DataWriterQos& q) { q = qos; };
    p.writer = std::make_unique<RawWriter>(participant, ch.topic, p.type, wo);
    writers.emplace(id, std::move(p));
  }
  // Let readers discover the writers, so that the first samples are not lost.
  const auto wait_until = Clock::now() + std::chrono::duration<double>(o.wait_readers_s);
  for (auto& [id, p] : writers) {
    bool matched = false;
    while (!interrupted() && !(matched = p.writer->wait_for_readers(1, std::chrono::milliseconds(50))) &&
           Clock::now() < wait_until) {
    }
    if (!matched)
      spdlog::warn("{}: no reader yet after {} s; playing anyway", p.writer->topic_name(), o.wait_readers_s);
  }
  std::vector<const rec::McapMessage*> order;
  for (const auto& m : file.messages) order.push_back(&m);
  std::stable_sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->log_time < b->log_time; });
  std::size_t played = 0;
  do {
    if (order.empty()) break;
    const auto start = Clock::now();
    const auto first = order.front()->log_time;
    for (const auto* m : order) {
      if (interrupted()) break;
      const auto at =
          start + std::chrono::nanoseconds(static_cast<long long>(static_cast<double>(m->log_time - first) / o.rate));
      std::this_thread::sleep_until(at);
      auto it = writers.find(m->channel_id);
      if (it == writers.end()) continue;
      dds::RawSample bytes = m->data;
      it->second.writer->write(bytes);
      ++played;
    }
  } while (o.loop && !interrupted());
  out << fmt::format("played {} messages on {} topics from {}\n", played, writers.size(), o.input);
  return 0;
}

int recording_recover(const std::string& input, const std::string& output, std::ostream& out) {
  rec::McapContents file;
  try {
    file = rec::read_mcap(input, true);  // read whole first: the output may be the input itself
  } catch (const rec::McapError& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  if (file.complete)
    spdlog::info("{} is complete; copying it", input);
  else
    spdlog::warn("{}", file.problem);
  if (file.damaged_regions > 0)
    spdlog::warn("{} damaged region(s), {} bytes, passed over; every intact chunk after them is kept",
                 file.damaged_regions, file.skipped_bytes);
  const auto input_bytes = std::filesystem::file_size(input);
  rec::McapWriter writer(output, rec::Compression::zstd);  // a finished copy replaces `output`, nothing else
  std::map<std::uint16_t, std::uint16_t> schema_ids, channel_ids;
  for (const auto& [id, s] : file.schemas) schema_ids[id] = writer.add_schema(s);
  for (const auto& [id, ch] : file.channels) {
    rec::McapChannel copy = ch;
    const auto schema = schema_ids.find(ch.schema_id);
    if (ch.schema_id != 0 && schema == schema_ids.end())
      spdlog::warn("channel {} ({}) names schema {}, which the file lost: copied without a schema", id, ch.topic,
                   ch.schema_id);
    copy.schema_id = schema == schema_ids.end() ? 0 : schema->second;
    channel_ids[id] = writer.add_channel(copy);
  }
  for (auto m : file.messages) {
    m.channel_id = channel_ids.at(m.channel_id);
    writer.write(m);
  }
  writer.close();
  out << fmt::format("recovered {} messages ({} of {} bytes readable) into {}\n", file.messages.size(),
                     file.readable_bytes, input_bytes, output);
  return 0;
}

}  // namespace taugait::topic
