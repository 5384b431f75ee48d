#include <taugait/cli/recording_cli.hpp>

#include <iostream>

#include <taugait/topic/recording_commands.hpp>

namespace taugait::cli {

void add_recording_commands(CLI::App& app, CommonOptions& common, int& status) {
  auto rec = std::make_shared<topic::RecordOptions>();
  auto recover = std::make_shared<std::string>();
  auto* r = app.add_subcommand("record", "Record DDS topics to an MCAP file (ros2msg schemas, CDR messages)");
  r->add_option("topics", rec->topics,
                "Topics to record [default: every topic with a ROS 2 type name: taugait's and the ROS mirrors]");
  r->add_option("-o,--output", rec->output, "The .mcap file to write")->required();
  r->add_option("--compression", rec->compression, "Chunk compression")
      ->check(CLI::IsMember({"none", "zstd", "lz4"}))
      ->capture_default_str();
  r->add_option("--duration", rec->duration_s, "Stop after this many seconds (0 = until interrupted)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  r->add_option("--chunk-bytes", rec->chunk_bytes, "Uncompressed bytes per chunk (what a crash can lose at most)")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 30))
      ->capture_default_str();
  r->add_option("--recover", *recover,
                "Instead of recording: save the readable part of a broken or truncated recording to --output")
      ->check(CLI::ExistingFile);
  r->callback([&, rec, recover] {
    status = recover->empty() ? topic::topic_record(common.dds, *rec, std::cout)
                              : topic::recording_recover(*recover, rec->output, std::cout);
  });

  auto play = std::make_shared<topic::PlayOptions>();
  auto* p = app.add_subcommand("play", "Publish an MCAP recording's messages again, at their recorded times");
  p->add_option("file", play->input, "The .mcap file")->required()->check(CLI::ExistingFile);
  p->add_option("--rate", play->rate, "Speed factor (2 = twice as fast)")
      ->check(CLI::Range(topic::kMinPlayRate, topic::kMaxPlayRate))
      ->capture_default_str();
  p->add_flag("--loop", play->loop, "Start again at the end, until interrupted");
  p->add_option("--wait-readers", play->wait_readers_s,
                "Seconds to wait for every topic to have a reader before the first message")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  p->callback([&, play] { status = topic::topic_play(common.dds, *play, std::cout); });
}

}  // namespace taugait::cli
