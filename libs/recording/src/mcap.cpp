#include <taugait/recording/mcap.hpp>

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <iterator>

#include <taugait/config/input_file.hpp>

namespace taugait::recording {

namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes
constexpr std::size_t kMagicSize = 8;

enum Op : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  statistics = 0x0B,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// Little-endian field encoders (MCAP is little endian throughout).
template <class T>
void put_int(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xff));
}
void put_string(std::string& out, const std::string& s) {
  put_int<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}
std::string record(Op op, const std::string& content) {
  std::string r;
  r.push_back(static_cast<char>(op));
  put_int<std::uint64_t>(r, content.size());
  return r + content;
}
std::uint32_t crc32_of(const std::string& bytes) {
  return static_cast<std::uint32_t>(
      ::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

std::string schema_record(std::uint16_t id, const McapSchema& s) {
  std::string c;
  put_int<std::uint16_t>(c, id);
  put_string(c, s.name);
  put_string(c, s.encoding);
  put_string(c, s.data);
  return record(schema, c);
}
std::string channel_record(std::uint16_t id, const McapChannel& ch) {
  std::string c;
  put_int<std::uint16_t>(c, id);
  put_int<std::uint16_t>(c, ch.schema_id);
  put_string(c, ch.topic);
  put_string(c, ch.message_encoding);
  std::string map;
  for (const auto& [k, v] : ch.metadata) {
    put_string(map, k);
    put_string(map, v);
  }
  put_int<std::uint32_t>(c, static_cast<std::uint32_t>(map.size()));
  c += map;
  return record(channel, c);
}

std::string compress(Compression how, const std::string& in) {
  if (how == Compression::zstd) {
    std::string out(ZSTD_compressBound(in.size()), '\0');
    const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3);
    if (ZSTD_isError(n)) throw McapError(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return out;
  }
  if (how == Compression::lz4) {
    std::string out(LZ4F_compressFrameBound(in.size(), nullptr), '\0');
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
    if (LZ4F_isError(n)) throw McapError(std::string("lz4 compression failed: ") + LZ4F_getErrorName(n));
    out.resize(n);
    return out;
  }
  return in;
}

const char* compression_name(Compression c) {
  switch (c) {
    case Compression::zstd: return "zstd";
    case Compression::lz4: return "lz4";
    case Compression::none: return "";
  }
  return "";
}

}  // namespace

Compression parse_compression(const std::string& name) {
  if (name == "none" || name.empty()) return Compression::none;
  if (name == "zstd") return Compression::zstd;
  if (name == "lz4") return Compression::lz4;
  throw McapError("unknown MCAP compression '" + name + "' (none, zstd or lz4)");
}

// ------------------------------------------------------------------------------------------------
// Writer

McapWriter::McapWriter(const std::filesystem::path& path, Compression compression, std::size_t chunk_bytes)
    : path_(path),
      part_(path.string() + ".part"),
      out_(part_, std::ios::binary | std::ios::trunc),
      compression_(compression),
      chunk_bytes_(chunk_bytes) {
  if (!out_) throw McapError("cannot write the recording " + part_.string() + " (does its directory exist?)");
  std::string h;
  put_string(h, "ros2");
  put_string(h, "taugait");
  put(std::string(kMagic, kMagicSize) + record(header, h));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; close() is called explicitly where errors matter
  }
}

void McapWriter::put(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw McapError("writing the recording " + part_.string() + " failed (disk full?)");
  offset_ += static_cast<std::streamoff>(bytes.size());
}

std::uint16_t McapWriter::add_schema(const McapSchema& s) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_[id] = s;
  return id;
}

std::uint16_t McapWriter::add_channel(const McapChannel& ch) {
  if (ch.schema_id != 0 && !schemas_.count(ch.schema_id))
    throw McapError("channel '" + ch.topic + "' names schema " + std::to_string(ch.schema_id) +
                    ", which was never added");
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channels_[id] = ch;
  return id;
}

// A message's channel (and its schema) precede it in the data section: written into the chunk
// the first time the channel is used.
void McapWriter::ensure_in_chunk(std::uint16_t channel_id) {
  const McapChannel& ch = channels_.at(channel_id);
  if (ch.schema_id != 0 && !schema_written_[ch.schema_id]) {
    chunk_ += schema_record(ch.schema_id, schemas_.at(ch.schema_id));
    schema_written_[ch.schema_id] = true;
  }
  if (!channel_written_[channel_id]) {
    chunk_ += channel_record(channel_id, ch);
    channel_written_[channel_id] = true;
  }
}

void McapWriter::write(const McapMessage& m) {
  if (closed_) throw McapError("the recording " + path_.string() + " is closed");
  if (!channels_.count(m.channel_id)) throw McapError("message on unknown channel " + std::to_string(m.channel_id));
  ensure_in_chunk(m.channel_id);
  if (chunk_messages_.empty() || m.log_time < chunk_start_) chunk_start_ = m.log_time;
  chunk_end_ = std::max(chunk_end_, m.log_time);
  chunk_messages_[m.channel_id].emplace_back(m.log_time, chunk_.size());
  std::string c;
  put_int<std::uint16_t>(c, m.channel_id);
  put_int<std::uint32_t>(c, m.sequence);
  put_int<std::uint64_t>(c, m.log_time);
  put_int<std::uint64_t>(c, m.publish_time);
  c.append(reinterpret_cast<const char*>(m.data.data()), m.data.size());
  chunk_ += record(message, c);
  if (message_count_ == 0 || m.log_time < first_time_) first_time_ = m.log_time;
  last_time_ = std::max(last_time_, m.log_time);
  ++message_count_;
  ++per_channel_[m.channel_id];
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  const std::string packed = compress(compression_, chunk_);
  std::string c;
  put_int<std::uint64_t>(c, chunk_start_);
  put_int<std::uint64_t>(c, chunk_end_);
  put_int<std::uint64_t>(c, chunk_.size());
  put_int<std::uint32_t>(c, crc32_of(chunk_));
  put_string(c, compression_name(compression_));
  put_int<std::uint64_t>(c, packed.size());
  c += packed;
  ChunkIndex index{chunk_start_,  chunk_end_, static_cast<std::uint64_t>(offset_), 0, 0, packed.size(),
                   chunk_.size(), {}};
  const std::string chunk_rec = record(chunk, c);
  index.length = chunk_rec.size();
  put(chunk_rec);
  const auto index_start = offset_;
  for (const auto& [channel_id, entries] : chunk_messages_) {
    std::string m;
    put_int<std::uint16_t>(m, channel_id);
    put_int<std::uint32_t>(m, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, off] : entries) {
      put_int<std::uint64_t>(m, time);
      put_int<std::uint64_t>(m, off);
    }
    index.message_index_offsets[channel_id] = static_cast<std::uint64_t>(offset_);
    put(record(message_index, m));
  }
  index.message_index_length = static_cast<std::uint64_t>(offset_ - index_start);
  chunk_indexes_.push_back(index);
  uncompressed_total_ += chunk_.size();
  chunk_.clear();
  chunk_messages_.clear();
  chunk_start_ = chunk_end_ = 0;
  out_.flush();  // a crash loses at most the open chunk
}

void McapWriter::close() {
  if (closed_) return;
  flush_chunk();
  closed_ = true;
  std::string de;
  put_int<std::uint32_t>(de, 0);  // no data-section CRC (0 = not computed)
  put(record(data_end, de));

  // Summary: schemas, channels, statistics, chunk indexes; each group's place in the offsets.
  const auto summary_start = static_cast<std::uint64_t>(offset_);
  std::string summary;
  std::vector<std::tuple<Op, std::uint64_t, std::uint64_t>> groups;
  auto group = [&](Op op, const std::string& bytes) {
    if (bytes.empty()) return;
    groups.emplace_back(op, summary_start + summary.size(), bytes.size());
    summary += bytes;
  };
  std::string g;
  for (const auto& [id, s] : schemas_) g += schema_record(id, s);
  group(schema, g);
  g.clear();
  for (const auto& [id, ch] : channels_) g += channel_record(id, ch);
  group(channel, g);
  std::string st;
  put_int<std::uint64_t>(st, message_count_);
  put_int<std::uint16_t>(st, static_cast<std::uint16_t>(schemas_.size()));
  put_int<std::uint32_t>(st, static_cast<std::uint32_t>(channels_.size()));
  put_int<std::uint32_t>(st, 0);  // attachments
  put_int<std::uint32_t>(st, 0);  // metadata
  put_int<std::uint32_t>(st, static_cast<std::uint32_t>(chunk_indexes_.size()));
  put_int<std::uint64_t>(st, message_count_ ? first_time_ : 0);
  put_int<std::uint64_t>(st, message_count_ ? last_time_ : 0);
  std::string counts;
  for (const auto& [id, n] : per_channel_) {
    put_int<std::uint16_t>(counts, id);
    put_int<std::uint64_t>(counts, n);
  }
  put_int<std::uint32_t>(st, static_cast<std::uint32_t>(counts.size()));
  st += counts;
  group(statistics, record(statistics, st));
  g.clear();
  for (const auto& ci : chunk_indexes_) {
    std::string c;
    put_int<std::uint64_t>(c, ci.start_time);
    put_int<std::uint64_t>(c, ci.end_time);
    put_int<std::uint64_t>(c, ci.offset);
    put_int<std::uint64_t>(c, ci.length);
    std::string offsets;
    for (const auto& [id, off] : ci.message_index_offsets) {
      put_int<std::uint16_t>(offsets, id);
      put_int<std::uint64_t>(offsets, off);
    }
    put_int<std::uint32_t>(c, static_cast<std::uint32_t>(offsets.size()));
    c += offsets;
    put_int<std::uint64_t>(c, ci.message_index_length);
    put_string(c, compression_name(compression_));
    put_int<std::uint64_t>(c, ci.compressed);
    put_int<std::uint64_t>(c, ci.uncompressed);
    g += record(chunk_index, c);
  }
  group(chunk_index, g);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  std::string offsets;
  for (const auto& [op, start, length] : groups) {
    std::string c;
    c.push_back(static_cast<char>(op));
    put_int<std::uint64_t>(c, start);
    put_int<std::uint64_t>(c, length);
    offsets += record(summary_offset, c);
  }
  std::string f;
  put_int<std::uint64_t>(f, summary_start);
  put_int<std::uint64_t>(f, summary_offset_start);
  // The footer's CRC covers the summary, the summary offsets and the footer up to the CRC field.
  std::string footer_head;
  footer_head.push_back(static_cast<char>(footer));
  put_int<std::uint64_t>(footer_head, 20);
  footer_head += f;
  put_int<std::uint32_t>(f, crc32_of(summary + offsets + footer_head));
  put(summary + offsets + record(footer, f) + std::string(kMagic, kMagicSize));
  out_.close();
  if (!out_) throw McapError("closing the recording " + part_.string() + " failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(part_, path_, ec);
  if (ec)
    throw McapError("cannot move the finished recording " + part_.string() + " to " + path_.string() + ": " +
                    ec.message());
}

void McapWriter::abandon() {
  closed_ = true;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(part_, ec);
}

// ------------------------------------------------------------------------------------------------
// Reader

namespace {

struct Cursor {
  const std::string& bytes;
  std::size_t pos, end;
  const std::string& file;
  std::string what;  // "" in the file, "chunk at N" inside a chunk

  [[noreturn]] void fail(const std::string& why) const {
    throw McapError(file + ": " + why + " at byte " + std::to_string(pos) + (what.empty() ? "" : " of the " + what));
  }
  void need(std::size_t n) const {
    if (end - pos < n) {
      fail(what.empty() ? "truncated: a record needs " + std::to_string(n) + " bytes, the file has " +
                              std::to_string(end - pos) + " more"
                        : "corrupt: a record overruns its container by " + std::to_string(n - (end - pos)) + " bytes");
    }
  }
  template <class T>
  T get() {
    need(sizeof(T));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[pos + i])) << (8 * i);
    pos += sizeof(T);
    return static_cast<T>(v);
  }
  std::string str() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s = bytes.substr(pos, n);
    pos += n;
    return s;
  }
};

std::string decompress(const std::string& how, const std::string& in, std::uint64_t size, Cursor& at) {
  if (how.empty()) return in;
  std::string out(size, '\0');
  if (how == "zstd") {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
    if (ZSTD_isError(n) || n != size)
      at.fail(std::string("zstd chunk does not decompress: ") +
              (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "wrong size"));
    return out;
  }
  if (how == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION);
    std::size_t dst = out.size(), src = in.size();
    const std::size_t rc = LZ4F_decompress(ctx, out.data(), &dst, in.data(), &src, nullptr);
    LZ4F_freeDecompressionContext(ctx);
    if (LZ4F_isError(rc) || dst != size) at.fail("lz4 chunk does not decompress");
    return out;
  }
  at.fail("unknown chunk compression '" + how + "'");
}

// Schema, channel and message records (in the file or in a chunk) into `c`.
bool take_data_record(std::uint8_t op, Cursor& r, McapContents& c) {
  if (op == schema) {
    const auto id = r.get<std::uint16_t>();
    McapSchema s;
    s.name = r.str();
    s.encoding = r.str();
    s.data = r.str();
    c.schemas[id] = s;
  } else if (op == channel) {
    const auto id = r.get<std::uint16_t>();
    McapChannel ch;
    ch.schema_id = r.get<std::uint16_t>();
    ch.topic = r.str();
    ch.message_encoding = r.str();
    const auto map_len = r.get<std::uint32_t>();
    const std::size_t map_end = r.pos + map_len;
    while (r.pos < map_end) {
      std::string k = r.str();
      ch.metadata[k] = r.str();
    }
    c.channels[id] = ch;
  } else if (op == message) {
    McapMessage m;
    m.channel_id = r.get<std::uint16_t>();
    m.sequence = r.get<std::uint32_t>();
    m.log_time = r.get<std::uint64_t>();
    m.publish_time = r.get<std::uint64_t>();
    if (!c.channels.count(m.channel_id))
      r.fail("message on channel " + std::to_string(m.channel_id) + " before its channel record");
    m.data.assign(r.bytes.begin() + static_cast<std::ptrdiff_t>(r.pos),
                  r.bytes.begin() + static_cast<std::ptrdiff_t>(r.end));
    c.messages.push_back(std::move(m));
  } else {
    return false;
  }
  return true;
}

}  // namespace

namespace {

// One chunk record's body (the cursor spans it) into `c`: whole or not at all. McapError when the
// chunk claims more than kMaxChunkBytes, does not decompress, fails its CRC, or holds a broken record.
void read_chunk(Cursor& body, std::size_t record_start, McapContents& c, bool require_crc) {
  body.get<std::uint64_t>();
  body.get<std::uint64_t>();
  const auto size = body.get<std::uint64_t>();
  const auto crc = body.get<std::uint32_t>();
  const std::string how = body.str();
  const auto packed_len = body.get<std::uint64_t>();
  body.need(packed_len);
  if (how != "" && how != "zstd" && how != "lz4") body.fail("unknown chunk compression '" + how.substr(0, 16) + "'");
  // The claimed size is what gets allocated: bound it before believing it.
  if (size > kMaxChunkBytes)
    body.fail("a chunk claims " + std::to_string(size) + " bytes uncompressed, more than the " +
              std::to_string(kMaxChunkBytes >> 20) + " MiB a chunk may hold");
  if (how.empty() && size != packed_len) body.fail("an uncompressed chunk's sizes disagree");
  if (require_crc && crc == 0) body.fail("a chunk without a CRC");
  const std::string records = decompress(how, body.bytes.substr(body.pos, packed_len), size, body);
  if (crc != 0 && crc32_of(records) != crc) body.fail("chunk CRC mismatch (the chunk is corrupt)");
  Cursor inner{records, 0, records.size(), body.file, "chunk at byte " + std::to_string(record_start)};
  McapContents staged;
  staged.schemas = c.schemas;
  staged.channels = c.channels;
  while (inner.pos < inner.end) {
    const auto iop = inner.get<std::uint8_t>();
    const auto ilen = inner.get<std::uint64_t>();
    inner.need(ilen);
    Cursor rec{records, inner.pos, inner.pos + ilen, body.file, inner.what};
    take_data_record(iop, rec, staged);
    inner.pos += ilen;
  }
  c.schemas = staged.schemas;
  c.channels = staged.channels;
  for (auto& m : staged.messages) c.messages.push_back(std::move(m));
}

// The schemas and channels of the summary section, when the file still ends with an intact
// footer: a damaged chunk may have held the only other copy of a channel later chunks use.
void take_summary_channels(const std::string& bytes, const std::string& file, McapContents& c) {
  constexpr std::size_t kFooterRecord = 1 + 8 + 8 + 8 + 4;
  if (bytes.size() < 2 * kMagicSize + kFooterRecord) return;
  const std::size_t at = bytes.size() - kMagicSize - kFooterRecord;
  if (bytes.compare(bytes.size() - kMagicSize, kMagicSize, kMagic, kMagicSize) != 0 ||
      static_cast<std::uint8_t>(bytes[at]) != footer)
    return;
  try {
    Cursor f{bytes, at + 9, bytes.size() - kMagicSize, file, ""};
    const auto summary_start = f.get<std::uint64_t>();
    if (summary_start < kMagicSize || summary_start >= at) return;
    Cursor r{bytes, summary_start, at, file, ""};
    McapContents summary;
    while (r.pos < r.end) {
      const auto op = r.get<std::uint8_t>();
      const auto len = r.get<std::uint64_t>();
      r.need(len);
      Cursor body{bytes, r.pos, r.pos + len, file, ""};
      if (op == schema || op == channel) take_data_record(op, body, summary);
      r.pos += len;
    }
    c.schemas = summary.schemas;
    c.channels = summary.channels;
  } catch (const McapError&) {
    // A damaged summary adds nothing; the data section is read as it is.
  }
}

// Where the next chunk that reads whole (with a CRC) starts, at or after `from`; 0 when none.
std::size_t next_intact_chunk(const std::string& bytes, std::size_t from, const McapContents& c,
                              const std::string& file) {
  for (std::size_t q = from; q + 9 < bytes.size(); ++q) {
    if (static_cast<std::uint8_t>(bytes[q]) != chunk) continue;
    try {
      Cursor r{bytes, q + 1, bytes.size(), file, ""};
      const auto len = r.get<std::uint64_t>();
      r.need(len);
      Cursor body{bytes, r.pos, r.pos + len, file, ""};
      McapContents trial;
      trial.schemas = c.schemas;
      trial.channels = c.channels;
      read_chunk(body, q, trial, true);
      return q;
    } catch (const McapError&) {
    }
  }
  return 0;
}

}  // namespace

McapContents read_mcap(const std::filesystem::path& path, bool allow_incomplete) {
  std::string error;
  const std::string bytes = config::read_input_file(path, kMaxRecordingBytes, "the recording", error);
  if (!error.empty()) throw McapError(error);
  const std::string file = path.string();
  if (bytes.size() < kMagicSize || bytes.compare(0, kMagicSize, kMagic, kMagicSize) != 0)
    throw McapError(file + " is not an MCAP file (no MCAP magic at its start)");
  McapContents c;
  if (allow_incomplete) take_summary_channels(bytes, file, c);
  Cursor r{bytes, kMagicSize, bytes.size(), file, ""};
  c.readable_bytes = kMagicSize;
  bool in_summary = false;
  // Where the last record that was checked (the header, a chunk with its CRC) ends. Records after
  // it (message indexes, skipped unread) may have carried a damaged length that sent reading into
  // the middle of something: resynchronisation searches from here, not from where reading failed.
  std::size_t verified_end = kMagicSize;
  while (true) {
    const std::size_t record_start = r.pos;
    try {
      if (r.end - r.pos == kMagicSize && bytes.compare(r.pos, kMagicSize, kMagic, kMagicSize) == 0)
        r.fail("closing magic without a footer");
      if (r.pos == r.end) r.fail("the recording ends without a footer (truncated: was its writer killed?)");
      const auto op = r.get<std::uint8_t>();
      const auto len = r.get<std::uint64_t>();
      r.need(len);
      Cursor body{bytes, r.pos, r.pos + len, file, ""};
      if (op == footer) {
        r.pos += len;
        if (r.end - r.pos != kMagicSize || bytes.compare(r.pos, kMagicSize, kMagic, kMagicSize) != 0)
          r.fail("no closing magic after the footer");
        c.complete = c.problem.empty();
        c.readable_bytes = c.complete ? bytes.size() : c.readable_bytes + (in_summary ? 0 : len + 9);
        break;
      }
      if (op == header) {
        c.profile = body.str();
        c.library = body.str();
        verified_end = r.pos + len;
      } else if (op == chunk) {
        read_chunk(body, record_start, c, false);
        verified_end = r.pos + len;
      } else if (op == data_end) {
        in_summary = true;
      } else if (!in_summary) {
        take_data_record(op, body, c);  // unchunked records; indexes and others are skipped
      }
      r.pos += len;
      if (!in_summary) c.readable_bytes += r.pos - record_start;
    } catch (const McapError& e) {
      if (!allow_incomplete) throw;
      if (c.problem.empty()) c.problem = e.what();
      c.complete = false;
      if (in_summary) break;  // the data section is read; a broken summary loses nothing
      const std::size_t next = next_intact_chunk(bytes, verified_end, c, file);
      if (next == 0) break;
      c.skipped_bytes += next > record_start ? next - record_start : next - verified_end;
      ++c.damaged_regions;
      r.pos = next;
    }
  }
  return c;
}

}  // namespace taugait::recording
