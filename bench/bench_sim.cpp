// Cost of a 6 s gait trial on one core (the 0.5 s settle is simulated once per setup and
// restored), and what the physics settings buy. Goal: <= 25 ms per trial at the default settings
// (>= 260x real time; not met, see docs/simulator-performance.md), foot penetration <= 3 mm.
// Counters: us per physics step, constraint rows per step (all, contact normals, joint limits),
// penetration (mm), distance (m; whether a setting changes the physics is bench_convergence's
// question, not this benchmark's).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include <taugait/sim/trial.hpp>

using namespace taugait;

namespace {

const sim::SimSetup& base() {
  static const sim::SimSetup s = sim::load_sim_setup(std::string(TAUGAIT_SOURCE_DIR) + "/configs");
  return s;
}

sim::Controller pace() {
  auto tick = std::make_shared<long>(0);
  return [tick](const robot::RobotState&) {
    robot::JointArray q(robot::kQuadratotJoints);
    const double t = static_cast<double>((*tick)++) / 160.0, w = 2 * std::numbers::pi * 1.32;
    const double phase[4] = {0, 0, std::numbers::pi, std::numbers::pi};
    for (int l = 0; l < 4; ++l) {
      q[2 * l] = 0.5 * std::sin(w * t + phase[l]);
      q[2 * l + 1] = 0.5 * std::sin(w * t + phase[l] + std::numbers::pi / 2);
    }
    return q;
  };
}

sim::Controller standing() {
  return [](const robot::RobotState&) { return robot::JointArray(robot::kQuadratotJoints); };
}

void Trial(benchmark::State& state, bool walking) {
  sim::SimSetup s = base();
  s.physics.substeps = static_cast<int>(state.range(0));
  s.physics.solver_iterations = static_cast<int>(state.range(1));
  sim::TrialResult r;
  for (auto _ : state) r = sim::run_trial(s, walking ? pace() : standing());
  const auto steps = static_cast<double>(r.solver_rows.steps);  // the trial's own (settling is done once)
  state.counters["us_per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["penetration_mm"] = r.max_foot_penetration * 1e3;
  state.counters["distance_m"] = r.distance;
  const auto per_step = [&r](std::uint64_t n) {
    return static_cast<double>(n) / static_cast<double>(r.solver_rows.steps);
  };
  state.counters["rows_per_step"] = per_step(r.solver_rows.total());
  state.counters["normal_rows"] = per_step(r.solver_rows.normal);
  state.counters["limit_rows"] = per_step(r.solver_rows.limit);
  state.counters["realtime_x"] = benchmark::Counter(s.trial.duration, benchmark::Counter::kIsIterationInvariantRate);
}

const sim::SimSetup& hexapod() {
  static const sim::SimSetup s = [] {
    sim::SimSetup h = base();
    h.model = sim::load_robot_model(std::string(TAUGAIT_SOURCE_DIR) + "/configs/robots/hexapod/robot.urdf");
    h.trial.legs = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {9, 10, 11}, {12, 13, 14}, {15, 16, 17}};
    return h;
  }();
  return s;
}

// Every joint on a 1.32 Hz sine of 0.4 rad, each a quarter period behind the one before: a gait of
// any joint count.
sim::Controller ripple(std::size_t joints) {
  auto tick = std::make_shared<long>(0);
  return [tick, joints](const robot::RobotState&) {
    robot::JointArray q(joints);
    const double t = static_cast<double>((*tick)++) / 160.0, w = 2 * std::numbers::pi * 1.32;
    for (std::size_t j = 0; j < joints; ++j)
      q[j] = 0.4 * std::sin(w * t + static_cast<double>(j) * std::numbers::pi / 2);
    return q;
  };
}

// Trial cost against the robot's joint count at the default physics: the Quadratot (9 joints, 10
// links) and the hexapod (18 joints, 19 links), each for the whole 6 s (a fall does not end the
// trial, so both step alike). Counters as Trial's.
void TrialByJointCount(benchmark::State& state, bool eighteen) {
  sim::SimSetup s = eighteen ? hexapod() : base();
  s.trial.fall_policy = sim::FallPolicy::ignore;
  sim::TrialResult r;
  for (auto _ : state) r = sim::run_trial(s, ripple(s.model.joint_count()));
  const auto steps = static_cast<double>(r.solver_rows.steps);
  state.counters["joints"] = static_cast<double>(s.model.joint_count());
  state.counters["us_per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["rows_per_step"] =
      static_cast<double>(r.solver_rows.total()) / static_cast<double>(r.solver_rows.steps);
  state.counters["distance_m"] = r.distance;
}

}  // namespace

BENCHMARK_CAPTURE(TrialByJointCount, quadratot_9, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(TrialByJointCount, hexapod_18, true)->Unit(benchmark::kMillisecond);

// Args: substeps per 160 Hz tick, solver iterations. Default: 3, 10.
BENCHMARK_CAPTURE(Trial, walking, true)
    ->Args({5, 10})
    ->Args({3, 10})
    ->Args({4, 10})
    ->Args({4, 20})
    ->Args({5, 7})
    ->Args({6, 10})
    ->Args({2, 10})
    ->Args({3, 5})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Trial, standing, false)->Args({3, 10})->Args({2, 10})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
