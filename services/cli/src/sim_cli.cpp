#include <taugait/cli/sim_cli.hpp>

#include <taugait/sim_node/sim_node.hpp>

namespace taugait::cli {

void add_sim_command(CLI::App& app, CommonOptions& common, int& status) {
  auto o = std::make_shared<sim_node::SimNodeOptions>();
  auto* c = app.add_subcommand("sim",
                               "The simulated Quadratot as a DDS participant (joint_command -> joint_state, odometry)");
  c->add_option("--clock", o->clock, "realtime: 160 Hz wall clock; lockstep: one tick per command")
      ->transform(CLI::CheckedTransformer(std::map<std::string, sim_node::Clock>{
          {"realtime", sim_node::Clock::realtime}, {"lockstep", sim_node::Clock::lockstep}}))
      ->default_str("realtime");
  // DDS carries the strength unsigned: a negative one would wrap and outrank every bridge.
  c->add_option("--strength", o->ownership_strength, "Ownership strength of joint_state/odometry (bridge: 20)")
      ->capture_default_str()
      ->check(CLI::Range(0, 2147483647));
  c->add_option("--source", o->source, "Name in the source field of the states")->capture_default_str();
  c->add_option("--config-dir", o->config_dir,
                "Directory with robot/ and sim/ configs [default: the built-in configs/]");
  c->add_option("--ticks", o->ticks, "Stop after this many control ticks (0 = never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  auto no_mirror = std::make_shared<bool>(false);
  c->add_flag("--no-ros-mirror", *no_mirror,
              "Do not publish the ROS 2 mirrors rt/joint_states, rt/tf and rt/robot_description (realtime clock; "
              "lockstep never does)");
  c->callback([&, o, no_mirror] {
    o->ros_mirror = o->clock == sim_node::Clock::realtime && !*no_mirror;
    status = sim_node::run_sim_node(common.dds, *o);
  });
}

}  // namespace taugait::cli
