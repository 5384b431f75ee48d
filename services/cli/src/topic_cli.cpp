#include <taugait/cli/topic_cli.hpp>

#include <iostream>

#include <taugait/topic/topic_commands.hpp>

namespace taugait::cli {

void add_topic_command(CLI::App& app, CommonOptions& common, int& status) {
  auto* topic = app.add_subcommand("topic", "Watch the DDS topics of a running system (like `ros2 topic`)");
  topic->require_subcommand(1);

  auto list = std::make_shared<topic::ListOptions>();
  auto* l = topic->add_subcommand("list", "Every discovered topic with its type, writers and readers");
  l->add_option("--wait", list->wait_s, "Seconds to listen to discovery")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 3600.0));
  l->callback([&, list] { status = topic::topic_list(common.dds, *list, std::cout); });

  auto echo = std::make_shared<topic::EchoOptions>();
  auto* e = topic->add_subcommand("echo", "Print each sample of a topic as a YAML (or JSON) document");
  e->add_option("topic", echo->topic, "Topic name, e.g. rt/taugait/joint_state")->required();
  e->add_option("-n,--count", echo->count, "Stop after this many samples (0 = never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  e->add_option("--timeout", echo->writer_timeout_s, "Seconds to wait for a writer (0 = forever)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  e->add_flag("--json", echo->json, "One JSON document per line");
  e->callback([&, echo] { status = topic::topic_echo(common.dds, *echo, std::cout); });

  auto hz = std::make_shared<topic::HzOptions>();
  auto* h = topic->add_subcommand("hz", "Print the publication rate, min/max period and jitter of a topic");
  h->add_option("topic", hz->topic, "Topic name")->required();
  h->add_option("-w,--window", hz->window, "Arrivals the statistics cover")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000000));
  h->add_option("-n,--reports", hz->reports, "Stop after this many one-second reports (0 = never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  h->add_option("--timeout", hz->writer_timeout_s, "Seconds to wait for a writer (0 = forever)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  h->callback([&, hz] { status = topic::topic_hz(common.dds, *hz, std::cout); });

  auto pub = std::make_shared<topic::PubOptions>();
  auto* p = topic->add_subcommand("pub", "Publish samples given as YAML/JSON field values");
  p->add_option("topic", pub->topic, "Topic name")->required();
  p->add_option("values", pub->values, "Field values, e.g. '{position: [0.1, 0, 0, 0, 0, 0, 0, 0, 0]}'")
      ->capture_default_str();
  p->add_option("-r,--rate", pub->rate_hz, "Samples per second")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 100000.0));
  p->add_option("-n,--count", pub->count, "Stop after this many samples (0 = never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  p->add_option("--wait-readers", pub->wait_readers, "Wait (up to 10 s) for this many readers first")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  p->callback([&, pub] { status = topic::topic_pub(common.dds, *pub, std::cout); });
}

}  // namespace taugait::cli
