// The bridge's bus against the virtual bus on a pseudo-terminal, at an emulated USB adapter
// latency of 0 (a pty), 1 ms (an FTDI adapter with latency_timer 1) and 16 ms (its default):
//  - BusCycle/<latency>: one full cycle, a SYNC_WRITE of nine goals + speeds and nine READs of
//    position..temperature (AX servos have no sync read). 1 / this is the highest rate at which
//    every servo is read every cycle.
//  - PlannedCycle/<latency>: one 40 Hz cycle as the bridge plans it (BusSupervisor: as many READs
//    as fit in 80 % of 25 ms, round-robin); counter reads_per_cycle.
//  - StartUp/<latency>: from a fresh bus to every servo held (positions read, EEPROM compared,
//    goal = position, torque on).
#include <benchmark/benchmark.h>

#include <taugait/hardware/ax12_robot.hpp>
#include <taugait/hardware/bus_supervisor.hpp>
#include <taugait/hardware/emulator.hpp>

using namespace taugait;
using namespace std::chrono_literals;

namespace {
hardware::BusTiming timing_at(double latency_ms) {
  hardware::BusTiming t;
  t.adapter_latency_ms = latency_ms;
  t.margin_ms = 3;
  return t;
}
std::chrono::microseconds latency(const benchmark::State& state) {
  return std::chrono::microseconds(state.range(0) * 1000);
}
}  // namespace

static void BusCycle(benchmark::State& state) {
  hardware::Emulator emulator({0, 1, 2, 3, 4, 5, 6, 7, 8}, latency(state));
  hardware::SerialPort port(emulator.port());
  hardware::Ax12Bus bus(port, timing_at(static_cast<double>(state.range(0))));
  hardware::Ax12Robot robot(bus, hardware::HardwareConfig{});
  robot.start();
  robot::JointTargets t;
  for (auto _ : state) {
    t.position[0] = t.position[0] > 0 ? -0.2 : 0.2;
    robot.write(t);
    benchmark::DoNotOptimize(robot.read());
  }
  state.counters["timeouts"] = static_cast<double>(bus.counters().timeouts);
}
BENCHMARK(BusCycle)->Arg(0)->Arg(1)->Arg(16)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

static void PlannedCycle(benchmark::State& state) {
  hardware::Emulator emulator({0, 1, 2, 3, 4, 5, 6, 7, 8}, latency(state));
  hardware::SerialPort port(emulator.port());
  hardware::Ax12Bus bus(port, timing_at(static_cast<double>(state.range(0))));
  hardware::Ax12Robot robot(bus, hardware::HardwareConfig{});
  robot.start();
  hardware::BusSupervisor supervisor(robot, bus, std::chrono::steady_clock::now());
  robot::JointTargets t;
  for (auto _ : state) {
    t.position[0] = t.position[0] > 0 ? -0.2 : 0.2;
    const auto now = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(supervisor.cycle(now, t, now));
  }
  state.counters["reads_per_cycle"] = static_cast<double>(robot.reads_per_cycle());
  state.counters["timeouts"] = static_cast<double>(bus.counters().timeouts);
}
BENCHMARK(PlannedCycle)->Arg(0)->Arg(1)->Arg(16)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

static void StartUp(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    auto emulator =
        std::make_unique<hardware::Emulator>(std::vector<std::uint8_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}, latency(state));
    hardware::SerialPort port(emulator->port());
    hardware::Ax12Bus bus(port, timing_at(static_cast<double>(state.range(0))));
    hardware::Ax12Robot robot(bus, hardware::HardwareConfig{});
    state.ResumeTiming();
    const auto report = robot.start();
    state.PauseTiming();
    if (!report.missing.empty()) {
      state.SkipWithError("a servo was missing");
      break;
    }
    emulator.reset();
    state.ResumeTiming();
  }
}
BENCHMARK(StartUp)->Arg(0)->Arg(1)->Arg(16)->Unit(benchmark::kMillisecond)->Iterations(10)->UseRealTime();

BENCHMARK_MAIN();
