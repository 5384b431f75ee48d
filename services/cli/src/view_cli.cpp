#include <taugait/cli/view_cli.hpp>

#include <spdlog/spdlog.h>

#include <iostream>

#include <taugait/config/config_set.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/sim/robot_model.hpp>
#include <taugait/sim/sim_config.hpp>
#include <taugait/view/render.hpp>
#include <taugait/view/view_node.hpp>

namespace taugait::cli {

namespace {

struct RenderCommand {
  std::string input, out, config_dir, size = "640x360";
  double fps = 20;
};

bool is_genome_file(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  return name.size() > 5 && (name.ends_with(".yaml") || name.ends_with(".yml"));
}

int render(const RenderCommand& c) {
  view::RenderOptions o;
  o.out = c.out;
  o.fps = c.fps;
  // The whole text, and a size ffmpeg's H.264 and GIF encoders take (4096 is DCI 4K's width).
  int consumed = 0;
  if (std::sscanf(c.size.c_str(), "%dx%d%n", &o.width, &o.height, &consumed) != 2 ||
      consumed != static_cast<int>(c.size.size()) || o.width < 16 || o.height < 16)
    throw std::invalid_argument("--size '" + c.size + "' is not WIDTHxHEIGHT (e.g. 640x360)");
  if (o.width > 4096 || o.height > 4096)
    throw std::invalid_argument("--size '" + c.size + "' is larger than 4096x4096, more than a gait video needs");
  const std::string urdf = config::ConfigSet(c.config_dir).robot_urdf().string();
  o.urdf_text = view::read_urdf(urdf);
  view::ReplayTimeline timeline;
  if (is_genome_file(c.input)) {
    // A genome: its trial, in this process (the same lock-step trial as evolution scores).
    const evolution::GenomeFile file = evolution::load_genome(c.input);
    if (file.method.empty()) throw std::invalid_argument(c.input + " names no method (hyperneat or tau-hyperneat)");
    const gait::GaitSetup setup = gait::load_gait_setup(evolution::method_from_name(file.method), c.config_dir);
    const sim::TrialResult trial = gait::run_gait_trial(file.genome, setup, true);
    spdlog::info("render: {} walks {:.3f} m, F = {}", c.input, trial.distance, trial.fitness);
    timeline = view::timeline_of_trial(*trial.signals, c.input, setup.sim.model.joint_names());
  } else {
    // A run --csv file or an MCAP recording.
    timeline = view::load_replay(c.input, sim::servo_joint_order(o.urdf_text, urdf));
  }
  view::render_animation(timeline, o);
  std::cout << c.out << "\n";
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, CommonOptions& common, int& status) {
  auto o = std::make_shared<view::ViewOptions>();
  auto* v = app.add_subcommand(
      "view", "Serve a web page with the robot in 3D and live plots (joint_state, odometry, run progress, champion)");
  v->add_option("--port", o->port, "TCP port (0 = any free port; the URL is printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  v->add_option("--bind", o->bind,
                "Address to listen on (loopback by default: the page has no access control; another address needs "
                "--allow-remote)")
      ->capture_default_str();
  v->add_flag("--allow-remote", o->allow_remote,
              "Allow a --bind address other than loopback (anyone who reaches it reads the telemetry)");
  v->add_option("--allow-host", o->allowed_hosts,
                "A host name the page may be loaded as, besides IP addresses and localhost (repeatable): other "
                "Host headers are refused, against DNS rebinding");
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

  auto r = std::make_shared<RenderCommand>();
  auto* rc = app.add_subcommand("render", "Animate a gait for documents: frames from headless Chromium, ffmpeg");
  rc->add_option("file", r->input, "A genome (its trial is run here), a `run --csv` file or an MCAP recording")
      ->required()
      ->check(CLI::ExistingFile);
  rc->add_option("-o,--out", r->out, "gait.gif or gait.mp4")->required();
  rc->add_option("--fps", r->fps, "Frames per second")->check(CLI::Range(1.0, 60.0))->capture_default_str();
  rc->add_option("--size", r->size, "Frame size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  rc->add_option("--config-dir", r->config_dir, "Robot, sim and substrate configs")->check(CLI::ExistingDirectory);
  rc->callback([&status, r] { status = render(*r); });
}

}  // namespace taugait::cli
