// The MCAP writer and reader: what is written reads back (every compression, many chunks), a
// file cut anywhere is refused, or read up to its last whole chunk on request, and a corrupt
// chunk is named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <taugait/recording/mcap.hpp>
#include <taugait/recording/ros2msg_schemas.hpp>

namespace rec = taugait::recording;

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
  try {
    rec::read_mcap(path);
    FAIL() << "a corrupt chunk was read";
  } catch (const rec::McapError& e) {
    EXPECT_NE(std::string(e.what()).find("CRC"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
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
  EXPECT_NE(js->data.find("float64[9] position"), std::string::npos);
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
