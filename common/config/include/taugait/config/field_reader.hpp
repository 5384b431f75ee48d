// Reads the fields of one YAML mapping strictly: every accessor names the key in its error
// (ConfigError: "<origin>: key 'k': ..."), and finish() refuses keys nobody asked for, so a typo
// in a config file is an error instead of a silently ignored setting.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <taugait/errors/errors.hpp>

namespace taugait::config {

struct ConfigError : BadInput {
  using BadInput::BadInput;
};

// Parses a file (or text) into a mapping; a missing file, an empty file or bad YAML is a
// ConfigError. A FieldReader refuses a key that appears twice.
YAML::Node load_file(const std::string& path);
YAML::Node load_text(const std::string& text, const std::string& origin);
// load_text, refusing an empty document as load_file does (it would mean "all defaults").
YAML::Node load_settings(const std::string& text, const std::string& origin);

class FieldReader {
 public:
  FieldReader(const YAML::Node& map, std::string origin);

  double number(const std::string& key, double fallback, double lo, double hi);
  int integer(const std::string& key, int fallback, int lo, int hi);
  bool flag(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  template <class E>
  E choice(const std::string& key, E fallback, const std::map<std::string, E>& options);
  // `n` (a value under `key`, e.g. a list entry) as one of `options`; fails naming them otherwise.
  template <class E>
  E choice_of(const std::string& key, const YAML::Node& n, const std::map<std::string, E>& options) const;
  // The raw node (marked as read), or an undefined node when absent.
  YAML::Node node(const std::string& key);
  bool has(const std::string& key) const { return map_[key].IsDefined(); }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // Throws for the first key that no accessor asked for.
  void finish() const;

 private:
  YAML::Node map_;
  std::string origin_;
  std::set<std::string> used_;
};

template <class E>
E FieldReader::choice(const std::string& key, E fallback, const std::map<std::string, E>& options) {
  const YAML::Node n = node(key);
  return n ? choice_of(key, n, options) : fallback;
}

template <class E>
E FieldReader::choice_of(const std::string& key, const YAML::Node& n, const std::map<std::string, E>& options) const {
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  auto it = options.find(s);
  if (it == options.end()) {
    std::string known;
    for (const auto& [k, v] : options) known += (known.empty() ? "" : ", ") + k;
    fail(key, "'" + s + "' is not one of " + known);
  }
  return it->second;
}

}  // namespace taugait::config
