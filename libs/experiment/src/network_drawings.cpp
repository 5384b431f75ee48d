#include <taugait/experiment/network_drawings.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include <taugait/config/config_set.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/network_dot.hpp>
#include <taugait/gait/joint_roles.hpp>
#include <taugait/process/child_process.hpp>

namespace taugait::experiment {

namespace ev = taugait::evolution;
namespace fs = std::filesystem;

bool render_dot(const std::string& dot, const fs::path& out, bool fixed_positions, std::string& problem) {
  const std::string ext = out.extension().string();
  // Refused before anything is written: `-o notes.yaml` must not touch notes.dot.
  const bool text_only = ext == ".dot" || ext == ".gv";
  if (!text_only && ext != ".svg" && ext != ".png" && ext != ".pdf") {
    problem = out.string() + ": give a .dot, .gv, .svg, .png or .pdf file";
    return false;
  }
  // The DOT text: the output itself, or kept beside the drawing (x.svg and x.dot).
  const fs::path source = text_only ? out : fs::path(out).replace_extension(".dot");
  {
    std::ofstream f(source);
    f << dot;
    if (!f) {
      problem = "cannot write " + source.string();
      return false;
    }
  }
  if (text_only) return true;
  const std::string program = fixed_positions ? "neato" : "dot";
  std::vector<std::string> args{program};
  if (fixed_positions) args.push_back("-n2");
  args.insert(args.end(), {"-T" + ext.substr(1), "-o", out.string(), source.string()});
  // Graphviz's own warnings (overlapping nodes and the like) are not ours to show.
  process::SpawnOptions graphviz;
  graphviz.program = program;
  graphviz.silence_stderr = true;
  int status = 0;
  try {
    status = process::run_to_completion(args, graphviz);
  } catch (const process::SpawnError&) {
    problem = "Graphviz's `" + program + "` is not installed (scripts/setup.sh installs it); the DOT text is in " +
              source.string();
    return false;
  }
  if (status != 0) {
    problem = "Graphviz's `" + program + "` failed on " + source.string();
    return false;
  }
  return true;
}

namespace {

ev::Method method_of(const ev::GenomeFile& file) {
  if (file.method.empty())
    throw BadInput(
        "the genome file names no method (hyperneat or tau-hyperneat): cannot tell what its "
        "CPPN outputs mean");
  return ev::method_from_name(file.method);
}

}  // namespace

std::string genome_cppn_dot(const ev::GenomeFile& file, const std::string& name) {
  std::size_t hidden = 0, enabled = 0;
  for (const auto& g : file.genome.nodes) hidden += g.kind == ev::NodeKind::hidden;
  for (const auto& c : file.genome.connections) enabled += c.enabled;
  return ev::cppn_dot(file.genome, method_of(file),
                      fmt::format("{} ({}): {} hidden nodes, {} of {} connections enabled", name, file.method, hidden,
                                  enabled, file.genome.connections.size()));
}

std::string genome_substrate_dot(const ev::GenomeFile& file, const ev::SubstrateLayout& layout,
                                 const std::string& name) {
  const ev::Method method = method_of(file);
  const auto spec = ev::decode(file.genome, method, layout);
  double delay_sum = 0;
  for (const auto* ls : {&spec.input_hidden, &spec.hidden_output}) {
    for (const auto& l : *ls) delay_sum += l.delay;
  }
  const std::size_t n = spec.input_hidden.size() + spec.hidden_output.size();
  std::string title = fmt::format("{} ({}): {} of {} input-hidden and {} of {} hidden-output links expressed", name,
                                  file.method, spec.input_hidden.size(), layout.inputs.size() * layout.hidden.size(),
                                  spec.hidden_output.size(), layout.hidden.size() * layout.outputs.size());
  if (ev::has_delays(method) && n > 0) {
    title += fmt::format(", mean delay {:.2f} ticks", delay_sum / static_cast<double>(n));
  }
  return ev::substrate_dot(spec, layout, method, title);
}

std::string champion_drawing(const StudyRun& run, const std::string& what) {
  return fmt::format("figures/networks/{}-{}-{}.svg", run.method, run.index, what);
}

bool draw_champion_networks(const fs::path& study_dir, const StudyAnalysis& a) {
  fs::create_directories(study_dir / "figures" / "networks");
  // One substrate for every method and run (the path gait::load_gait_setup reads it from).
  const auto layout = gait::load_gait_substrate(config::ConfigSet(a.plan.config_dir).substrate());
  for (const auto& r : a.runs) {
    const ev::GenomeFile file = ev::load_genome(r.run.dir / "champion.genome.yaml");
    const std::string name = fmt::format("{} run {} champion", r.run.method, r.run.index);
    std::string problem;
    if (!render_dot(genome_cppn_dot(file, name), study_dir / champion_drawing(r.run, "cppn"), false, problem) ||
        !render_dot(genome_substrate_dot(file, layout, name), study_dir / champion_drawing(r.run, "substrate"), true,
                    problem)) {
      spdlog::warn("champion drawings not made: {}", problem);
      return false;
    }
  }
  return true;
}

}  // namespace taugait::experiment
