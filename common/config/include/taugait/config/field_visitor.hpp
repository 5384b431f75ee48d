// One field list per config struct, after Drake's Serialize(Archive*): a struct's fields are
// named once, in a function template `visit_fields(visitor, params)` that calls
// visitor.number / .integer / .count / .flag with (key, member, lower bound, upper bound) for each,
// and .choice / .choices / .index_lists for the rest. The loader, cache keys and writers are
// visitors, so a field added to the list is read, keyed and written alike, and one left out of
// it is refused as an unknown key by the loader.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <taugait/config/field_reader.hpp>

namespace taugait::config {

// Reads each field from a FieldReader (its default kept when absent; out of range refused).
struct ReadFields {
  FieldReader& reader;
  void number(const char* key, double& field, double lo, double hi) { field = reader.number(key, field, lo, hi); }
  void integer(const char* key, int& field, int lo, int hi) { field = reader.integer(key, field, lo, hi); }
  void count(const char* key, std::uint32_t& field, int lo, int hi) {
    field = static_cast<std::uint32_t>(reader.integer(key, static_cast<int>(field), lo, hi));
  }
  void flag(const char* key, bool& field) { field = reader.flag(key, field); }
  template <class E>
  void choice(const char* key, E& field, const std::map<std::string, E>& options) {
    field = reader.choice(key, field, options);
  }
  // A non-empty list, each entry one of `options`.
  template <class E>
  void choices(const char* key, std::vector<E>& field, const std::map<std::string, E>& options) {
    const YAML::Node list = reader.node(key);
    if (!list) return;
    if (!list.IsSequence() || list.size() == 0) reader.fail(key, "expected a non-empty list");
    field.clear();
    for (const auto& n : list) field.push_back(reader.choice_of(key, n, options));
  }
  // A non-empty list of non-empty lists of integers in [0, max] (e.g. joints per leg).
  void index_lists(const char* key, std::vector<std::vector<int>>& field, int max);
};

// Writes each field as `key: value` (doubles shortest-exact) into a YAML map.
struct WriteFields {
  YAML::Node& map;
  template <class T>
  void number(const char* key, const T& field, double, double) {
    map[key] = field;
  }
  void integer(const char* key, int field, int, int) { map[key] = field; }
  void count(const char* key, std::uint32_t field, int, int) { map[key] = field; }
  void flag(const char* key, bool field) { map[key] = field; }
  template <class E>
  void choice(const char* key, E field, const std::map<std::string, E>& options) {
    for (const auto& [name, value] : options)
      if (value == field) map[key] = name;
  }
  template <class E>
  void choices(const char* key, const std::vector<E>& field, const std::map<std::string, E>& options) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const E f : field)
      for (const auto& [name, value] : options)
        if (value == f) list.push_back(name);
    map[key] = list;
  }
  void index_lists(const char* key, const std::vector<std::vector<int>>& field, int) { map[key] = field; }
};

}  // namespace taugait::config
