// `taugait topic list | echo | hz | pub`: the project's own monitor, in the manner of `ros2 topic`.
// Each command opens its own participant with the given DDS options, works against processes it
// did not start, and returns a process exit status (0 = success). Output goes to `out`; logs to
// the logger (stderr).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include <taugait/dds/options.hpp>
#include <taugait/msg/topics.hpp>

namespace taugait::topic {

struct ListOptions {
  double wait_s = 1.5;  // how long to listen to discovery
};
int topic_list(const dds::DdsOptions& dds, const ListOptions& options, std::ostream& out);

struct EchoOptions {
  std::string topic;
  std::size_t count = 0;         // samples to print, 0 = until interrupted
  double writer_timeout_s = 10;  // wait this long for a writer to appear (0 = forever)
  bool json = false;             // one JSON document per line instead of YAML documents
};
int topic_echo(const dds::DdsOptions& dds, const EchoOptions& options, std::ostream& out);

struct HzOptions {
  std::string topic;
  std::size_t window = 1000;  // arrivals the statistics are computed over
  std::size_t reports = 0;    // reports to print (one per second), 0 = until interrupted
  double writer_timeout_s = 10;
};
int topic_hz(const dds::DdsOptions& dds, const HzOptions& options, std::ostream& out);

struct PubOptions {
  std::string topic;
  std::string values = "{}";  // YAML or JSON mapping of field values
  double rate_hz = 1;
  std::size_t count = 0;             // samples to publish, 0 = until interrupted
  std::optional<msg::QosRole> role;  // overrides the topic's QoS role
  int wait_readers = 0;              // wait (up to 10 s) for this many readers before publishing
};
// Fields stamp_sec/stamp_nanosec/seq, when the type has them and `values` does not set them, are
// filled per sample with the current time and 1, 2, 3, ...
int topic_pub(const dds::DdsOptions& dds, const PubOptions& options, std::ostream& out);

}  // namespace taugait::topic
