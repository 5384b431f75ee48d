// `taugait worker`: announces itself on rt/taugait/worker_status (capacity, load, completed),
// takes the evaluation requests addressed to it, runs each trial in-process (controller +
// BulletRobot) and publishes rt/taugait/evaluation_result. A malformed genome gets a result with
// the error named, never a crash.
#pragma once

#include <cstdint>
#include <string>

#include <taugait/dds/options.hpp>

namespace taugait::evolution_service {

struct WorkerOptions {
  std::string id;                  // default: <hostname>-<pid>
  std::string config_dir;          // robot/sim/substrate configs (default: built-in)
  std::uint64_t max_requests = 0;  // exit after this many (0 = until signalled); for tests
  // Run each trial against a separate `taugait sim --clock lockstep` over DDS instead of an
  // in-process BulletRobot (slower; the same fitness, bit for bit).
  bool loop_dds = false;
};

int run_worker(const dds::DdsOptions& dds, const WorkerOptions& options);

}  // namespace taugait::evolution_service
