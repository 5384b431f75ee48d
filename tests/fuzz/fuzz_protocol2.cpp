// Fuzz target: the Protocol 2.0 packet and status decoders on arbitrary byte streams, fed in
// pieces of arbitrary size. Every packet they let through must be well formed: it re-encodes
// (stuffing and CRC included) to a packet that decodes to itself. The same bytes, cut into
// instructions with valid CRCs (id, instruction, parameter count, parameters), drive the X-series
// virtual bus: whatever it answers must be whole, well-formed status packets.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include <taugait/hardware/protocol2.hpp>
#include <taugait/hardware/virtual_x_bus.hpp>

namespace p2 = taugait::hardware::protocol2;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte chooses the piece size, so split reads are explored too.
  const std::size_t piece = 1 + data[0] % 17;
  std::span<const std::uint8_t> stream(data + 1, size - 1);
  p2::StatusDecoder status;
  p2::PacketDecoder packets;
  for (std::size_t at = 0; at < stream.size(); at += piece) {
    const auto chunk = stream.subspan(at, std::min(piece, stream.size() - at));
    status.feed(chunk);
    packets.feed(chunk);
    while (auto s = status.next()) {
      if (s->id > p2::kMaxServoId || s->params.size() + 4 > p2::kMaxLength) std::abort();
      p2::StatusDecoder again;
      again.feed(p2::status_packet(s->id, s->error.bits, s->params));
      const auto back = again.next();
      if (!back || !(*back == *s)) std::abort();
    }
    while (auto p = packets.next()) {
      if (p->id > p2::kBroadcastId) std::abort();
      p2::PacketDecoder again;
      again.feed(p2::instruction_packet(p->id, static_cast<p2::Instruction>(p->instruction), p->params));
      const auto back = again.next();
      if (!back || back->id != p->id || back->instruction != p->instruction || back->params != p->params) std::abort();
    }
  }
  taugait::hardware::VirtualXBus bus(taugait::robot::servo_model("XM430-W350"), {0, 1, 2, 3});
  for (std::size_t at = 0; at + 3 <= stream.size();) {
    const auto id = static_cast<std::uint8_t>(stream[at] % 5 == 4 ? p2::kBroadcastId : stream[at] % 5);
    const auto inst = static_cast<p2::Instruction>(stream[at + 1]);
    const std::size_t n = std::min<std::size_t>(stream[at + 2] % 32, stream.size() - at - 3);
    const auto params = stream.subspan(at + 3, n);
    at += 3 + n;
    const auto out = bus.receive(p2::instruction_packet(id, inst, params));
    bus.advance(0.001);
    p2::StatusDecoder replies;
    replies.feed(out);
    std::size_t bytes = 0;
    while (auto r = replies.next()) {
      if (r->id > p2::kMaxServoId) std::abort();  // a servo may have been renumbered
      bytes += p2::status_packet(r->id, r->error.bits, r->params).size();
    }
    if (bytes != out.size() || replies.bad_crcs() != 0) std::abort();
  }
  return 0;
}
