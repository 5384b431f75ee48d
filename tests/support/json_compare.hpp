// Compares two decoded messages (YAML/JSON trees) field by field: numbers as numbers (64-bit
// integers exactly, others as doubles, so "18446744073709551615" and 18446744073709551615 agree),
// maps key by key in both directions, sequences element by element.
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <string>
#include <vector>

namespace taugait::test {

// The JSON documents of `out`, one per line (lines that do not start with '{' are skipped: logs).
inline std::vector<YAML::Node> json_lines(const std::string& out) {
  std::vector<YAML::Node> nodes;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.front() == '{') nodes.push_back(YAML::Load(l));
  }
  return nodes;
}

inline void expect_same_tree(const YAML::Node& ours, const YAML::Node& theirs, const std::string& path) {
  ASSERT_EQ(ours.Type(), theirs.Type()) << path;
  if (ours.IsMap()) {
    EXPECT_EQ(ours.size(), theirs.size()) << path << ": fields differ";
    for (const auto& kv : ours) {
      const std::string key = kv.first.as<std::string>();
      ASSERT_TRUE(theirs[key]) << path << "." << key << " is missing from the decoded message";
      expect_same_tree(kv.second, theirs[key], path + "." + key);
    }
  } else if (ours.IsSequence()) {
    ASSERT_EQ(ours.size(), theirs.size()) << path;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      expect_same_tree(ours[i], theirs[i], path + "[" + std::to_string(i) + "]");
    }
  } else if (ours.IsScalar()) {
    const std::string a = ours.as<std::string>(), b = theirs.as<std::string>();
    if (a == b) return;
    unsigned long long ua = 0, ub = 0;
    long long ia = 0, ib = 0;
    double da = 0, db = 0;
    bool ba = false, bb = false;
    if (YAML::convert<unsigned long long>::decode(ours, ua) && YAML::convert<unsigned long long>::decode(theirs, ub)) {
      EXPECT_EQ(ua, ub) << path;
    } else if (YAML::convert<long long>::decode(ours, ia) && YAML::convert<long long>::decode(theirs, ib)) {
      EXPECT_EQ(ia, ib) << path;
    } else if (YAML::convert<bool>::decode(ours, ba) && YAML::convert<bool>::decode(theirs, bb)) {
      EXPECT_EQ(ba, bb) << path;
    } else if (YAML::convert<double>::decode(ours, da) && YAML::convert<double>::decode(theirs, db)) {
      EXPECT_EQ(da, db) << path;
    } else {
      EXPECT_EQ(a, b) << path;
    }
  }
}

}  // namespace taugait::test
