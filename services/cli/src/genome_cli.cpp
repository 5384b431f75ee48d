#include <taugait/cli/genome_cli.hpp>

#include <fmt/format.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include <taugait/evolution/network_dot.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/sim/sim_config.hpp>

extern char** environ;

namespace taugait::cli {

namespace ev = taugait::evolution;
namespace fs = std::filesystem;

namespace {

struct DrawOptions {
  std::string genome, out, config_dir;
  bool substrate = false;
};

// Runs a Graphviz layout program on `dot_file`; its exit status (127: not found).
int graphviz(const std::string& program, const std::string& format, const std::string& dot_file,
             const std::string& out) {
  std::vector<std::string> args{program};
  if (program == "neato") args.push_back("-n2");  // the substrate's positions are fixed
  args.insert(args.end(), {"-T" + format, "-o", out, dot_file});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return 127;
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

int draw(const DrawOptions& o) {
  const ev::GenomeFile file = ev::load_genome(o.genome);
  if (file.method.empty()) {
    spdlog::error("{} names no method (hyperneat or tau-hyperneat): cannot tell what its CPPN outputs mean", o.genome);
    return 1;
  }
  const ev::Method method = ev::method_from_name(file.method);
  std::string text;
  const std::string name = fs::path(o.genome).filename().string();
  if (o.substrate) {
    const std::string dir = o.config_dir.empty() ? sim::config_dir() : o.config_dir;
    const auto layout = ev::load_substrate_layout(fs::path(dir) / "substrate" / "quadratot.yaml");
    const auto spec = ev::decode(file.genome, method, layout);
    double delay_sum = 0;
    for (const auto* ls : {&spec.input_hidden, &spec.hidden_output}) {
      for (const auto& l : *ls) delay_sum += l.delay;
    }
    const std::size_t n = spec.input_hidden.size() + spec.hidden_output.size();
    std::string title = fmt::format("{} ({}): {} of {} input-hidden and {} of {} hidden-output links expressed", name,
                                    file.method, spec.input_hidden.size(), layout.inputs.size() * layout.hidden.size(),
                                    spec.hidden_output.size(), layout.hidden.size() * layout.outputs.size());
    if (method == ev::Method::tau_hyperneat && n > 0) {
      title += fmt::format(", mean delay {:.2f} ticks", delay_sum / static_cast<double>(n));
    }
    text = ev::substrate_dot(spec, layout, method, title);
  } else {
    std::size_t hidden = 0, enabled = 0;
    for (const auto& g : file.genome.nodes) hidden += g.kind == ev::NodeKind::hidden;
    for (const auto& c : file.genome.connections) enabled += c.enabled;
    text = ev::cppn_dot(file.genome, method,
                        fmt::format("{} ({}): {} hidden nodes, {} of {} connections enabled", name, file.method, hidden,
                                    enabled, file.genome.connections.size()));
  }
  const std::string ext = fs::path(o.out).extension().string();
  if (ext == ".dot" || ext == ".gv") {
    std::ofstream(o.out) << text;
    return std::ofstream(o.out, std::ios::app) ? 0 : 1;
  }
  if (ext != ".svg" && ext != ".png" && ext != ".pdf") {
    spdlog::error("--out {}: give a .dot, .svg, .png or .pdf file", o.out);
    return 1;
  }
  const fs::path dot_file = fs::path(o.out).replace_extension(".dot");
  {
    std::ofstream f(dot_file);
    f << text;
    if (!f) {
      spdlog::error("cannot write {}", dot_file.string());
      return 1;
    }
  }
  const int rc = graphviz(o.substrate ? "neato" : "dot", ext.substr(1), dot_file.string(), o.out);
  if (rc == 127) {
    spdlog::error("Graphviz is not installed (scripts/setup.sh installs it); the DOT text is in {}", dot_file.string());
    return 1;
  }
  if (rc != 0) {
    spdlog::error("Graphviz failed ({}) on {}", rc, dot_file.string());
    return 1;
  }
  std::cout << o.out << " (and its DOT source " << dot_file.string() << ")\n";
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
  d->add_option("--config-dir", o->config_dir, "Where substrate/quadratot.yaml is [default: the built-in configs/]")
      ->check(CLI::ExistingDirectory);
  d->callback([&status, o] { status = draw(*o); });
}

}  // namespace taugait::cli
