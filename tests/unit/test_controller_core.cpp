// A genome swap takes effect at a tick boundary: every tick is wholly the old genome's or wholly
// the new one's, and the new one starts from its own first tick.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include <taugait/controller/controller_core.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/reproduction.hpp>

using namespace taugait;
namespace ev = taugait::evolution;

namespace {

ev::Genome genome(std::uint64_t seed) {
  ev::NeatConfig c;
  c.init_range = 3.0;
  ev::InnovationRecord r(9, 0);
  ev::Rng rng(seed);
  ev::Genome g = ev::initial_genome(5, 4, c, r, rng);
  for (auto& n : g.nodes) {
    if (n.kind == ev::NodeKind::output) n.activation = ev::Activation::sine;
  }
  g.id = seed;
  return g;
}

std::vector<robot::JointArray> alone(const ev::Genome& g, const gait::GaitSetup& s, int n) {
  auto ctl = gait::make_controller(g, s);
  std::vector<robot::JointArray> out;
  for (int i = 0; i < n; ++i) out.push_back(gait::seam_targets(ctl.step(), taugait::robot::kQuadratotJoints));
  return out;
}

const gait::GaitSetup& setup() {
  static const gait::GaitSetup s =
      gait::load_gait_setup(ev::Method::tau_hyperneat, std::string(TAUGAIT_SOURCE_DIR) + "/configs");
  return s;
}

}  // namespace

TEST(ControllerCore, SwapStartsTheNewGenomeAtTheNextTick) {
  const auto a = alone(genome(1), setup(), 50), b = alone(genome(2), setup(), 50);
  ASSERT_NE(a[10], b[0]);
  controller::ControllerCore core(setup());
  EXPECT_EQ(core.tick().position, robot::JointArray(robot::kQuadratotJoints));  // no genome yet: the zero pose
  core.offer(genome(1), ev::Method::tau_hyperneat);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(core.tick().position, a[i]);
  core.offer(genome(2), ev::Method::tau_hyperneat);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(core.tick().position, b[i]);
  EXPECT_EQ(core.genome_id(), 2u);
}

TEST(ControllerCore, SwapFromAnotherThreadNeverSplitsATick) {
  const auto a = alone(genome(3), setup(), 2000), b = alone(genome(4), setup(), 2000);
  controller::ControllerCore core(setup());
  core.offer(genome(3), ev::Method::tau_hyperneat);
  std::atomic<bool> go{false};
  std::thread other([&] {
    while (!go) std::this_thread::yield();
    core.offer(genome(4), ev::Method::tau_hyperneat);
  });
  std::vector<robot::JointArray> got;
  for (int i = 0; i < 1500; ++i) {
    if (i == 200) go = true;
    got.push_back(core.tick().position);
    if (i >= 200) std::this_thread::sleep_for(std::chrono::microseconds(20));  // give the swap time to land mid-run
  }
  other.join();
  // Some prefix is A's ticks 0..k-1, the rest B's ticks 0.. in order.
  std::size_t k = 0;
  while (k < got.size() && got[k] == a[k]) ++k;
  ASSERT_GE(k, 200u);
  ASSERT_LT(k, got.size());
  for (std::size_t i = k; i < got.size(); ++i) ASSERT_EQ(got[i], b[i - k]) << "tick " << i << " after a swap at " << k;
}

TEST(ControllerCore, AMalformedGenomeIsRefusedAndTheRunningOneStays) {
  controller::ControllerCore core(setup());
  core.offer(genome(5), ev::Method::tau_hyperneat);
  core.tick();
  ev::Genome bad = genome(6);
  bad.connections[0].target = 99;
  EXPECT_THROW(core.offer(bad, ev::Method::tau_hyperneat), ev::InvalidInput);
  EXPECT_THROW(core.offer(genome(7), ev::Method::hyperneat), ev::InvalidInput);  // 4 outputs, needs 2
  core.tick();
  EXPECT_EQ(core.genome_id(), 5u);
}
