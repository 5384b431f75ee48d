// `taugait record`, `taugait play` and `taugait record --recover`: DDS topics to and from MCAP
// files (recording/mcap.hpp) with ros2msg schemas and the samples' CDR bytes as they were on
// the wire, so Foxglove, Lichtblick and rosbag2 tools open them and a replay is byte-identical.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <taugait/dds/options.hpp>

namespace taugait::topic {

struct RecordOptions {
  std::vector<std::string> topics;   // empty: every topic whose type has a ROS 2 name (taugait's, the mirrors)
  std::string output;                // .mcap file
  std::string compression = "zstd";  // none, zstd, lz4
  double duration_s = 0;             // stop after this long (0 = until interrupted)
  std::size_t chunk_bytes = 1 << 20;
};
// Each topic gets a reader as soon as a writer of it is discovered, with QoS that matches that
// writer (exclusive ownership included: the owner's samples are what a recording keeps). The
// summary is written on SIGINT/SIGTERM or after the duration, then `<output>.part` is renamed to
// `output`; a killed recorder leaves the .part file with the chunks it had written, which
// --recover saves. When nothing was recorded and `output` exists, it is left as it was (exit 1).
int topic_record(const dds::DdsOptions& dds, const RecordOptions& options, std::ostream& out);

// The speed factors play takes: slower than 1/1000 a 6 s trial would take 2 hours to play.
inline constexpr double kMinPlayRate = 1e-3, kMaxPlayRate = 1e3;

struct PlayOptions {
  std::string input;
  double rate = 1.0;          // playback speed factor
  bool loop = false;          // start again at the end
  double wait_readers_s = 2;  // before the first sample, wait up to this long for every channel to match a reader
};
// Republishes every channel under its topic and DDS type with the recorded QoS, samples at their
// recorded times (scaled by 1/rate). A file that is not a complete MCAP recording is refused.
int topic_play(const dds::DdsOptions& dds, const PlayOptions& options, std::ostream& out);

// Writes the readable part of a broken or truncated recording to `output` as a complete file.
int recording_recover(const std::string& input, const std::string& output, std::ostream& out);

}  // namespace taugait::topic
