// The error vocabulary: each library's error is a BadInput or an Unavailable, and each kind has
// its one exit status.
#include <gtest/gtest.h>

#include <taugait/config/field_reader.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/hardware/serial_port.hpp>
#include <taugait/process/child_process.hpp>
#include <taugait/sim/robot_model.hpp>

using namespace taugait;

TEST(Errors, EveryLibrarysErrorHasItsKindsExitStatus) {
  EXPECT_EQ(exit_status_of(evolution::InvalidInput("bad genome")), kExitBadInput);
  EXPECT_EQ(exit_status_of(config::ConfigError("bad key")), kExitBadInput);
  EXPECT_EQ(exit_status_of(sim::ModelError("bad URDF")), kExitBadInput);
  EXPECT_EQ(exit_status_of(hardware::SerialError("no port")), kExitUnavailable);
  EXPECT_EQ(exit_status_of(process::SpawnError("no program", 2)), kExitUnavailable);
  EXPECT_EQ(exit_status_of(std::runtime_error("anything else")), kExitFailure);
  EXPECT_EQ(kExitBadInput, 2);
  EXPECT_EQ(kExitUnavailable, 3);
  EXPECT_EQ(kExitInterrupted, 130);
}
