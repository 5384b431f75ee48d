// Every IDL type through a real writer and reader (two participants, the topic's own QoS):
// every value comes back, arrays and sequences included.
#include <gtest/gtest.h>

#include <thread>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/msg/topics.hpp>

namespace msg = taugait::msg;
namespace tdds = taugait::dds;
using namespace std::chrono_literals;

namespace {

msg::Genome genome(unsigned seed) {
  msg::Genome g;
  g.id(1000 + seed);
  g.method("tau-hyperneat");
  g.num_inputs(5);
  g.num_outputs(4);
  for (unsigned i = 0; i < 10; ++i) {
    msg::NodeGene n;
    n.id(i);
    n.kind(i < 5 ? msg::NODE_INPUT : (i < 9 ? msg::NODE_OUTPUT : msg::NODE_HIDDEN));
    n.activation(i % 3 ? "gaussian" : "sigmoid");
    g.nodes().push_back(n);
  }
  for (unsigned i = 0; i < 21; ++i) {
    msg::ConnectionGene c;
    c.innovation(i + seed);
    c.source(i % 5);
    c.target(5 + i % 5);
    c.weight(std::ldexp(static_cast<double>(i) - 10.5, -3) + 1e-13 * seed);
    c.enabled(i % 4 != 0);
    g.connections().push_back(c);
  }
  return g;
}

template <class T>
T make();

template <>
msg::JointCommand make() {
  msg::JointCommand c;
  c.stamp_sec(-5);
  c.stamp_nanosec(999999999);
  c.seq(18446744073709551615ull);
  for (int i = 0; i < 9; ++i) c.position()[i] = -1.0471975511965976 + 0.26 * i;
  c.has_speed(true);
  for (int i = 0; i < 9; ++i) c.speed()[i] = 0.111 * (i + 1);
  c.source("controller");
  return c;
}
template <>
msg::JointState make() {
  msg::JointState s;
  s.stamp_sec(1);
  s.stamp_nanosec(2);
  s.seq(3);
  s.command_seq(4);
  for (int i = 0; i < 9; ++i) {
    s.position()[i] = 0.1 * i;
    s.velocity()[i] = -0.2 * i;
    s.load()[i] = 0.05 * i;
    s.temperature()[i] = 30.0 + i;
    s.voltage()[i] = 11.1 + 0.1 * i;
    s.error_flags()[i] = static_cast<std::uint16_t>(1u << i);
  }
  s.rejected_commands(7);
  s.source("sim");
  return s;
}
template <>
msg::Odometry make() {
  msg::Odometry o;
  o.seq(9);
  o.sim_time(5.99375);
  o.position({0.5, -0.25, 0.08});
  o.orientation({0.0, 0.0, 0.38268343236508978, 0.92387953251128674});
  o.linear_velocity({0.1, 0.2, 0.3});
  o.angular_velocity({-0.1, -0.2, -0.3});
  o.source("sim");
  return o;
}
template <>
msg::Genome make() {
  return genome(1);
}
template <>
msg::EvaluationRequest make() {
  msg::EvaluationRequest r;
  r.run_id("run-2026-12-13");
  r.generation(17);
  r.request_id(1717);
  r.worker_id("worker-b");
  r.genome(genome(2));
  r.trial_duration(6.0);
  r.control_rate(160.0);
  r.seed(0xdeadbeefcafef00dull);
  r.record_signals(true);
  return r;
}
template <>
msg::EvaluationResult make() {
  msg::EvaluationResult r;
  r.run_id("run");
  r.generation(3);
  r.request_id(33);
  r.genome_id(333);
  r.worker_id("w");
  r.fitness(4.5);
  r.fitness_distance(4.5);
  r.fitness_frequency(9.25);
  r.distance(0.61);
  r.leg_frequency({1.1, 1.2, 1.3, 1.4, 0.5});
  r.fell(true);
  r.wall_time(0.0375);
  r.error("");
  return r;
}
template <>
msg::WorkerStatus make() {
  msg::WorkerStatus w;
  w.worker_id("worker-a");
  w.host("hostA");
  w.capacity(2);
  w.busy(1);
  w.completed(12345);
  return w;
}
template <>
msg::RunProgress make() {
  msg::RunProgress p;
  p.run_id("run");
  p.method("hyperneat");
  p.generation(50);
  p.generations(100);
  p.population(100);
  p.best_fitness(9.5);
  p.mean_fitness(5.0);
  p.stddev_fitness(2.25);
  p.best_fitness_ever(10.0);
  p.species(3);
  p.evaluations_per_second(312.5);
  p.elapsed(16.0);
  p.eta(16.0);
  return p;
}
template <>
msg::Champion make() {
  msg::Champion c;
  c.run_id("run");
  c.generation(99);
  c.fitness(10);
  c.fitness_distance(10);
  c.fitness_frequency(10);
  c.distance(1.25);
  c.genome(genome(3));
  return c;
}

template <class T>
struct Case {
  using Type = T;
};

template <class C>
class RoundTrip : public ::testing::Test {};

using Types = ::testing::Types<msg::JointCommand, msg::JointState, msg::Odometry, msg::Genome, msg::EvaluationRequest,
                               msg::EvaluationResult, msg::WorkerStatus, msg::RunProgress, msg::Champion>;
TYPED_TEST_SUITE(RoundTrip, Types);

std::string_view topic_of(std::string_view wire) {
  for (const auto& t : msg::known_topics()) {
    if (t.type_name == wire) return t.name;
  }
  return {};
}

}  // namespace

TYPED_TEST(RoundTrip, ValuesArePreserved) {
  using T = TypeParam;
  const auto topic = topic_of(msg::TypeSupport<T>::wire_name);
  ASSERT_FALSE(topic.empty());
  auto options = tdds::options_from_environment();
  options.participant_name = "roundtrip-writer";
  tdds::Participant writer_side(options);
  options.participant_name = "roundtrip-reader";
  tdds::Participant reader_side(options);
  tdds::Writer<T> writer(writer_side, topic);
  tdds::Reader<T> reader(reader_side, topic);
  ASSERT_TRUE(writer.wait_for_readers(1, 10s)) << "no match on " << topic;

  const T sent = make<T>();
  T received;
  bool got = false;
  // Best-effort topics may drop a sample right after matching: send until one arrives.
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (!got && std::chrono::steady_clock::now() < end) {
    ASSERT_TRUE(writer.write(sent));
    for (int i = 0; i < 20 && !got; ++i) {
      std::this_thread::sleep_for(5ms);
      got = reader.take(received);
    }
  }
  ASSERT_TRUE(got) << "nothing received on " << topic;
  EXPECT_EQ(received, sent);
}
