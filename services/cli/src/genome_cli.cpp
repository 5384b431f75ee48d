#include <taugait/cli/genome_cli.hpp>

#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include <taugait/config/config_set.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate_file.hpp>
#include <taugait/experiment/network_drawings.hpp>
#include <taugait/gait/joint_roles.hpp>

namespace taugait::cli {

namespace ev = taugait::evolution;
namespace fs = std::filesystem;

namespace {

struct DrawOptions {
  std::string genome, out, config_dir, layout;
  bool substrate = false;
};

int draw(const DrawOptions& o) {
  const ev::GenomeFile file = ev::load_genome(o.genome);
  if (file.method.empty()) {
    spdlog::error("{} names no method (hyperneat or tau-hyperneat): cannot tell what its CPPN outputs mean", o.genome);
    return 1;
  }
  const std::string name = fs::path(o.genome).filename().string();
  std::string text;
  if (o.substrate) {
    // A layout of its own (another robot's) has as many joints as output cells.
    ev::SubstrateLayout layout;
    if (o.layout.empty()) {
      layout = gait::load_gait_substrate(config::ConfigSet(o.config_dir).substrate());
    } else {
      layout = ev::load_substrate_layout(o.layout);
      gait::check_joint_roles(layout, layout.outputs.size(), o.layout);
    }
    text = experiment::genome_substrate_dot(file, layout, name);
  } else {
    text = experiment::genome_cppn_dot(file, name);
  }
  std::string problem;
  if (!experiment::render_dot(text, o.out, o.substrate, problem)) {
    spdlog::error("{}", problem);
    return 1;
  }
  std::cout << o.out << "\n";
  return 0;
}

}  // namespace

void add_genome_commands(CLI::App& app, int& status) {
  auto* g = app.add_subcommand("genome", "Look at genome files");
  g->require_subcommand(1);
  auto o = std::make_shared<DrawOptions>();
  auto* d = g->add_subcommand("draw", "Draw a genome's CPPN, or the substrate it decodes to, with Graphviz");
  d->add_option("file", o->genome, "Genome file (e.g. runs/<run>/champion.genome.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  d->add_option("-o,--out", o->out, "Output: .svg, .png, .pdf (Graphviz) or .dot (the text only)")->required();
  d->add_flag("--substrate", o->substrate,
              "Draw the decoded substrate at its grid coordinates: expressed links, weights, delays");
  d->add_option("--config-dir", o->config_dir, "Where the robot's substrate is [default: the built-in configs/]")
      ->check(CLI::ExistingDirectory);
  d->add_option("--layout", o->layout,
                "With --substrate: the substrate file to decode onto, e.g. configs/robots/hexapod/substrate.yaml "
                "[default: the config dir's, of the robot --robot names]")
      ->check(CLI::ExistingFile);
  d->callback([&status, o] { status = draw(*o); });
}

}  // namespace taugait::cli
