// `taugait controller`: the substrate controller as a DDS participant. It takes a genome from a
// file, and follows rt/taugait/champion or rt/taugait/genome if asked; runs a 160 Hz loop on an
// absolute schedule (clock_nanosleep) publishing rt/taugait/joint_command and reading
// rt/taugait/joint_state, or in lock-step ticks once per fresh state. A new genome takes effect
// at a tick boundary without stopping. When states stop (deadline missed) it holds the last
// command and says so; when they return it carries on.
//
// `taugait run GENOME`: replays a genome on the simulator over DDS (controller here, `taugait
// sim` as a second participant started for the purpose), prints the fitness parts and can write
// the joint signals as CSV.
#pragma once

#include <cstdint>
#include <string>

#include <taugait/dds/options.hpp>

namespace taugait::controller {

enum class Follow { none, champion, genome };

struct ControllerOptions {
  std::string genome_file;
  Follow follow = Follow::none;
  bool lockstep = false;
  std::uint64_t ticks = 0;  // stop after this many (0 = until signalled)
  std::string config_dir;
};
int run_controller(const dds::DdsOptions& dds, const ControllerOptions& options);

struct ReplayOptions {
  std::string genome_file;
  bool lockstep = false;  // lock-step with a lock-step simulator (deterministic) instead of real time
  std::string csv;        // joint signals out
  // The score as a JSON object (fitness, fitness_distance, fitness_frequency, distance, fell,
  // fall_time, leg_frequency, one per leg; doubles exact), written atomically once the trial has finished:
  // what programs read, instead of the printed line. Not written for an interrupted trial.
  std::string result_file;
  std::string config_dir;
  bool start_simulator = true;  // false: use a `taugait sim` that is already running
};
int run_replay(const dds::DdsOptions& dds, const ReplayOptions& options);

}  // namespace taugait::controller
