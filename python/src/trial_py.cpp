// A trial in this process: the configs of a directory, optionally with an experiment's kind of
// overrides, and a genome's gait scored exactly as a worker or `taugait run --lockstep` scores it.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <taugait/config/config_set.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/experiment/experiment_definition.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/sim/sim_config.hpp>

#include "bindings.hpp"
#include "convert.hpp"

namespace taugait::python {

namespace ev = evolution;
namespace ex = experiment;
namespace fs = std::filesystem;

namespace {

struct Trial {
  std::string config_dir;  // the directory the settings came from
  py::dict overrides;
  gait::GaitSetup setup;  // the method is set per genome
  py::dict config;        // the settings as read: physics, trial, servo, substrate
};

// A temporary directory, removed with this object.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "taugait-trial-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary directory for the overrides");
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// The NEAT file a config directory has (a study's copy may name its own), for write_study_configs.
fs::path neat_file_of(const fs::path& dir) {
  if (fs::exists(dir / "neat" / "paper.yaml")) return dir / "neat" / "paper.yaml";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "neat", ec))
    if (e.path().extension() == ".yaml") return e.path();
  return config::ConfigSet().neat();
}

py::dict read_config(const fs::path& dir) {
  py::dict d;
  for (const ex::ConfigFile& c : ex::kOverridableConfigs) {
    const fs::path file = dir / c.path;
    d[c.key] = from_yaml(
        YAML::Load(config::read_input_file_or_throw<ev::InvalidInput>(file, config::kMaxConfigBytes, "config file")));
  }
  return d;
}

Trial make_trial(std::optional<fs::path> config_dir, std::optional<py::dict> overrides) {
  Trial t;
  t.config_dir = config::ConfigSet(config_dir.value_or(fs::path())).root().string();
  if (!fs::is_directory(t.config_dir)) throw ev::InvalidInput("config_dir '" + t.config_dir + "' is not a directory");
  if (!overrides || overrides->empty()) {
    t.setup = gait::load_gait_setup(ev::Method::tau_hyperneat, t.config_dir);
    t.config = read_config(t.config_dir);
    return t;
  }
  // The overrides an experiment file would make, through the same writer and strict loaders.
  ex::ExperimentDefinition def;
  def.name = "python";
  def.methods = {"tau-hyperneat"};
  std::string known;
  for (const ex::ConfigFile& c : ex::kOverridableConfigs) known += (known.empty() ? "" : ", ") + std::string(c.key);
  for (const auto& [key, value] : *overrides) {
    const std::string k = py::str(key).cast<std::string>();
    bool ok = false;
    for (const ex::ConfigFile& c : ex::kOverridableConfigs) ok = ok || k == c.key;
    if (!ok) throw ev::InvalidInput("overrides: unknown config '" + k + "' (known: " + known + ")");
    if (!py::isinstance<py::dict>(value))
      throw ev::InvalidInput("overrides['" + k + "'] must be a dict of settings, e.g. {'ground_friction': 0.7}");
    def.overrides[k] = to_yaml(value);
  }
  const TempDir tmp;
  ex::write_study_configs(def, "Trial(overrides=...)", t.config_dir, tmp.path, neat_file_of(t.config_dir));
  t.setup = gait::load_gait_setup(ev::Method::tau_hyperneat, tmp.path.string());
  t.config = read_config(tmp.path);
  t.overrides = *overrides;
  return t;
}

struct Outcome {
  sim::TrialResult r;
  std::size_t joints = 0;
};

}  // namespace

void bind_trial(py::module_& m) {
  py::class_<Outcome>(m, "TrialResult", "What one trial scored, and its signals (one row per control tick)")
      .def_property_readonly(
          "fitness", [](const Outcome& o) { return o.r.fitness; }, "F")
      .def_property_readonly(
          "fitness_distance", [](const Outcome& o) { return o.r.fitness_distance; }, "F_d")
      .def_property_readonly(
          "fitness_frequency", [](const Outcome& o) { return o.r.fitness_frequency; }, "F_m")
      .def_property_readonly(
          "distance", [](const Outcome& o) { return o.r.distance; }, "m, planar, start to end")
      .def_property_readonly("fell", [](const Outcome& o) { return o.r.fell; })
      .def_property_readonly(
          "fall_time", [](const Outcome& o) { return o.r.fall_time; }, "s into the trial")
      .def_property_readonly(
          "leg_frequency", [](const Outcome& o) { return array_of(o.r.leg_frequency); }, "phi_i per leg, Hz")
      .def_property_readonly(
          "time", [](const Outcome& o) { return array_of(o.r.signals->time); }, "s, one row per control tick")
      .def_property_readonly(
          "command", [](const Outcome& o) { return matrix_of(o.r.signals->command, o.joints); },
          "(ticks, joints) commanded joint positions, rad")
      .def_property_readonly(
          "position", [](const Outcome& o) { return matrix_of(o.r.signals->position, o.joints); },
          "(ticks, joints) measured joint positions, rad")
      .def_property_readonly(
          "base_position", [](const Outcome& o) { return matrix_of(o.r.signals->base_position, 3); },
          "(ticks, 3) torso position, m")
      .def_property_readonly(
          "base_orientation", [](const Outcome& o) { return matrix_of(o.r.signals->base_orientation, 4); },
          "(ticks, 4) torso quaternion x, y, z, w")
      .def("__repr__", [](const Outcome& o) {
        return "<taugait.TrialResult F " + std::to_string(o.r.fitness) + " (F_d " +
               std::to_string(o.r.fitness_distance) + ", F_m " + std::to_string(o.r.fitness_frequency) +
               "), distance " + std::to_string(o.r.distance) + " m" + (o.r.fell ? ", fell" : "") + ">";
      });

  py::class_<Trial>(m, "Trial",
                    "The simulator set-up of a config directory (default: the built-in configs/), optionally "
                    "changed as an experiment file's `overrides` would change it")
      .def(py::init(&make_trial), py::arg("config_dir") = py::none(), py::arg("overrides") = py::none(),
           "overrides: {'physics': {...}, 'trial': {...}, 'servo': {...}, 'substrate': {...}}; each value "
           "replaces a top-level key of that config file, checked by its strict reader (InvalidInput naming the "
           "key otherwise)")
      .def_readonly("config_dir", &Trial::config_dir)
      .def_readonly("overrides", &Trial::overrides)
      .def_readonly("config", &Trial::config, "The settings in force: physics, trial, servo and substrate, as dicts")
      .def_property_readonly("joint_names", [](const Trial& t) { return t.setup.sim.model.joint_names(); })
      .def(
          "run",
          [](const Trial& t, const ev::GenomeFile& genome) {
            if (genome.method.empty()) throw ev::InvalidInput("the genome names no method");
            gait::GaitSetup s = t.setup;
            s.method = ev::method_from_name(genome.method);
            Outcome o;
            o.joints = s.sim.model.joint_count();
            {
              py::gil_scoped_release release;  // other Python threads run trials meanwhile
              o.r = gait::run_gait_trial(genome.genome, s, true);
            }
            return o;
          },
          py::arg("genome"),
          "One trial of the genome's gait, in this process, bit-identical to a worker's score and to `taugait run "
          "--lockstep` on the same configs. The GIL is released while it runs.");
}

}  // namespace taugait::python
