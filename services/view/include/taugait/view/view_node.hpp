// `taugait view`: the participant around a ViewModel and a ViewServer. Live, it reads
// joint_state, odometry, joint_command, run_progress and champion and serves the newest of them
// to the page; with a replay file it opens no DDS participant and serves the file's timeline.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <taugait/dds/options.hpp>

namespace taugait::view {

struct ViewOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;                         // 0: any free port
  std::string replay;                      // a `run --csv` file or an MCAP recording; empty: live
  std::string urdf;                        // drawn by the page [default: the built-in configs/robot/quadratot.urdf]
  double max_rate_hz = 60;                 // state events per second to a page, at most
  double duration_s = 0;                   // stop after this long (0 = until interrupted)
  bool allow_remote = false;               // a bind address other than loopback must be asked for
  std::vector<std::string> allowed_hosts;  // Host names served besides IP literals and localhost
};

// Whether `address` is a loopback address (127.0.0.0/8, ::1, localhost).
bool loopback_address(const std::string& address);

// The text of a URDF for the page; std::invalid_argument naming the file when it cannot be read
// or is not a URDF.
std::string read_urdf(const std::string& path);

// Prints "view: <url>" once serving (the line scripts and tests wait for), then serves until
// SIGINT/SIGTERM or `duration_s`. Returns the exit status; throws std::invalid_argument for a bad
// replay file or URDF, std::runtime_error when the address cannot be bound.
int run_view(const dds::DdsOptions& dds, const ViewOptions& options, std::ostream& out);

}  // namespace taugait::view
