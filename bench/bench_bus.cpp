// The bridge's bus against the virtual bus on a pseudo-terminal, at an emulated USB adapter
// latency of 0 (a pty), 1 ms (an FTDI adapter with latency_timer 1) and 16 ms (its default):
//  - BusCycle/<latency>: one full cycle, a SYNC_WRITE of nine goals + speeds and nine READs of
//    position..temperature (AX servos have no sync read). 1 / this is the highest rate at which
//    every servo is read every cycle.
//  - PlannedCycle/<latency>: one 40 Hz cycle as the bridge plans it (BusSupervisor: as many READs
//    as fit in 80 % of 25 ms, round-robin); counter reads_per_cycle.
//  - StartUp/<latency>: from a fresh bus to every servo held (positions read, EEPROM compared,
//    goal = position, torque on).
// Protocol 1.0 against 2.0 on an emulated line (the emulator's wire time: 10 bits a byte at the
// port's rate plus Return Delay Time 0, then the adapter latency):
//  - AxRawCycle/<servos>/<latency>: SYNC_WRITE of the goals and one READ per servo of
//    position..temperature (8 bytes), at 1 Mbps (an AX-12A's fastest).
//  - XSyncCycle/<servos>/<baud>/<latency>: Sync Write of the goals and one Sync Read of Present
//    Load..Present Temperature (21 bytes: load, velocity, position, voltage, temperature) from
//    every XL430-W250.
//  - XPlannedCycle/<baud>/<latency>: one cycle of the bridge's own loop (ServoRobot and
//    BusSupervisor) on nine XL430-W250: a Sync Write of the goals and one Sync Read.
//  - HexapodPlannedCycle/<latency>: the bridge's own cycle on the hexapod's eighteen AX-12A.
#include <benchmark/benchmark.h>

#include <cmath>

#include <taugait/hardware/bus_supervisor.hpp>
#include <taugait/hardware/bus_tools.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/hardware/protocol2_bus.hpp>
#include <taugait/hardware/servo_robot.hpp>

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
  hardware::ServoRobot robot(bus, hardware::HardwareConfig{});
  robot.start();
  robot::JointTargets t = robot::zero_targets(robot::kQuadratotJoints);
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
  hardware::ServoRobot robot(bus, hardware::HardwareConfig{});
  robot.start();
  hardware::BusSupervisor supervisor(robot, std::chrono::steady_clock::now());
  robot::JointTargets t = robot::zero_targets(robot::kQuadratotJoints);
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
    hardware::ServoRobot robot(bus, hardware::HardwareConfig{});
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

namespace {
std::vector<std::uint8_t> ids_from_1(std::int64_t n) {
  std::vector<std::uint8_t> ids;
  for (std::int64_t i = 1; i <= n; ++i) ids.push_back(static_cast<std::uint8_t>(i));
  return ids;
}
hardware::EmulatorOptions on_a_line(const char* model, std::vector<std::uint8_t> ids, std::int64_t latency_ms) {
  hardware::EmulatorOptions o;
  o.model = &robot::servo_model(model);
  o.ids = std::move(ids);
  o.adapter_latency = std::chrono::microseconds(latency_ms * 1000);
  o.wire_time = true;
  return o;
}

// The benchmark's loop over the bridge's cycles (BusSupervisor), each moving joint `moving` by
// 0.4 rad; the servo readings that got no answer.
std::size_t planned_cycles(benchmark::State& state, hardware::ServoRobot& robot, std::size_t moving) {
  hardware::BusSupervisor supervisor(robot, std::chrono::steady_clock::now());
  robot::JointTargets target = robot::zero_targets(robot.config().joint_count());
  std::size_t silent = 0;
  for (auto _ : state) {
    target.position[moving] = target.position[moving] > 0 ? -0.2 : 0.2;
    const auto now = std::chrono::steady_clock::now();
    const auto s = supervisor.cycle(now, target, now);
    for (auto f : s.error_flags)
      if (f & robot::flags::no_response) ++silent;
  }
  return silent;
}
// AX-12A with these ids on an emulated line, each answering without a return delay.
void ax_servos_answering_at_once(hardware::Emulator& emulator, const std::vector<std::uint8_t>& ids) {
  emulator.with_bus([&](hardware::VirtualBus& b) {
    const std::uint8_t no_delay[] = {0};
    for (auto id : ids) b.servo(id)->write(hardware::ax12_address::return_delay, no_delay);
    return 0;
  });
}
}  // namespace

static void AxRawCycle(benchmark::State& state) {
  const auto ids = ids_from_1(state.range(0));
  hardware::Emulator emulator(on_a_line("AX-12A", ids, state.range(1)));
  ax_servos_answering_at_once(emulator, ids);
  hardware::SerialPort port(emulator.port(), 1000000);
  hardware::BusTiming t = timing_at(static_cast<double>(state.range(1)));
  hardware::Ax12Bus bus(port, t);
  std::size_t missing = 0;
  unsigned goal = 500;
  for (auto _ : state) {
    goal = goal == 500 ? 524 : 500;
    std::vector<hardware::protocol1::SyncEntry> goals;
    for (auto id : ids)
      goals.push_back({id, {static_cast<std::uint8_t>(goal & 0xFF), static_cast<std::uint8_t>(goal >> 8)}});
    bus.sync_write(hardware::ax12_address::goal_position, 2, goals);
    for (auto id : ids)
      if (!bus.read(id, hardware::ax12_address::present_position, 8)) ++missing;
  }
  state.counters["missing_reads"] = static_cast<double>(missing);
}
BENCHMARK(AxRawCycle)
    ->ArgsProduct({{9, 18}, {1, 16}})
    ->ArgNames({"servos", "latency_ms"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->UseRealTime();

static void XSyncCycle(benchmark::State& state) {
  const auto ids = ids_from_1(state.range(0));
  const auto baud = static_cast<unsigned>(state.range(1));
  hardware::Emulator emulator(on_a_line("XL430-W250", ids, state.range(2)));
  const std::uint8_t rate = hardware::baud_register(baud, robot::DxlProtocol::v2);
  emulator.with_x_bus([&](hardware::VirtualXBus& b) {
    const std::uint8_t rate_value[] = {rate}, no_delay[] = {0}, torque[] = {1};
    for (auto id : ids) {
      b.servo(id)->write(8, rate_value);
      b.servo(id)->write(9, no_delay);
      b.servo(id)->write(64, torque);
    }
    return 0;
  });
  hardware::SerialPort port(emulator.port(), baud);
  hardware::BusTiming t = timing_at(static_cast<double>(state.range(2)));
  t.baud = baud;
  hardware::Protocol2Bus bus(port, t);
  std::size_t missing = 0;
  std::int64_t goal = 2000;
  for (auto _ : state) {
    goal = goal == 2000 ? 2096 : 2000;
    std::vector<hardware::protocol2::SyncWriteEntry> goals;
    for (auto id : ids) goals.push_back({id, hardware::protocol2::little_endian_bytes(goal, 4)});
    bus.sync_write(116, 4, goals);
    for (const auto& r : bus.sync_read(126, 21, ids))
      if (!r.data) ++missing;
  }
  state.counters["missing_reads"] = static_cast<double>(missing);
}
BENCHMARK(XSyncCycle)
    ->ArgsProduct({{9, 18}, {1000000, 2000000, 4000000}, {1, 16}})
    ->ArgNames({"servos", "baud", "latency_ms"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->UseRealTime();

static void XPlannedCycle(benchmark::State& state) {
  const auto ids = ids_from_1(9);
  const auto baud = static_cast<unsigned>(state.range(0));
  auto options = on_a_line("XL430-W250", ids, state.range(1));
  options.baud = baud;
  hardware::Emulator emulator(options);
  hardware::SerialPort port(emulator.port(), baud);
  hardware::BusTiming t = timing_at(static_cast<double>(state.range(1)));
  t.baud = baud;
  hardware::Protocol2Bus bus(port, t);
  hardware::HardwareConfig c;
  c.baud = baud;
  for (std::size_t j = 0; j < c.joint_count(); ++j) {
    c.joints[j].id = ids[j];
    c.joints[j].model = &robot::servo_model("XL430-W250");
  }
  hardware::ServoRobot robot(bus, c);
  if (!robot.start().missing.empty()) {
    state.SkipWithError("a servo was missing");
    return;
  }
  state.counters["missing_reads"] = static_cast<double>(planned_cycles(state, robot, 0));
}
BENCHMARK(XPlannedCycle)
    ->ArgsProduct({{1000000, 4000000}, {1, 16}})
    ->ArgNames({"baud", "latency_ms"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->UseRealTime();

// HexapodPlannedCycle/<latency>: one 40 Hz cycle of the bridge's own loop (ServoRobot and
// BusSupervisor) on the hexapod's servo table (configs/robots/hexapod/hardware.yaml: eighteen
// AX-12A, ids 1..18) over an emulated 1 Mbps line. Counters: reads_per_cycle (as many READs as
// fit in 80 % of 25 ms), refresh_cycles (cycles until every servo has been read once) and
// missing_reads.
static void HexapodPlannedCycle(benchmark::State& state) {
  hardware::HardwareConfig c =
      hardware::load_hardware_config(std::string(TAUGAIT_SOURCE_DIR) + "/configs/robots/hexapod/hardware.yaml");
  std::vector<std::uint8_t> ids;
  for (const auto& j : c.joints) ids.push_back(j.id);
  hardware::Emulator emulator(on_a_line("AX-12A", ids, state.range(0)));
  ax_servos_answering_at_once(emulator, ids);
  hardware::SerialPort port(emulator.port(), c.baud);
  hardware::Ax12Bus bus(port, timing_at(static_cast<double>(state.range(0))));
  hardware::ServoRobot robot(bus, c);
  if (!robot.start().missing.empty()) {
    state.SkipWithError("a servo was missing");
    return;
  }
  const std::size_t silent = planned_cycles(state, robot, 1);
  const auto reads = static_cast<double>(robot.reads_per_cycle());
  state.counters["reads_per_cycle"] = reads;
  state.counters["refresh_cycles"] = reads > 0 ? std::ceil(static_cast<double>(c.joint_count()) / reads) : 0;
  state.counters["missing_reads"] = static_cast<double>(silent);
}
BENCHMARK(HexapodPlannedCycle)
    ->Arg(0)
    ->Arg(1)
    ->Arg(16)
    ->ArgName("latency_ms")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->UseRealTime();

BENCHMARK_MAIN();
