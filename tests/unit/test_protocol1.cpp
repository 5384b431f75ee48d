// Dynamixel Protocol 1.0: the e-manual's test vectors, resynchronisation after garbage and split
// reads, bad checksums and lengths, every error bit by name.
#include <gtest/gtest.h>

#include <taugait/hardware/protocol1.hpp>

using namespace taugait::hardware::protocol1;

namespace {
Bytes hex(std::initializer_list<int> v) {
  Bytes b;
  for (int x : v) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}
}  // namespace

TEST(Protocol1, EManualInstructionVectors) {
  EXPECT_EQ(ping(1), hex({0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));
  EXPECT_EQ(read(1, 0x2B, 1), hex({0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC}));  // read temperature
  const std::uint8_t data[] = {0x64, 0xAA};
  EXPECT_EQ(write(1, 0x0C, data), hex({0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA, 0xDC}));
  const SyncEntry entries[] = {{0, hex({0x10, 0x00, 0x50, 0x01})}, {1, hex({0x20, 0x02, 0x60, 0x03})}};
  EXPECT_EQ(sync_write(0x1E, 4, entries), hex({0xFF, 0xFF, 0xFE, 0x0E, 0x83, 0x1E, 0x04, 0x00, 0x10, 0x00, 0x50, 0x01,
                                               0x01, 0x20, 0x02, 0x60, 0x03, 0x67}));
}

TEST(Protocol1, EManualStatusVectors) {
  StatusDecoder d;
  d.feed(hex({0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));  // ping reply
  auto p = d.next();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->id, 1);
  EXPECT_FALSE(p->error.any());
  EXPECT_TRUE(p->params.empty());
  d.feed(hex({0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB}));  // temperature 32 degrees
  p = d.next();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->params, hex({0x20}));
  d.feed(hex({0xFF, 0xFF, 0x01, 0x02, 0x24, 0xD8}));  // overload + overheating
  p = d.next();
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->error.overload());
  EXPECT_TRUE(p->error.overheating());
  EXPECT_FALSE(p->error.range());
  EXPECT_EQ(p->error.describe(), "overheating, overload");
  EXPECT_FALSE(d.next());
}

TEST(Protocol1, ResynchronisesAfterGarbageAndSplitReads) {
  StatusDecoder d;
  const Bytes good = status_packet(3, 0, hex({0x00, 0x02}));
  Bytes stream = hex({0x12, 0xFF, 0x00, 0xFF, 0x34});  // garbage, including lone FFs
  stream.insert(stream.end(), good.begin(), good.end());
  stream.insert(stream.end(), {0xFF, 0xFF, 0xFF});  // a stray extra FF before the next header
  const Bytes second = status_packet(4, 0x08, hex({0x01}));
  stream.insert(stream.end(), second.begin() + 2, second.end());
  // One byte at a time: packets must come out whole.
  std::vector<StatusPacket> got;
  for (auto b : stream) {
    d.feed(std::span<const std::uint8_t>(&b, 1));
    while (auto p = d.next()) got.push_back(*p);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].id, 3);
  EXPECT_EQ(got[0].params, hex({0x00, 0x02}));
  EXPECT_EQ(got[1].id, 4);
  EXPECT_TRUE(got[1].error.range());
  EXPECT_GT(d.skipped_bytes(), 0u);
}

TEST(Protocol1, BadChecksumsAndLengthsAreDroppedAndCounted) {
  StatusDecoder d;
  Bytes bad = status_packet(1, 0, hex({0x05}));
  bad.back() ^= 0x01;
  d.feed(bad);
  const Bytes impossible = hex({0xFF, 0xFF, 0x01, 0xFF, 0x00});  // LEN 255 > 250
  d.feed(impossible);
  const Bytes good = status_packet(2, 0, {});
  d.feed(good);
  auto p = d.next();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->id, 2);
  EXPECT_EQ(d.bad_checksums(), 1u);
  EXPECT_EQ(d.bad_packets(), 1u);
}

TEST(Protocol1, EveryErrorBitIsNamed) {
  for (int b = 0; b < 7; ++b) {
    ErrorFlags e{static_cast<std::uint8_t>(1u << b)};
    const bool flags[] = {e.input_voltage(), e.angle_limit(), e.overheating(), e.range(),
                          e.checksum(),      e.overload(),    e.instruction()};
    for (int k = 0; k < 7; ++k) EXPECT_EQ(flags[k], k == b) << "bit " << b;
    EXPECT_NE(e.describe(), "none");
  }
  EXPECT_EQ(ErrorFlags{0}.describe(), "none");
  EXPECT_EQ(ErrorFlags{0x7F}.describe(),
            "input voltage, angle limit, overheating, range, checksum, overload, instruction");
}

TEST(Protocol1, InstructionsDecodeForTheVirtualBus) {
  InstructionDecoder d;
  const Bytes r = read(7, 36, 8);
  d.feed(r);
  auto p = d.next();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->id, 7);
  EXPECT_EQ(p->instruction, 0x02);
  EXPECT_EQ(p->params, hex({36, 8}));
  Bytes corrupt = ping(2);
  corrupt.back() ^= 0xFF;
  d.feed(corrupt);
  bool checksum_error = false;
  EXPECT_FALSE(d.next(&checksum_error));
  EXPECT_TRUE(checksum_error);
}
