#include <taugait/config/field_reader.hpp>
#include <taugait/config/field_visitor.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <taugait/config/input_file.hpp>

namespace taugait::config {

YAML::Node load_text(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ": not valid YAML (" + e.msg + " at line " + std::to_string(e.mark.line + 1) + ")");
  }
}

YAML::Node load_settings(const std::string& text, const std::string& origin) {
  YAML::Node n = load_text(text, origin);
  // An empty file would silently mean "all built-in defaults", which are not the shipped configs.
  if (n.IsNull() || !n.IsDefined()) throw ConfigError(origin + ": the file has no settings");
  return n;
}

YAML::Node load_file(const std::string& path) {
  return load_settings(read_input_file_or_throw<ConfigError>(path, kMaxConfigBytes, "config file"), path);
}

FieldReader::FieldReader(const YAML::Node& map, std::string origin) : map_(map), origin_(std::move(origin)) {
  if (map_.IsNull() || !map_.IsDefined()) map_ = YAML::Node(YAML::NodeType::Map);
  if (!map_.IsMap()) throw ConfigError(origin_ + ": expected a mapping of settings");
  // yaml-cpp keeps a repeated key and lookups see the first one: refuse it instead.
  std::set<std::string> seen;
  for (const auto& kv : map_) {
    if (kv.first.IsScalar() && !seen.insert(kv.first.Scalar()).second) fail(kv.first.Scalar(), "appears twice");
  }
}

void FieldReader::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(origin_ + ": key '" + key + "': " + what);
}

YAML::Node FieldReader::node(const std::string& key) {
  used_.insert(key);
  return map_[key];
}

double FieldReader::number(const std::string& key, double fallback, double lo, double hi) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    // Whole numbers as such (1000000, not 1e+06), others shortest-exact.
    auto show = [](double x) {
      if (x == std::floor(x) && std::fabs(x) < 1e15) return std::to_string(static_cast<long long>(x));
      char buf[32];
      auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
      return std::string(buf, end);
    };
    fail(key, "value " + show(v) + " is outside [" + show(lo) + ", " + show(hi) + "]");
  }
  return v;
}

int FieldReader::integer(const std::string& key, int fallback, int lo, int hi) {
  const double v = number(key, fallback, lo, hi);
  if (v != std::floor(v)) fail(key, "expected a whole number");
  return static_cast<int>(v);
}

bool FieldReader::flag(const std::string& key, bool fallback) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
}

std::string FieldReader::text(const std::string& key, const std::string& fallback) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  if (!n.IsScalar()) fail(key, "expected text");
  return n.Scalar();
}

void FieldReader::finish() const {
  for (const auto& kv : map_) {
    // A key that is a list, a map or empty names no setting (and would not convert to text).
    if (!kv.first.IsScalar()) fail("(a key that is not a name)", "every key must be a plain setting name");
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) fail(k, "unknown setting");
  }
}

void ReadFields::index_lists(const char* key, std::vector<std::vector<int>>& field, int max) {
  const YAML::Node lists = reader.node(key);
  if (!lists) return;
  if (!lists.IsSequence() || lists.size() == 0) reader.fail(key, "expected a list of index lists");
  field.clear();
  for (const auto& list : lists) {
    if (!list.IsSequence() || list.size() == 0) reader.fail(key, "each entry is a non-empty list of indices");
    std::vector<int> indices;
    for (const auto& j : list) {
      int v = -1;
      try {
        v = j.IsScalar() ? j.as<int>() : -1;
      } catch (const YAML::Exception&) {
        reader.fail(key, "index '" + j.Scalar() + "' is not an integer");
      }
      if (v < 0 || v > max) reader.fail(key, "index " + std::to_string(v) + " is outside 0.." + std::to_string(max));
      indices.push_back(v);
    }
    field.push_back(indices);
  }
}

}  // namespace taugait::config
