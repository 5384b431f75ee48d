#include <taugait/gait/score.hpp>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>

namespace taugait::gait {

namespace ev = evolution;

namespace {

constexpr std::array<ScorePart, 4> kParts{{
    {"fitness_distance", [](const Score& s) { return s.fitness_distance; },
     [](Score& s, double v) { s.fitness_distance = v; }},
    {"fitness_frequency", [](const Score& s) { return s.fitness_frequency; },
     [](Score& s, double v) { s.fitness_frequency = v; }},
    {"distance", [](const Score& s) { return s.distance; }, [](Score& s, double v) { s.distance = v; }},
    {"fell", [](const Score& s) { return s.fell ? 1.0 : 0.0; }, [](Score& s, double v) { s.fell = v > 0.5; }, true,
     false},
}};
// The legs come before this part in an outcome's metrics.
constexpr std::size_t kFirstAfterLegs = 3;

// Whether `key` is phi_k for some k < legs.
bool is_leg_below(const std::string& key, std::size_t legs) {
  for (std::size_t k = 0; k < legs; ++k)
    if (key == leg_part_name(k)) return true;
  return false;
}

}  // namespace

std::span<const ScorePart> score_parts() {
  return kParts;
}

std::string leg_part_name(std::size_t leg) {
  return fmt::format("phi_{}", leg);
}

Score score_of(const sim::TrialResult& r) {
  if (r.leg_frequency.size() > kMaxLegs)
    throw BadInput(fmt::format("the trial scores {} legs; a score carries at most {} (trial.yaml: legs)",
                               r.leg_frequency.size(), kMaxLegs));
  Score s;
  s.fitness = r.fitness;
  s.fitness_distance = r.fitness_distance;
  s.fitness_frequency = r.fitness_frequency;
  s.distance = r.distance;
  s.leg_frequency = r.leg_frequency;
  s.fell = r.fell;
  return s;
}

ev::Outcome to_outcome(const Score& s) {
  ev::Outcome o;
  o.fitness = s.fitness;
  o.metrics.reserve(kParts.size() + s.leg_frequency.size());
  for (std::size_t i = 0; i < kParts.size(); ++i) {
    if (i == kFirstAfterLegs) o.metrics.insert(o.metrics.end(), s.leg_frequency.begin(), s.leg_frequency.end());
    o.metrics.push_back(kParts[i].get(s));
  }
  return o;
}

std::string outcome_shape_problem(const ev::Outcome& o) {
  if (!o.error.empty()) return "";
  if (o.metrics.size() < kParts.size() || o.metrics.size() > kParts.size() + kMaxLegs)
    return fmt::format("{} metrics, not a gait score's {} to {} ({}, ..., phi_i per leg, ..., {})", o.metrics.size(),
                       kParts.size(), kParts.size() + kMaxLegs, kParts.front().name, kParts.back().name);
  return "";
}

Score score_of(const ev::Outcome& o) {
  Score s;
  if (!o.error.empty()) return s;
  if (const std::string problem = outcome_shape_problem(o); !problem.empty())
    throw BadInput(fmt::format("an outcome with {}", problem));
  s.fitness = o.fitness;
  const std::size_t legs = o.metrics.size() - kParts.size();
  for (std::size_t i = 0; i < kFirstAfterLegs; ++i) kParts[i].set(s, o.metrics[i]);
  s.leg_frequency.reserve(legs);
  for (std::size_t k = 0; k < legs; ++k) s.leg_frequency.push_back(o.metrics[kFirstAfterLegs + k]);
  for (std::size_t i = kFirstAfterLegs; i < kParts.size(); ++i) kParts[i].set(s, o.metrics[i + legs]);
  return s;
}

std::map<std::string, double> champion_info(const Score& s, std::uint32_t generation) {
  std::map<std::string, double> info{{"fitness", s.fitness}, {"generation", generation}};
  for (const ScorePart& p : kParts)
    if (p.in_champion_file) info[std::string(p.name)] = p.get(s);
  for (std::size_t k = 0; k < s.leg_frequency.size(); ++k) info[leg_part_name(k)] = s.leg_frequency[k];
  return info;
}

ChampionInfo read_champion_info(const ev::GenomeFile& champion, const std::filesystem::path& file) {
  auto at = [&](std::string_view key) {
    const auto it = champion.info.find(std::string(key));
    if (it == champion.info.end())
      throw BadInput(fmt::format("'{}' is not a champion file: its info has no '{}'", file.string(), key));
    return it->second;
  };
  ChampionInfo c;
  c.score.fitness = at("fitness");
  for (const ScorePart& p : kParts)
    if (p.in_champion_file) p.set(c.score, at(p.name));
  std::vector<double>& legs = c.score.leg_frequency;
  while (legs.size() < kMaxLegs)
    if (const auto it = champion.info.find(leg_part_name(legs.size())); it != champion.info.end())
      legs.push_back(it->second);
    else
      break;
  // A leg after a gap would be read as a different robot's score: refused, not dropped.
  for (const auto& [key, value] : champion.info)
    if (key.starts_with("phi_") && !is_leg_below(key, legs.size()))
      throw BadInput(
          fmt::format("'{}': its info has '{}' but no '{}'", file.string(), key, leg_part_name(legs.size())));
  const double g = at("generation");
  if (!(g >= 0 && g <= 4294967295.0 && g == static_cast<double>(static_cast<std::uint32_t>(g))))
    throw BadInput(fmt::format("'{}': generation {} is not a generation number", file.string(), g));
  c.generation = static_cast<std::uint32_t>(g);
  return c;
}

std::string result_json(const Score& s, double fall_time) {
  nlohmann::json j;
  j["fitness"] = s.fitness;
  j["leg_frequency"] = s.leg_frequency;
  for (const ScorePart& p : kParts) {
    if (p.flag)
      j[std::string(p.name)] = p.get(s) > 0.5;
    else
      j[std::string(p.name)] = p.get(s);
  }
  j["fall_time"] = fall_time;
  return j.dump(2) + "\n";
}

Score read_result_file(const std::filesystem::path& file) {
  const std::string text = config::read_input_file_or_throw<BadInput>(file, config::kMaxConfigBytes, "result file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw BadInput(fmt::format("result file '{}' is not JSON: {}", file.string(), e.what()));
  }
  auto node = [&](std::string_view key) {
    const YAML::Node n = root.IsMap() ? root[std::string(key)] : YAML::Node();
    if (!n) throw BadInput(fmt::format("result file '{}' has no '{}'", file.string(), key));
    return n;
  };
  auto number = [&](const YAML::Node& n, std::string_view key) {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw BadInput(fmt::format("result file '{}': '{}' is not a number", file.string(), key));
    }
  };
  Score s;
  s.fitness = number(node("fitness"), "fitness");
  const YAML::Node legs = node("leg_frequency");
  if (!legs.IsSequence() || legs.size() > kMaxLegs)
    throw BadInput(
        fmt::format("result file '{}': 'leg_frequency' is not a list of at most {} numbers", file.string(), kMaxLegs));
  for (const YAML::Node& leg : legs) s.leg_frequency.push_back(number(leg, "leg_frequency"));
  for (const ScorePart& p : kParts) {
    if (p.flag) {
      try {
        p.set(s, node(p.name).as<bool>() ? 1.0 : 0.0);
      } catch (const YAML::Exception&) {
        throw BadInput(fmt::format("result file '{}': '{}' is not true or false", file.string(), p.name));
      }
    } else {
      p.set(s, number(node(p.name), p.name));
    }
  }
  return s;
}

}  // namespace taugait::gait
