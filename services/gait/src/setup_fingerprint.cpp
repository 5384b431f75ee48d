#include <taugait/gait/setup_fingerprint.hpp>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <sstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::gait {

namespace {

// The files load_gait_setup and load_sim_setup read, in a fixed order.
const char* const kFiles[] = {"robot/quadratot.urdf", "robot/ax12a.yaml", "sim/bullet.yaml", "sim/trial.yaml",
                              "substrate/quadratot.yaml"};

// A YAML node as text with map keys sorted: equal for equal content, whatever the layout.
void canonical(const YAML::Node& n, std::string& out, const std::string& skip_top_keys = "") {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: out += "s" + std::to_string(n.Scalar().size()) + ":" + n.Scalar(); break;
    case YAML::NodeType::Sequence:
      out += "[";
      for (const auto& e : n) canonical(e, out), out += ",";
      out += "]";
      break;
    case YAML::NodeType::Map: {
      std::map<std::string, YAML::Node> sorted;
      for (const auto& kv : n) {
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "?";
        if (!skip_top_keys.empty() && skip_top_keys.find(" " + k + " ") != std::string::npos) continue;
        sorted[k] = kv.second;
      }
      out += "{";
      for (const auto& [k, v] : sorted) {
        out += k + "=";
        canonical(v, out);
        out += ";";
      }
      out += "}";
      break;
    }
    default: out += "~";
  }
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw evolution::InvalidInput("cannot read '" + path + "' for the set-up fingerprint");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, std::string> parts_of(const std::string& fingerprint) {
  std::map<std::string, std::string> parts;
  std::istringstream in(fingerprint);
  for (std::string item; in >> item;) {
    const auto eq = item.find('=');
    if (eq != std::string::npos) parts[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return parts;
}

}  // namespace

std::string setup_fingerprint(const std::string& config_dir) {
  const std::string dir = config_dir.empty() ? sim::config_dir() : config_dir;
  std::string out;
  for (const char* file : kFiles) {
    const std::string path = dir + "/" + file;
    const std::string text = read(path);
    std::string content = text;
    if (std::string(file).ends_with(".yaml")) {
      content.clear();
      try {
        // Requests carry the trial's duration and rate; the worker uses theirs.
        canonical(YAML::Load(text), content, std::string(file) == "sim/trial.yaml" ? " duration control_rate " : "");
      } catch (const YAML::Exception& e) {
        throw evolution::InvalidInput("'" + path + "' is not valid YAML: " + e.msg);
      }
    }
    out +=
        fmt::format("{}{}={:08x}", out.empty() ? "" : " ", file, static_cast<std::uint32_t>(evolution::fnv1a(content)));
  }
  return out;
}

std::string fingerprint_difference(const std::string& mine, const std::string& theirs) {
  const auto a = parts_of(mine), b = parts_of(theirs);
  std::string differ;
  bool same_files = a.size() == b.size();
  for (const auto& [file, hash] : a) {
    auto it = b.find(file);
    if (it == b.end()) {
      same_files = false;
      continue;
    }
    if (it->second != hash) differ += (differ.empty() ? "" : ", ") + file;
  }
  if (!same_files) return "the fingerprint's form";
  return differ;
}

}  // namespace taugait::gait
