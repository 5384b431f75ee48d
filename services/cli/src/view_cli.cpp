#include <taugait/cli/view_cli.hpp>

#include <iostream>

#include <taugait/view/view_node.hpp>

namespace taugait::cli {

void add_view_command(CLI::App& app, CommonOptions& common, int& status) {
  auto o = std::make_shared<view::ViewOptions>();
  auto* v = app.add_subcommand(
      "view", "Serve a web page with the robot in 3D and live plots (joint_state, odometry, run progress, champion)");
  v->add_option("--port", o->port, "TCP port (0 = any free port; the URL is printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  v->add_option("--bind", o->bind, "Address to listen on (loopback by default: the page has no access control)")
      ->capture_default_str();
  v->add_option("--replay", o->replay, "Play a `taugait run --csv` file or an MCAP recording instead of live topics")
      ->check(CLI::ExistingFile);
  v->add_option("--urdf", o->urdf, "Robot model the page draws [default: the built-in configs/robot/quadratot.urdf]")
      ->check(CLI::ExistingFile);
  v->add_option("--max-rate", o->max_rate_hz, "Robot states per second sent to a page, at most (the newest wins)")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  v->add_option("--duration", o->duration_s, "Stop after this many seconds (0 = until interrupted)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  v->callback([&status, &common, o] { status = view::run_view(common.dds, *o, std::cout); });
}

}  // namespace taugait::cli
