#include <taugait/gait/score.hpp>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>

namespace taugait::gait {

namespace ev = evolution;

namespace {

template <std::size_t Leg>
constexpr ScorePart leg_part(std::string_view name) {
  return {name, [](const Score& s) { return s.leg_frequency[Leg]; },
          [](Score& s, double v) { s.leg_frequency[Leg] = v; }, static_cast<int>(Leg)};
}

constexpr std::array<ScorePart, 4 + kLegs> kParts{{
    {"fitness_distance", [](const Score& s) { return s.fitness_distance; },
     [](Score& s, double v) { s.fitness_distance = v; }},
    {"fitness_frequency", [](const Score& s) { return s.fitness_frequency; },
     [](Score& s, double v) { s.fitness_frequency = v; }},
    {"distance", [](const Score& s) { return s.distance; }, [](Score& s, double v) { s.distance = v; }},
    leg_part<0>("phi_0"),
    leg_part<1>("phi_1"),
    leg_part<2>("phi_2"),
    leg_part<3>("phi_3"),
    leg_part<4>("phi_4"),
    {"fell", [](const Score& s) { return s.fell ? 1.0 : 0.0; }, [](Score& s, double v) { s.fell = v > 0.5; }, -1, true,
     false},
}};
static_assert(kLegs == 5, "kParts lists phi_0..phi_4");

}  // namespace

std::span<const ScorePart> score_parts() {
  return kParts;
}

Score score_of(const sim::TrialResult& r) {
  if (r.leg_frequency.size() > kLegs)
    throw BadInput(fmt::format("the trial scores {} legs; a score carries at most {} (trial.yaml: legs)",
                               r.leg_frequency.size(), kLegs));
  Score s;
  s.fitness = r.fitness;
  s.fitness_distance = r.fitness_distance;
  s.fitness_frequency = r.fitness_frequency;
  s.distance = r.distance;
  for (std::size_t i = 0; i < r.leg_frequency.size(); ++i) s.leg_frequency[i] = r.leg_frequency[i];
  s.fell = r.fell;
  return s;
}

ev::Outcome to_outcome(const Score& s) {
  ev::Outcome o;
  o.fitness = s.fitness;
  o.metrics.reserve(kParts.size());
  for (const ScorePart& p : kParts) o.metrics.push_back(p.get(s));
  return o;
}

Score score_of(const ev::Outcome& o) {
  Score s;
  if (!o.error.empty()) return s;
  if (o.metrics.size() != kParts.size())
    throw BadInput(fmt::format("an outcome with {} metrics is not a gait score (which has {}: {}, ...)",
                               o.metrics.size(), kParts.size(), kParts[0].name));
  s.fitness = o.fitness;
  for (std::size_t i = 0; i < kParts.size(); ++i) kParts[i].set(s, o.metrics[i]);
  return s;
}

std::map<std::string, double> champion_info(const Score& s, std::uint32_t generation) {
  std::map<std::string, double> info{{"fitness", s.fitness}, {"generation", generation}};
  for (const ScorePart& p : kParts)
    if (p.in_champion_file) info[std::string(p.name)] = p.get(s);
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
  const double g = at("generation");
  if (!(g >= 0 && g <= 4294967295.0 && g == static_cast<double>(static_cast<std::uint32_t>(g))))
    throw BadInput(fmt::format("'{}': generation {} is not a generation number", file.string(), g));
  c.generation = static_cast<std::uint32_t>(g);
  return c;
}

std::string result_json(const Score& s, double fall_time) {
  nlohmann::json j;
  j["fitness"] = s.fitness;
  j["leg_frequency"] = nlohmann::json::array();
  for (const ScorePart& p : kParts) {
    if (p.leg >= 0)
      j["leg_frequency"].push_back(p.get(s));
    else if (p.flag)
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
  if (!legs.IsSequence() || legs.size() != kLegs)
    throw BadInput(fmt::format("result file '{}': 'leg_frequency' is not a list of {}", file.string(), kLegs));
  for (const ScorePart& p : kParts) {
    if (p.leg >= 0) {
      p.set(s, number(legs[static_cast<std::size_t>(p.leg)], "leg_frequency"));
    } else if (p.flag) {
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
