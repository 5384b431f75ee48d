// Fuzz target: the Protocol 1.0 status and instruction decoders on arbitrary byte streams, fed in
// pieces of arbitrary size. Every packet they let through must be well formed: it re-encodes to a
// packet with a valid checksum that decodes to itself.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include <taugait/hardware/protocol1.hpp>

namespace p1 = taugait::hardware::protocol1;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte chooses the piece size, so split reads are explored too.
  const std::size_t piece = 1 + data[0] % 17;
  std::span<const std::uint8_t> stream(data + 1, size - 1);
  p1::StatusDecoder status;
  p1::InstructionDecoder instruction;
  for (std::size_t at = 0; at < stream.size(); at += piece) {
    const auto chunk = stream.subspan(at, std::min(piece, stream.size() - at));
    status.feed(chunk);
    instruction.feed(chunk);
    while (auto s = status.next()) {
      if (s->id > 0xFD || s->params.size() > 248 || s->error.bits >= 0x80) std::abort();
      p1::StatusDecoder again;
      again.feed(p1::status_packet(s->id, s->error.bits, s->params));
      const auto back = again.next();
      if (!back || !(*back == *s)) std::abort();
    }
    bool checksum_error = false;
    std::uint8_t bad_id = 0;
    while (auto i = instruction.next(&checksum_error, &bad_id)) {
      p1::InstructionDecoder again;
      again.feed(p1::instruction_packet(i->id, static_cast<p1::Instruction>(i->instruction), i->params));
      const auto back = again.next();
      if (!back || back->id != i->id || back->instruction != i->instruction || back->params != i->params) std::abort();
    }
  }
  return 0;
}
