#include <taugait/experiment/experiment_definition.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <taugait/config/config_set.hpp>
#include <taugait/config/field_reader.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/gait/gait.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;

std::string endpoint_name(PrimaryEndpoint e) {
  switch (e) {
    case PrimaryEndpoint::last20_mean: return "last20_mean";
    case PrimaryEndpoint::final_best: return "final_best";
    case PrimaryEndpoint::robust_top10: return "robust_top10";
  }
  return "?";
}

PrimaryEndpoint endpoint_from_name(const std::string& name) {
  for (auto e : {PrimaryEndpoint::last20_mean, PrimaryEndpoint::final_best, PrimaryEndpoint::robust_top10})
    if (name == endpoint_name(e)) return e;
  throw BadInput("unknown primary endpoint '" + name + "' (last20_mean, final_best, robust_top10)");
}

namespace {

std::string read_all(const fs::path& p) {
  return config::read_input_file_or_throw<BadInput>(p, config::kMaxConfigBytes, "experiment file");
}

std::uint32_t whole(config::FieldReader& r, const std::string& key, std::uint32_t fallback, int lo, int hi) {
  return static_cast<std::uint32_t>(r.integer(key, static_cast<int>(fallback), lo, hi));
}

// The base file with `changes` set at its top level, as YAML text that says where it came from.
std::string overridden(const std::string& base_text, const std::string& base_name, const YAML::Node& changes,
                       const std::string& experiment) {
  YAML::Node n = YAML::Load(base_text);
  for (auto it = changes.begin(); it != changes.end(); ++it) n[it->first.Scalar()] = it->second;
  YAML::Emitter e;
  e << n;
  std::string keys;
  for (auto it = changes.begin(); it != changes.end(); ++it) keys += (keys.empty() ? "" : ", ") + it->first.Scalar();
  return "# Written by `taugait experiment` for the experiment '" + experiment + "': " + base_name +
         " with these keys changed: " + keys + ".\n" + e.c_str() + "\n";
}

}  // namespace

ExperimentDefinition load_experiment(const fs::path& file) {
  const std::string origin = file.string();
  ExperimentDefinition d;
  try {
    config::FieldReader r(config::load_file(origin), origin);
    d.name = r.text("name", file.stem().string());
    d.description = r.text("description", "");
    if (const YAML::Node m = r.node("methods")) {
      if (!m.IsSequence() || m.size() == 0) r.fail("methods", "expected a list of methods");
      d.methods.clear();
      for (const auto& x : m) {
        const std::string name = x.IsScalar() ? x.Scalar() : "";
        try {
          evolution::method_from_name(name);
        } catch (const BadInput& e) {
          r.fail("methods", e.what());
        }
        if (std::count(d.methods.begin(), d.methods.end(), name)) r.fail("methods", "'" + name + "' appears twice");
        d.methods.push_back(name);
      }
    }
    d.runs = whole(r, "runs", d.runs, 1, 1000);
    d.generations = whole(r, "generations", d.generations, 1, 100000);
    d.population = whole(r, "population", d.population, 2, 100000);
    d.seed = whole(r, "seed", static_cast<std::uint32_t>(d.seed), 0, 1 << 30);
    try {
      d.primary_endpoint = endpoint_from_name(r.text("primary_endpoint", endpoint_name(d.primary_endpoint)));
    } catch (const BadInput& e) {
      r.fail("primary_endpoint", e.what());
    }
    d.neat = r.text("neat", d.neat);
    if (d.neat.find('/') != std::string::npos) r.fail("neat", "names a file in configs/neat/, not a path");
    if (const YAML::Node o = r.node("overrides")) {
      if (!o.IsMap()) r.fail("overrides", "expected a mapping of config names to key: value mappings");
      for (auto it = o.begin(); it != o.end(); ++it) {
        const std::string key = it->first.Scalar();
        const bool known = key == "neat" || std::any_of(std::begin(kOverridableConfigs), std::end(kOverridableConfigs),
                                                        [&](const ConfigFile& c) { return key == c.key; });
        if (!known) r.fail("overrides", "'" + key + "' is not a config (neat, substrate, trial, physics, servo)");
        if (!it->second.IsMap()) r.fail("overrides", "'" + key + "' must be a mapping of keys to new values");
        d.overrides[key] = it->second;
      }
    }
    r.finish();
  } catch (const config::ConfigError& e) {
    throw BadInput(e.what());
  }
  return d;
}

std::vector<std::string> known_experiments(const std::string& config_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(fs::path(config_dir) / "experiments", ec))
    if (f.path().extension() == ".yaml") names.push_back(f.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path find_experiment(const std::string& name_or_file, const std::string& config_dir) {
  const bool is_file =
      name_or_file.find('/') != std::string::npos || (name_or_file.size() > 5 && name_or_file.ends_with(".yaml"));
  fs::path file = is_file ? fs::path(name_or_file) : fs::path(config_dir) / "experiments" / (name_or_file + ".yaml");
  if (fs::is_regular_file(file)) return file;
  std::string known;
  for (const auto& n : known_experiments(config_dir)) known += (known.empty() ? "" : ", ") + n;
  throw BadInput("no experiment '" + name_or_file + "'" + (is_file ? "" : " in " + config_dir + "/experiments") +
                 " (known: " + (known.empty() ? "none" : known) + ")");
}

fs::path write_study_configs(const ExperimentDefinition& e, const fs::path& file, const std::string& base_config_dir,
                             const fs::path& out, const fs::path& neat_file) {
  const fs::path base(base_config_dir);
  const std::string where = "experiment '" + e.name + "' (" + file.string() + ")";
  // A study's copy keeps the layout before robots/, which holds the Quadratot's files only.
  if (const config::ConfigSet set(base_config_dir); set.robot() != config::kDefaultRobot)
    throw BadInput(where + ": studies run on the Quadratot; robot '" + set.robot() +
                   "' (--robot) is not supported by `experiment` yet (use `evolve --robot " + set.robot() + "`)");
  auto write = [&](const std::string& key, const std::string& relative, const fs::path& from = {}) {
    const std::string text = read_all(from.empty() ? base / relative : from);
    fs::create_directories((out / relative).parent_path());
    auto it = e.overrides.find(key);
    evolution::write_file_atomically(out / relative,
                                     it == e.overrides.end() ? text : overridden(text, relative, it->second, e.name));
  };
  write("", std::string(config::config_file::robot_urdf));
  for (const ConfigFile& c : kOverridableConfigs) write(c.key, std::string(c.path));
  const fs::path neat_base = neat_file.empty() ? base / "neat" / e.neat : neat_file;
  if (!fs::exists(neat_base)) throw BadInput(where + ": key 'neat': no " + neat_base.string());
  const fs::path neat = fs::path("neat") / neat_base.filename();
  write("neat", neat.string(), neat_base);
  // Every file through its own strict loader now, not in a worker an hour later.
  try {
    for (const auto& m : e.methods) gait::load_gait_setup(evolution::method_from_name(m), out.string());
    evolution::load_neat_config((out / neat).string());
  } catch (const std::exception& x) {
    throw BadInput(where + ": " + x.what());
  }
  return out / neat;
}

}  // namespace taugait::experiment
