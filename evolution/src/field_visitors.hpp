// The visitors of config/field_visitor.hpp, with what evolution's configs need beyond them:
// counts (unsigned) and a non-empty list of choices (NEAT's activation functions). Private to
// evolution/src: NeatConfig's and SubstrateLayout's field lists are visited with these.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <taugait/config/field_visitor.hpp>

namespace taugait::evolution {

struct ReadEvolutionFields : config::ReadFields {
  void count(const char* key, std::uint32_t& field, int lo, int hi) {
    field = static_cast<std::uint32_t>(reader.integer(key, static_cast<int>(field), lo, hi));
  }
  template <class E>
  void choices(const char* key, std::vector<E>& field, const std::map<std::string, E>& options) {
    const YAML::Node list = reader.node(key);
    if (!list) return;
    if (!list.IsSequence() || list.size() == 0) reader.fail(key, "expected a non-empty list");
    field.clear();
    for (const auto& n : list) {
      const std::string s = n.IsScalar() ? n.Scalar() : "";
      const auto it = options.find(s);
      if (it == options.end()) {
        std::string known;
        for (const auto& [name, value] : options) known += (known.empty() ? "" : ", ") + name;
        reader.fail(key, "'" + s + "' is not one of " + known);
      }
      field.push_back(it->second);
    }
  }
};

struct WriteEvolutionFields : config::WriteFields {
  void count(const char* key, std::uint32_t field, int, int) { map[key] = field; }
  template <class E>
  void choices(const char* key, const std::vector<E>& field, const std::map<std::string, E>& options) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const E f : field)
      for (const auto& [name, value] : options)
        if (value == f) list.push_back(name);
    map[key] = list;
  }
};

}  // namespace taugait::evolution
