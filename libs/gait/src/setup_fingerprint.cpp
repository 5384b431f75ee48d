#include <taugait/gait/setup_fingerprint.hpp>

#include <fmt/format.h>
#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include <taugait/config/config_set.hpp>
#include <taugait/config/fnv1a.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>

namespace taugait::gait {

namespace {

namespace cf = config::config_file;

// A number as the shortest text that reads back to the same double ("0.50", "5e-1" -> "0.5"), or
// nullopt when `text` is not wholly a finite number.
std::optional<std::string> canonical_number(std::string_view text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || !std::isfinite(v)) return std::nullopt;
  if (v == 0) v = 0;  // -0 is 0
  char buf[32];
  const auto [e2, ec2] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, e2);
}

void canonical_scalar(std::string_view text, std::string& out) {
  if (const auto number = canonical_number(text)) {
    out += "n:" + *number;
  } else {
    out += "s" + std::to_string(text.size()) + ":";
    out += text;
  }
}

// A YAML node as text with map keys sorted and numbers by value: equal for equal content,
// whatever the layout, comments or spelling of a number.
void canonical(const YAML::Node& n, std::string& out, const std::string& skip_top_keys = "") {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: canonical_scalar(n.Scalar(), out); break;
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

// An XML element as text: attributes sorted, every whitespace-separated token of an attribute or
// a text node canonical (numbers by value), comments and layout left out.
void canonical_xml(const tinyxml2::XMLElement& e, std::string& out) {
  auto tokens = [&out](const char* text) {
    std::istringstream in(text ? text : "");
    for (std::string t; in >> t;) canonical_scalar(t, out), out += " ";
  };
  out += "<" + std::string(e.Name());
  std::map<std::string, const char*> attributes;
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) attributes[a->Name()] = a->Value();
  for (const auto& [name, value] : attributes) {
    out += " " + name + "=";
    tokens(value);
  }
  out += ">";
  for (const tinyxml2::XMLNode* c = e.FirstChild(); c; c = c->NextSibling()) {
    if (const auto* child = c->ToElement()) {
      canonical_xml(*child, out);
    } else if (const auto* text = c->ToText()) {
      tokens(text->Value());
    }
  }
  out += "</>";
}

std::string read(const std::string& path) {
  return config::read_input_file_or_throw<BadInput>(path, config::kMaxConfigBytes,
                                                    "a config of the set-up fingerprint");
}

// The content that counts: YAML and XML as parsed, anything else as bytes.
std::string content_of(const std::string& file, const std::string& path) {
  const std::string text = read(path);
  std::string content;
  if (file.ends_with(".yaml")) {
    try {
      // Requests carry the trial's duration and rate; the worker uses theirs.
      canonical(YAML::Load(text), content, file == cf::trial ? " duration control_rate " : "");
    } catch (const YAML::Exception& e) {
      throw BadInput("'" + path + "' is not valid YAML: " + e.msg);
    }
  } else if (file.ends_with(".urdf")) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement())
      throw BadInput("'" + path + "' is not valid XML: " + std::string(doc.ErrorStr()));
    canonical_xml(*doc.RootElement(), content);
  } else {
    content = text;
  }
  return content;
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

namespace {
constexpr const char* kLegacyFormat = "fp2";  // the same hashes from the legacy FNV basis

// The first word when it names a form ("fp3"), "" for the oldest fingerprints, which begin with a
// file's part ("robot/quadratot.urdf=…").
std::string form_of(const std::string& fingerprint) {
  const std::string first = fingerprint.substr(0, fingerprint.find(' '));
  return first.find('=') == std::string::npos ? first : "";
}
}  // namespace

std::string setup_fingerprint(const std::string& config_dir, const std::string& like) {
  const config::ConfigSet configs(config_dir);
  const bool legacy = form_of(like) == kLegacyFormat;
  std::string out = legacy ? kLegacyFormat : kFormat;
  // The files load_gait_setup and load_sim_setup read (the robot's among them, by their places:
  // a set-up of another robot differs in its files' names too).
  for (const std::string& file : configs.setup_files()) {
    const std::string content = content_of(file, configs.file(file).string());
    const std::uint64_t h = config::fnv1a64(content, legacy ? config::kLegacyBasis : config::kFnv1aBasis);
    out += fmt::format(" {}={:08x}", file, static_cast<std::uint32_t>(h));
  }
  return out;
}

bool comparable_form(const std::string& fingerprint) {
  const std::string form = form_of(fingerprint);
  return form == kFormat || form == kLegacyFormat;
}

std::string fingerprint_difference(const std::string& mine, const std::string& theirs) {
  if (form_of(mine) != form_of(theirs)) return "the fingerprint's form";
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
