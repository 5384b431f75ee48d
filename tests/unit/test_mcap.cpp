// The MCAP writer and reader: what is written reads back (every compression, many chunks), a
// file cut anywhere is refused, or read up to its last whole chunk on request, and a corrupt
// chunk is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <taugait/recording/mcap.hpp>
#include <taugait/recording/ros2msg_schemas.hpp>

namespace rec = taugait::recording;

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

// Two channels, `n` messages alternating between them, payloads of growing size.
void write_sample(const std::filesystem::path& path, rec::Compression c, int n, std::size_t chunk_bytes) {
  rec::McapWriter w(path, c, chunk_bytes);
  const auto s = w.add_schema({"taugait/msg/JointState", "ros2msg", "int32 stamp_sec\n"});
  const auto a = w.add_channel({s, "rt/a", "cdr", {{"dds.type", "A_"}}});
  const auto b = w.add_channel({s, "rt/b", "cdr", {}});
  for (int i = 0; i < n; ++i) {
    rec::McapMessage m{i % 2 ? b : a, static_cast<std::uint32_t>(i), 1000u + static_cast<std::uint64_t>(i) * 10, 7, {}};
    m.data.assign(4 + static_cast<std::size_t>(i % 50), static_cast<std::uint8_t>(i));
    w.write(m);
  }
  w.close();
}

}  // namespace

TEST(Mcap, WhatIsWrittenReadsBackWithEveryCompression) {
  for (const auto* name : {"none", "zstd", "lz4"}) {
    const auto path = temp(std::string("roundtrip-") + name + ".mcap");
    write_sample(path, rec::parse_compression(name), 500, 2048);
    const auto c = rec::read_mcap(path);
    EXPECT_TRUE(c.complete) << name;
    EXPECT_EQ(c.profile, "ros2");
    ASSERT_EQ(c.schemas.size(), 1u);
    EXPECT_EQ(c.schemas.at(1).name, "taugait/msg/JointState");
    ASSERT_EQ(c.channels.size(), 2u);
    EXPECT_EQ(c.channels.at(0).topic, "rt/a");
    EXPECT_EQ(c.channels.at(0).metadata.at("dds.type"), "A_");
    ASSERT_EQ(c.messages.size(), 500u) << name;
    for (int i = 0; i < 500; ++i) {
      const auto& m = c.messages[static_cast<std::size_t>(i)];
      EXPECT_EQ(m.channel_id, i % 2 ? 1 : 0);
      EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(i));
      EXPECT_EQ(m.log_time, 1000u + static_cast<std::uint64_t>(i) * 10);
      EXPECT_EQ(m.publish_time, 7u);
      EXPECT_EQ(m.data, std::vector<std::uint8_t>(4 + static_cast<std::size_t>(i % 50), static_cast<std::uint8_t>(i)));
    }
  }
}

TEST(Mcap, CompressionShrinksRepetitiveChunks) {
  write_sample(temp("plain.mcap"), rec::Compression::none, 2000, 1 << 16);
  write_sample(temp("packed.mcap"), rec::Compression::zstd, 2000, 1 << 16);
  // The message indexes after each chunk stay uncompressed (16 bytes a message), so not 1:10.
  EXPECT_LT(std::filesystem::file_size(temp("packed.mcap")) * 2, std::filesystem::file_size(temp("plain.mcap")));
}

TEST(Mcap, AFileCutAnywhereIsRefusedOrReadUpToItsLastWholeChunk) {
  const auto path = temp("whole.mcap");
  write_sample(path, rec::Compression::zstd, 300, 1024);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto whole = rec::read_mcap(path);
  std::size_t previous = 0;
  for (std::size_t cut = 8; cut < bytes.size(); cut += 37) {
    const auto cut_path = temp("cut.mcap");
    std::ofstream(cut_path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(cut));
    EXPECT_THROW(rec::read_mcap(cut_path), rec::McapError) << "cut at " << cut;
    const auto part = rec::read_mcap(cut_path, true);
    EXPECT_FALSE(part.complete);
    EXPECT_FALSE(part.problem.empty());
    EXPECT_LE(part.readable_bytes, cut);
    // A prefix of the whole file's messages, never fewer than from a shorter cut.
    ASSERT_LE(part.messages.size(), whole.messages.size());
    EXPECT_GE(part.messages.size(), previous);
    previous = part.messages.size();
    for (std::size_t i = 0; i < part.messages.size(); ++i) EXPECT_EQ(part.messages[i].data, whole.messages[i].data);
  }
  EXPECT_GT(previous, 200u) << "a late cut keeps most chunks";
}

TEST(Mcap, ACorruptChunkIsNamed) {
  const auto path = temp("corrupt.mcap");
  write_sample(path, rec::Compression::none, 50, 1 << 20);
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
  f.seekp(200);  // inside the first chunk's records
  f.put('\x7f');
  f.close();
  EXPECT_THAT([&] { rec::read_mcap(path); },
              ThrowsMessage<rec::McapError>(AllOf(HasSubstr("CRC"), HasSubstr(path.string()))))
      << "a corrupt chunk was read";
}

TEST(Mcap, NotMcapIsRefused) {
  const auto path = temp("not.mcap");
  std::ofstream(path) << "hello";
  EXPECT_THROW(rec::read_mcap(path), rec::McapError);
  EXPECT_THROW(rec::parse_compression("gzip"), rec::McapError);
}

TEST(Ros2msgSchemas, CarryEveryUsedTypeAsASection) {
  EXPECT_EQ(rec::ros_type_name("taugait::msg::dds_::JointState_"), "taugait/msg/JointState");
  EXPECT_FALSE(rec::ros_type_name("JointState").has_value());
  const auto js = rec::ros2msg_schema("taugait::msg::dds_::JointState_");
  ASSERT_TRUE(js.has_value());
  EXPECT_EQ(js->encoding, "ros2msg");
  EXPECT_NE(js->data.find("float64[<=32] position"), std::string::npos);
  EXPECT_EQ(js->data.find("MSG:"), std::string::npos) << "JointState uses no other type";
  const auto champion = rec::ros2msg_schema("taugait::msg::dds_::Champion_");
  ASSERT_TRUE(champion.has_value());
  for (const auto* dep : {"MSG: taugait/Genome", "MSG: taugait/NodeGene", "MSG: taugait/ConnectionGene"}) {
    EXPECT_NE(champion->data.find(dep), std::string::npos) << dep;
  }
  const auto ros = rec::ros2msg_schema("sensor_msgs::msg::dds_::JointState_");
  ASSERT_TRUE(ros.has_value());
  EXPECT_NE(ros->data.find("MSG: std_msgs/Header"), std::string::npos);
  EXPECT_NE(ros->data.find("MSG: builtin_interfaces/Time"), std::string::npos);
  EXPECT_FALSE(rec::ros2msg_schema("nav_msgs::msg::dds_::Odometry_").has_value());
}

TEST(Ros2msgSchemas, TheFiveLegEvaluationResultIsRetiredAndTodaysIsNot) {
  const auto today = rec::ros2msg_schema("taugait::msg::dds_::EvaluationResult_");
  ASSERT_TRUE(today.has_value());
  EXPECT_NE(today->data.find("float64[<=32] leg_frequency"), std::string::npos);
  EXPECT_FALSE(rec::retired_schema(*today).has_value());
  rec::McapSchema old = *today;
  old.data.replace(old.data.find("float64[<=32] leg_frequency"), 27, "float64[5] leg_frequency");
  const auto why = rec::retired_schema(old);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("five-leg form"), std::string::npos) << *why;
}

namespace {
std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void put_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}
// Where the k-th chunk record (from 1) starts, walking the data section's records.
std::size_t chunk_at(const std::string& bytes, int k) {
  std::size_t pos = 8;
  for (int seen = 0; pos + 9 <= bytes.size();) {
    std::uint64_t len = 0;
    for (int i = 0; i < 8; ++i)
      len |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[pos + 1 + i])) << (8 * i);
    if (bytes[pos] == 0x06 && ++seen == k) return pos;
    pos += 9 + len;
  }
  return 0;
}
}  // namespace

TEST(Mcap, RecoveryGoesOnAfterADamagedChunkAndKeepsEveryIntactOne) {
  const auto path = temp("damaged.mcap");
  write_sample(path, rec::Compression::zstd, 400, 1024);
  const auto whole = rec::read_mcap(path);
  const std::string bytes = file_bytes(path);
  const std::size_t second = chunk_at(bytes, 2), third = chunk_at(bytes, 3);
  ASSERT_GT(second, 0u);
  ASSERT_GT(third, second);
  ASSERT_GT(chunk_at(bytes, 15), 0u) << "enough chunks for the test";
  std::uint64_t len = 0;
  for (int i = 0; i < 8; ++i)
    len |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[second + 1 + i])) << (8 * i);
  // One flipped bit inside chunk 2's compressed records, then one in the length of the message
  // index after it (which sends a reader into the middle of chunk 4 or beyond).
  for (const std::size_t at : {second + 9 + len / 2, second + 9 + len + 1}) {
    std::string damaged = bytes;
    damaged[at] ^= 0x10;
    put_bytes(temp("flipped.mcap"), damaged);
    EXPECT_THROW(rec::read_mcap(temp("flipped.mcap")), rec::McapError);
    const auto part = rec::read_mcap(temp("flipped.mcap"), true);
    EXPECT_FALSE(part.complete);
    EXPECT_EQ(part.damaged_regions, 1u) << at;
    EXPECT_NE(part.problem.find("flipped.mcap"), std::string::npos) << part.problem;
    // Every message but chunk 2's (when the chunk itself is damaged), in file order.
    const std::size_t lost = whole.messages.size() - part.messages.size();
    if (at < second + 9 + len) {
      EXPECT_GT(lost, 0u);
      EXPECT_LT(lost, whole.messages.size() / 10) << "only one chunk's worth is lost";
    } else {
      EXPECT_EQ(lost, 0u) << "a damaged index loses no message";
    }
    std::size_t i = 0, j = 0;
    while (j < part.messages.size() && whole.messages[i].sequence == part.messages[j].sequence) ++i, ++j;
    i += lost;
    for (; j < part.messages.size(); ++i, ++j) ASSERT_EQ(part.messages[j].sequence, whole.messages[i].sequence);
    EXPECT_EQ(part.channels.size(), 2u);
  }
}

TEST(Mcap, AChunkClaimingAHugeSizeIsRefusedWithoutAllocatingIt) {
  const auto path = temp("claims.mcap");
  write_sample(path, rec::Compression::zstd, 50, 1 << 20);
  std::string bytes = file_bytes(path);
  const std::size_t first = chunk_at(bytes, 1);
  ASSERT_GT(first, 0u);
  for (const std::uint64_t claim : {std::uint64_t{6} << 30, std::uint64_t{1} << 40}) {
    for (int i = 0; i < 8; ++i) bytes[first + 9 + 16 + i] = static_cast<char>((claim >> (8 * i)) & 0xff);
    put_bytes(temp("claims-bad.mcap"), bytes);
    EXPECT_THAT([&] { rec::read_mcap(temp("claims-bad.mcap")); },
                ThrowsMessage<rec::McapError>(HasSubstr("bytes uncompressed, more than the 256 MiB a chunk may hold")))
        << "a chunk of " << claim << " bytes was believed";
    EXPECT_FALSE(rec::read_mcap(temp("claims-bad.mcap"), true).complete);
  }
  EXPECT_THROW(rec::read_mcap("/dev/zero"), rec::McapError);
}

TEST(Mcap, AFinishedRecordingReplacesTheFileOnlyWhenClosedAndAnAbandonedOneNever) {
  const auto path = temp("replace.mcap");
  write_sample(path, rec::Compression::none, 10, 1 << 20);
  const std::string good = file_bytes(path);
  {
    rec::McapWriter w(path, rec::Compression::none);
    EXPECT_TRUE(std::filesystem::exists(temp("replace.mcap.part")));
    EXPECT_EQ(file_bytes(path), good) << "the old file stays until the new one is finished";
    w.abandon();
  }
  EXPECT_EQ(file_bytes(path), good);
  EXPECT_FALSE(std::filesystem::exists(temp("replace.mcap.part")));
  write_sample(path, rec::Compression::zstd, 20, 1 << 20);
  EXPECT_EQ(rec::read_mcap(path).messages.size(), 20u);
  EXPECT_FALSE(std::filesystem::exists(temp("replace.mcap.part")));
}
