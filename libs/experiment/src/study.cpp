#include <taugait/experiment/study.hpp>

#include <yaml-cpp/yaml.h>

#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/experiment/experiment_definition.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;

std::vector<StudyRun> study_runs(const StudyPlan& plan, const fs::path& study_dir) {
  std::vector<StudyRun> runs;
  for (const auto& method : plan.methods) {
    for (std::uint32_t k = 1; k <= plan.runs; ++k) {
      StudyRun r{method, k, plan.seed + k - 1, {}};
      r.dir = study_dir / r.id();
      runs.push_back(r);
    }
  }
  return runs;
}

namespace {
// Paths in study.yaml are relative to the study directory, so a study can be moved or committed.
std::string relative_to(const fs::path& dir, const std::string& path) {
  if (path.empty()) return path;
  std::error_code ec;
  const fs::path r = fs::proximate(fs::absolute(path), fs::absolute(dir), ec);
  return ec ? path : r.generic_string();
}
std::string resolved_from(const fs::path& dir, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return fs::absolute(dir / path).lexically_normal().string();
}
}  // namespace

void write_study_file(const fs::path& study_dir, const StudyPlan& p) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "taugait_study" << YAML::Value << 1;
  e << YAML::Key << "name" << YAML::Value << p.name;
  e << YAML::Key << "methods" << YAML::Value << YAML::Flow << p.methods;
  e << YAML::Key << "runs" << YAML::Value << p.runs;
  e << YAML::Key << "generations" << YAML::Value << p.generations;
  e << YAML::Key << "population" << YAML::Value << p.population;
  e << YAML::Key << "seed" << YAML::Value << p.seed;
  e << YAML::Comment("run k of every method uses seed + k - 1");
  if (!p.description.empty()) e << YAML::Key << "description" << YAML::Value << p.description;
  e << YAML::Key << "primary_endpoint" << YAML::Value << p.primary_endpoint;
  e << YAML::Key << "neat_config" << YAML::Value << relative_to(study_dir, p.neat_config);
  e << YAML::Key << "config_dir" << YAML::Value << relative_to(study_dir, p.config_dir);
  e << YAML::Comment("paths relative to this file's directory");
  if (!p.source_commit.empty()) e << YAML::Key << "source_commit" << YAML::Value << p.source_commit;
  if (!p.setup_fingerprint.empty()) e << YAML::Key << "setup_fingerprint" << YAML::Value << p.setup_fingerprint;
  if (!p.neat_config_hash.empty()) e << YAML::Key << "neat_config_hash" << YAML::Value << p.neat_config_hash;
  e << YAML::EndMap;
  evolution::write_file_atomically(study_dir / "study.yaml", std::string(e.c_str()) + "\n");
}

StudyPlan read_study_file(const fs::path& study_dir) {
  const fs::path file = study_dir / "study.yaml";
  if (!fs::exists(file)) {
    throw BadInput("'" + study_dir.string() + "' is not a study directory: it has no study.yaml");
  }
  YAML::Node n;
  try {
    n = YAML::Load(config::read_input_file_or_throw<BadInput>(file, 1u << 20, "study file"));
  } catch (const YAML::Exception& e) {
    throw BadInput("cannot read '" + file.string() + "': " + e.what());
  }
  StudyPlan p;
  const char* field = "";
  try {
    field = "name";
    p.name = n[field].as<std::string>();
    field = "methods";
    p.methods = n[field].as<std::vector<std::string>>();
    field = "runs";
    p.runs = n[field].as<std::uint32_t>();
    field = "generations";
    p.generations = n[field].as<std::uint32_t>();
    field = "population";
    p.population = n[field].as<std::uint32_t>();
    field = "seed";
    p.seed = n[field].as<std::uint64_t>();
    field = "neat_config";
    p.neat_config = resolved_from(study_dir, n[field].as<std::string>());
    field = "config_dir";
    p.config_dir = resolved_from(study_dir, n[field].as<std::string>());
    for (auto [key, value] :
         {std::pair{"source_commit", &p.source_commit}, std::pair{"setup_fingerprint", &p.setup_fingerprint},
          std::pair{"neat_config_hash", &p.neat_config_hash}, std::pair{"description", &p.description},
          std::pair{"primary_endpoint", &p.primary_endpoint}}) {
      field = key;
      if (n[key]) *value = n[key].as<std::string>();
    }
  } catch (const YAML::Exception& e) {
    throw BadInput("'" + file.string() + "': field '" + field + "' is missing or malformed");
  }
  for (const auto& m : p.methods) {
    try {
      evolution::method_from_name(m);
    } catch (const BadInput& e) {
      throw BadInput("'" + file.string() + "': " + e.what());
    }
  }
  try {
    endpoint_from_name(p.primary_endpoint);
  } catch (const BadInput& e) {
    throw BadInput("'" + file.string() + "': " + e.what());
  }
  if (p.methods.empty() || p.runs == 0 || p.generations == 0 || p.population < 2) {
    throw BadInput("'" + file.string() + "': needs a method, a run, a generation and 2 genomes");
  }
  return p;
}

RunProvenance read_run_provenance(const fs::path& run_dir) {
  const fs::path file = run_dir / "run.yaml";
  RunProvenance p;
  try {
    // The checksum line is a YAML comment; the run file's own reader checks it when a run resumes.
    const YAML::Node root =
        YAML::Load(config::read_input_file_or_throw<BadInput>(file, config::kMaxConfigBytes, "run file"));
    for (const auto& s : root["sessions"]) {
      p.commits.push_back(s["commit"] ? s["commit"].as<std::string>() : "");
      p.other_binary = p.other_binary || (s["other_binary"] && s["other_binary"].as<bool>());
    }
  } catch (const YAML::Exception& e) {
    throw BadInput("'" + file.string() + "' is not a readable run file: " + e.msg);
  }
  return p;
}

std::uint32_t finished_generations(const fs::path& run_dir) {
  if (!evolution::has_run_checkpoint(run_dir)) return 0;
  return evolution::load_run_checkpoint(run_dir).checkpoint.state.generation;
}

}  // namespace taugait::experiment
