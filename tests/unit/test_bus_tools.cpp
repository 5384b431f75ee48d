// The bus set-up tools against the emulator (scan at several baud rates, renumbering, baud
// changes, calibration into a config copy) and the adapter-latency handling against a fake sysfs
// tree (a latency timer lowered when writable; the exact fix named when it is not).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <taugait/hardware/adapter_latency.hpp>
#include <taugait/hardware/bus_tools.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/robot/ax12_units.hpp>

using namespace taugait::hardware;
namespace a = ax12_address;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
template <class Fn>
auto on_servo(Emulator& e, std::uint8_t id, Fn&& fn) {
  return e.with_bus([&](VirtualBus& b) { return fn(*b.servo(id)); });
}
std::string fake_sysfs(const std::string& tty, const std::string& value) {
  const fs::path root = fs::path(::testing::TempDir()) / ("sysfs-" + tty);
  fs::remove_all(root);
  fs::create_directories(root / "bus/usb-serial/devices" / tty);
  std::ofstream(root / "bus/usb-serial/devices" / tty / "latency_timer") << value << "\n";
  return root.string();
}
}  // namespace

TEST(BusTools, ScanFindsServosAtEachBaudRateWithTheirModelAndReadings) {
  Emulator emulator;
  const std::uint8_t r34[] = {34};  // servo 3 talks at 57 142 bps
  on_servo(emulator, 3, [&](VirtualServo& s) { return s.write(a::baud_rate, r34); });
  on_servo(emulator, 6, [](VirtualServo& s) {
    s.set_voltage(11.1);
    return 0;
  });
  std::vector<std::uint8_t> ids;
  for (int id = 0; id <= 20; ++id) ids.push_back(static_cast<std::uint8_t>(id));
  const unsigned bauds[] = {1000000, 57600};
  const auto found = scan_bus(emulator.port(), bauds, ids);
  ASSERT_EQ(found.size(), 9u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(found[i].baud, 1000000u);
  EXPECT_EQ(found[8].id, 3);
  EXPECT_EQ(found[8].baud, 57600u);
  EXPECT_EQ(found[0].model, 12);  // AX-12
  EXPECT_EQ(found[0].firmware, 24);
  EXPECT_NEAR(found[5].voltage, 11.1, 1e-9);  // found[5] is servo 6 (3 is missing at 1 Mbps)
  EXPECT_EQ(found[5].id, 6);
  EXPECT_EQ(found[0].temperature, 32);
}

TEST(BusTools, SetIdRenumbersAndRefusesAnIdInUse) {
  Emulator emulator;
  SerialPort port(emulator.port());
  Ax12Bus bus(port, 20ms);
  EXPECT_THAT([&] { set_servo_id(bus, 8, 3); },
              ThrowsMessage<BusToolError>(HasSubstr("a servo already answers as id 3")));
  EXPECT_THAT([&] { set_servo_id(bus, 42, 43); }, ThrowsMessage<BusToolError>(HasSubstr("no servo answers as id 42")));
  set_servo_id(bus, 8, 12);
  EXPECT_TRUE(bus.ping(12));
  EXPECT_FALSE(bus.ping(8));
}

TEST(BusTools, SetIdNamesAServoThatIsSilentAfterTheChange) {
  Emulator emulator;
  SerialPort port(emulator.port());
  Ax12Bus bus(port, 20ms);
  // Servo 7 takes the write but never answers as 13 (as if it lost power during the EEPROM write).
  emulator.with_bus([](VirtualBus& b) { return b.faults().silent.insert(13); });
  EXPECT_THAT([&] { set_servo_id(bus, 7, 13); },
              ThrowsMessage<BusToolError>(HasSubstr("servo 7 does not answer as id 13 after the change")));
  EXPECT_FALSE(bus.ping(7));  // it did change: the error is about the silence, not a refused write
}

TEST(BusTools, SetBaudChangesTheRateAndRefusesOnesAnAx12CannotRun) {
  Emulator emulator;
  set_servo_baud(emulator.port(), 1000000, 5, 57600);
  EXPECT_EQ(on_servo(emulator, 5, [](VirtualServo& s) { return s.read(a::baud_rate, 1)->front(); }), 34);
  {
    SerialPort port(emulator.port(), 1000000);
    Ax12Bus bus(port, 20ms);
    EXPECT_FALSE(bus.ping(5));  // deaf at the old rate
    EXPECT_TRUE(bus.ping(4));
  }
  EXPECT_EQ(baud_register(1000000), 1);
  EXPECT_EQ(baud_register(9600), 207);
  EXPECT_THROW(baud_register(230400), BusToolError);  // 222 222 or 250 000: both > 3 % off
  EXPECT_THROW(baud_register(12345), BusToolError);
}

TEST(BusTools, CalibrationRecordsTheZeroPoseOffsetsIntoACopyOfTheConfig) {
  Emulator emulator;
  SerialPort port(emulator.port());
  Ax12Bus bus(port, 20ms);
  HardwareConfig c;
  c.joints[1].direction = -1;
  on_servo(emulator, 0, [](VirtualServo& s) {
    s.place(530, 530);  // 18 units = +5.28 deg in the zero pose
    return 0;
  });
  on_servo(emulator, 1, [](VirtualServo& s) {
    s.place(500, 500);
    return 0;
  });
  const HardwareConfig cal = calibrate_offsets(bus, c);
  namespace units = taugait::robot::ax12;
  EXPECT_DOUBLE_EQ(cal.joints[0].offset, -units::position_rad(530));
  EXPECT_DOUBLE_EQ(cal.joints[1].offset, units::position_rad(500));  // direction -1
  EXPECT_EQ(cal.joints[2].offset, 0.0);
  // The calibrated config reads 0 rad for the pose it was taken in.
  const auto angle = [&](std::size_t j, int u) {
    return cal.joints[j].direction * units::position_rad(u) + cal.joints[j].offset;
  };
  EXPECT_NEAR(angle(0, 530), 0, 1e-12);
  EXPECT_NEAR(angle(1, 500), 0, 1e-12);
  const std::string path = ::testing::TempDir() + "/calibrated.yaml";
  save_hardware_config(cal, path);
  EXPECT_EQ(load_hardware_config(path), cal);
  // A silent servo: nothing is produced, and it is named.
  emulator.with_bus([](VirtualBus& b) { return b.faults().silent.insert(8); });
  EXPECT_THAT([&] { calibrate_offsets(bus, c); },
              ThrowsMessage<BusToolError>(HasSubstr("no answer from midline (servo 8)")));
}

TEST(AdapterLatency, ATimerOf16MsIsSetTo1WhereWritable) {
  const std::string root = fake_sysfs("ttyUSB7", "16");
  const auto a = tune_adapter_latency("/dev/ttyUSB7", -1, std::nullopt, root);
  EXPECT_EQ(a.device, "ttyUSB7");
  EXPECT_EQ(a.found_ms, 16);
  EXPECT_EQ(a.now_ms, 1);
  EXPECT_TRUE(a.advice.empty()) << a.advice;
  EXPECT_EQ(a.planned_ms, 1.0);
  std::ifstream in(root + "/bus/usb-serial/devices/ttyUSB7/latency_timer");
  int v = 0;
  in >> v;
  EXPECT_EQ(v, 1);
  EXPECT_FALSE(a.low_latency);  // no fd: no driver to ask
  // The config's value wins for planning.
  EXPECT_EQ(tune_adapter_latency("/dev/ttyUSB7", -1, 4.0, root).planned_ms, 4.0);
}

TEST(AdapterLatency, ATimerThatCannotBeWrittenGivesTheExactCommands) {
  const std::string root = fake_sysfs("ttyUSB3", "16");
  const std::string file = root + "/bus/usb-serial/devices/ttyUSB3/latency_timer";
  fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  // Root may write a read-only file: the check runs as an unprivileged user, as the bridge would.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    if (::geteuid() == 0 && (::setresgid(65534, 65534, 65534) != 0 || ::setresuid(65534, 65534, 65534) != 0)) _exit(3);
    const auto a = tune_adapter_latency("/dev/ttyUSB3", -1, std::nullopt, root);
    const std::string out =
        std::to_string(a.now_ms.value_or(-1)) + " " + std::to_string(a.planned_ms) + "\n" + a.advice;
    if (::write(fds[1], out.data(), out.size()) < 0) _exit(4);
    _exit(0);
  }
  ::close(fds[1]);
  std::string out;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(out.rfind("16 16.", 0), 0u) << out;  // still 16 ms, and planned with it
  EXPECT_NE(out.find("echo 1 | sudo tee " + file), std::string::npos) << out;
  EXPECT_NE(out.find("ATTR{latency_timer}=\"1\""), std::string::npos) << out;
}

TEST(AdapterLatency, APseudoTerminalHasNoTimerNoSerialDriverAndIsPlannedAtZero) {
  Emulator emulator;
  SerialPort port(emulator.port());
  const auto a = tune_adapter_latency(emulator.port(), port.fd(), std::nullopt, fake_sysfs("none", "16"));
  EXPECT_TRUE(a.sysfs_file.empty());
  EXPECT_FALSE(a.low_latency);
  EXPECT_NE(a.low_latency_problem.find("no serial settings"), std::string::npos) << a.low_latency_problem;
  EXPECT_EQ(a.planned_ms, 0.0);
  // Measured on the bus: the emulator holding every reply 16 ms.
  Emulator slow({0, 1, 2}, 16ms);
  SerialPort slow_port(slow.port());
  const std::uint8_t ids[] = {0, 1, 2};
  const auto measured = measure_reply_latency(slow_port, 1000000, ids);
  ASSERT_TRUE(measured);
  EXPECT_GT(*measured, 14.0);
  EXPECT_LT(*measured, 40.0);
}
