#include <taugait/hardware/protocol1.hpp>

#include <algorithm>

namespace taugait::hardware::protocol1 {

std::string ErrorFlags::describe() const {
  static const char* names[] = {"input voltage", "angle limit", "overheating", "range",
                                "checksum",      "overload",    "instruction"};
  std::string out;
  for (int b = 0; b < 7; ++b) {
    if (bits & (1u << b)) out += (out.empty() ? "" : ", ") + std::string(names[b]);
  }
  return out.empty() ? "none" : out;
}

std::uint8_t checksum(std::span<const std::uint8_t> bytes) {
  unsigned sum = 0;
  for (auto b : bytes) sum += b;
  return static_cast<std::uint8_t>(~sum & 0xFF);
}

namespace {
Bytes frame(std::uint8_t id, std::uint8_t third, std::span<const std::uint8_t> params) {
  // Built byte by byte: GCC 12 at -O3 warns falsely (array-bounds) on insert() here.
  Bytes p;
  p.reserve(params.size() + 6);
  p.push_back(0xFF);
  p.push_back(0xFF);
  p.push_back(id);
  p.push_back(static_cast<std::uint8_t>(params.size() + 2));
  p.push_back(third);
  for (auto b : params) p.push_back(b);
  p.push_back(checksum(std::span<const std::uint8_t>(p).subspan(2)));
  return p;
}

// Finds a complete, well-formed frame at the front of `buf` (after dropping garbage); returns its
// length, 0 if more bytes are needed, or -1 when the candidate was dropped (call again).
template <class OnBad>
long frame_at_front(Bytes& buf, std::size_t& skipped, OnBad on_bad, bool* bad_sum, std::uint8_t max_third,
                    std::uint8_t max_id, std::uint8_t* bad_id = nullptr) {
  // Drop bytes until FF FF starts the buffer.
  std::size_t start = 0;
  while (start + 1 < buf.size() && !(buf[start] == 0xFF && buf[start + 1] == 0xFF)) ++start;
  if (start + 1 >= buf.size()) {
    // Keep a trailing FF: it may be half a header.
    const std::size_t keep = !buf.empty() && buf.back() == 0xFF ? 1 : 0;
    skipped += buf.size() - keep;
    buf.erase(buf.begin(), buf.end() - static_cast<long>(keep));
    return 0;
  }
  skipped += start;
  buf.erase(buf.begin(), buf.begin() + static_cast<long>(start));
  // A third FF is not an id (ids stop at 0xFE): slide by one.
  if (buf.size() >= 3 && buf[2] == 0xFF) {
    buf.erase(buf.begin());
    ++skipped;
    return -1;
  }
  if (buf.size() < 5) return 0;
  const std::uint8_t id = buf[2], len = buf[3], third = buf[4];
  if (id > max_id || len < 2 || len > 250 || third > max_third) {
    on_bad(false);
    buf.erase(buf.begin(), buf.begin() + 2);  // resynchronise on the next FF FF
    return -1;
  }
  const std::size_t total = 4 + static_cast<std::size_t>(len);
  if (buf.size() < total) return 0;
  const std::uint8_t sum = checksum(std::span<const std::uint8_t>(buf).subspan(2, total - 3));
  if (sum != buf[total - 1]) {
    on_bad(true);
    if (bad_sum) *bad_sum = true;
    if (bad_id) *bad_id = id;
    buf.erase(buf.begin(), buf.begin() + 2);
    return -1;
  }
  return static_cast<long>(total);
}
}  // namespace

Bytes instruction_packet(std::uint8_t id, Instruction inst, std::span<const std::uint8_t> params) {
  return frame(id, static_cast<std::uint8_t>(inst), params);
}
Bytes status_packet(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params) {
  return frame(id, error, params);
}

Bytes ping(std::uint8_t id) {
  return instruction_packet(id, Instruction::ping);
}
Bytes read(std::uint8_t id, std::uint8_t address, std::uint8_t length) {
  const std::uint8_t p[] = {address, length};
  return instruction_packet(id, Instruction::read, p);
}
Bytes write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data) {
  Bytes p{address};
  p.insert(p.end(), data.begin(), data.end());
  return instruction_packet(id, Instruction::write, p);
}
Bytes reg_write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data) {
  Bytes p{address};
  p.insert(p.end(), data.begin(), data.end());
  return instruction_packet(id, Instruction::reg_write, p);
}
Bytes action(std::uint8_t id) {
  return instruction_packet(id, Instruction::action);
}
Bytes reset(std::uint8_t id) {
  return instruction_packet(id, Instruction::reset);
}

Bytes sync_write(std::uint8_t address, std::uint8_t length, std::span<const SyncEntry> entries) {
  Bytes p{address, length};
  for (const auto& e : entries) {
    p.push_back(e.id);
    Bytes d = e.data;
    d.resize(length, 0);
    p.insert(p.end(), d.begin(), d.end());
  }
  return instruction_packet(kBroadcastId, Instruction::sync_write, p);
}

void StatusDecoder::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}
void StatusDecoder::clear() {
  buffer_.clear();
}

std::optional<StatusPacket> StatusDecoder::next() {
  for (;;) {
    const long n = frame_at_front(
        buffer_, skipped_, [this](bool sum) { ++(sum ? bad_checksums_ : bad_packets_); }, nullptr, 0x7F, kMaxServoId);
    if (n == 0) return std::nullopt;
    if (n < 0) continue;
    StatusPacket p;
    p.id = buffer_[2];
    p.error.bits = buffer_[4];
    p.params.assign(buffer_.begin() + 5, buffer_.begin() + n - 1);
    buffer_.erase(buffer_.begin(), buffer_.begin() + n);
    return p;
  }
}

void InstructionDecoder::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<InstructionPacket> InstructionDecoder::next(bool* checksum_error, std::uint8_t* bad_id) {
  std::size_t skipped = 0;
  for (;;) {
    const long n = frame_at_front(
        buffer_, skipped, [](bool) {}, checksum_error, 0xFF, kBroadcastId, bad_id);
    if (n == 0) return std::nullopt;
    if (n < 0) continue;
    InstructionPacket p;
    p.id = buffer_[2];
    p.instruction = buffer_[4];
    p.params.assign(buffer_.begin() + 5, buffer_.begin() + n - 1);
    buffer_.erase(buffer_.begin(), buffer_.begin() + n);
    return p;
  }
}

}  // namespace taugait::hardware::protocol1
