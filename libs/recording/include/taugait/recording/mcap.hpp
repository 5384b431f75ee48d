// MCAP files (https://mcap.dev, format version 0 "MCAP0"): the recording format of Foxglove,
// Lichtblick and rosbag2. The writer produces chunked, indexed files: a Header, chunks (optionally
// zstd- or lz4-compressed) each followed by its message indexes, Data End, then a summary
// (schemas, channels, statistics, chunk indexes), summary offsets and the Footer. The reader walks
// the records from the start, so it also reads what a crashed writer left behind (the chunks
// written completely) when asked to. No DDS here: the recorder and player wrap these.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <taugait/errors/errors.hpp>

namespace taugait::recording {

// A file that is not MCAP, or is broken; the message names the file and the byte offset.
struct McapError : BadInput {
  using BadInput::BadInput;
};

struct McapSchema {
  std::string name;      // e.g. "taugait/msg/JointState"
  std::string encoding;  // e.g. "ros2msg"
  std::string data;      // the definition text
};

struct McapChannel {
  std::uint16_t schema_id = 0;
  std::string topic;             // e.g. "rt/taugait/joint_state"
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // ns since the epoch, when the recorder received it
  std::uint64_t publish_time = 0;  // ns since the epoch, when the writer sent it (source timestamp)
  std::vector<std::uint8_t> data;  // CDR, with its 4-byte encapsulation header
};

enum class Compression { none, zstd, lz4 };
Compression parse_compression(const std::string& name);  // "none", "zstd", "lz4"; McapError otherwise

class McapWriter {
 public:
  // Writes `<path>.part` and renames it to `path` when closed, so an existing `path` is replaced
  // only by a finished recording (a killed writer leaves the .part file, for --recover).
  // McapError naming the file when it cannot be written.
  McapWriter(const std::filesystem::path& path, Compression compression, std::size_t chunk_bytes = 1 << 20);
  ~McapWriter();  // closes (a recording is never left without its summary on a normal exit)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  std::uint16_t add_schema(const McapSchema& schema);     // ids from 1
  std::uint16_t add_channel(const McapChannel& channel);  // ids from 0; schema_id from add_schema
  void write(const McapMessage& message);
  // Writes the last chunk, the summary and the footer, then renames the file into place. Idempotent.
  void close();
  // Removes the unfinished file and leaves `path` as it was.
  void abandon();

  std::uint64_t message_count() const { return message_count_; }
  std::uint64_t bytes_written() const { return static_cast<std::uint64_t>(offset_); }
  std::uint64_t uncompressed_bytes() const { return uncompressed_total_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, message_index_length, compressed, uncompressed;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  };
  void flush_chunk();
  void put(const std::string& bytes);
  void ensure_in_chunk(std::uint16_t channel_id);

  std::filesystem::path path_, part_;
  std::ofstream out_;
  Compression compression_;
  std::size_t chunk_bytes_;
  std::streamoff offset_ = 0;
  bool closed_ = false;
  std::map<std::uint16_t, McapSchema> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::map<std::uint16_t, bool> schema_written_, channel_written_;  // records already in the data section
  std::string chunk_;                                               // records of the open chunk, uncompressed
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_messages_;  // time, offset
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<ChunkIndex> chunk_indexes_;
  std::map<std::uint16_t, std::uint64_t> per_channel_;
  std::uint64_t message_count_ = 0, first_time_ = 0, last_time_ = 0, uncompressed_total_ = 0;
};

struct McapContents {
  std::string profile, library;
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, McapChannel> channels;
  std::vector<McapMessage> messages;  // in file order
  bool complete = false;              // ended with a footer and the closing magic
  std::string problem;                // why it is not complete ("" when it is): the first defect
  std::uint64_t readable_bytes = 0;   // bytes of records read intact
  std::uint64_t skipped_bytes = 0;    // bytes passed over to reach the next intact chunk
  std::size_t damaged_regions = 0;    // how many times reading had to resynchronise
};

// The most a chunk may claim to hold uncompressed (writers use 1-8 MiB), and the largest file read.
inline constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;
inline constexpr std::uint64_t kMaxRecordingBytes = 8ull << 30;

// Reads every record. A file that is not MCAP is an McapError. A broken or truncated one is an
// McapError naming the offset and what is wrong, unless `allow_incomplete`: then reading goes on
// at the next chunk whose CRC checks (every intact chunk is kept), with `complete` false and
// `problem` saying what was wrong first.
McapContents read_mcap(const std::filesystem::path& path, bool allow_incomplete = false);

}  // namespace taugait::recording
