// One bus cycle of the bridge against the virtual bus on a pseudo-terminal: a SYNC_WRITE of nine
// goals + speeds and nine READs of position..temperature (AX servos have no sync read). The
// highest cycle rate the bridge can sustain is 1 / this. (A real USB adapter adds its latency
// timer per transaction: about 1 ms with latency_timer 1, robot.md 2.5.)
#include <benchmark/benchmark.h>

#include <taugait/hardware/ax12_robot.hpp>
#include <taugait/hardware/emulator.hpp>

using namespace taugait;

static void BusCycle(benchmark::State& state) {
  hardware::Emulator emulator;
  hardware::SerialPort port(emulator.port());
  hardware::Ax12Bus bus(port, std::chrono::milliseconds(20));
  hardware::Ax12Robot robot(bus, hardware::HardwareConfig{});
  robot.configure();
  robot::JointTargets t;
  for (auto _ : state) {
    t.position[0] = t.position[0] > 0 ? -0.2 : 0.2;
    robot.write(t);
    benchmark::DoNotOptimize(robot.read());
  }
  state.counters["timeouts"] = static_cast<double>(bus.counters().timeouts);
}
BENCHMARK(BusCycle)->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
