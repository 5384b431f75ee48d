#include <taugait/evolution/serialization.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string_view>
#include <type_traits>

#include <taugait/config/fnv1a.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/config/output_file.hpp>
#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

namespace {

constexpr int kGenomeVersion = 1;
constexpr int kCheckpointVersion = 1;

std::string exact(double x) {
  char buf[40];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, end);
}

const char* kind_name(NodeKind k) {
  return k == NodeKind::input ? "input" : k == NodeKind::output ? "output" : "hidden";
}

// ---- writing -------------------------------------------------------------------------------

void emit_genome(YAML::Emitter& e, const Genome& g) {
  e << YAML::BeginMap;
  e << YAML::Key << "id" << YAML::Value << g.id;
  e << YAML::Key << "inputs" << YAML::Value << g.num_inputs;
  e << YAML::Key << "outputs" << YAML::Value << g.num_outputs;
  e << YAML::Key << "nodes" << YAML::Value << YAML::BeginSeq;
  for (const auto& n : g.nodes) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << n.id << YAML::Key << "kind" << YAML::Value
      << kind_name(n.kind) << YAML::Key << "activation" << YAML::Value << std::string(activation_name(n.activation))
      << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "connections" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : g.connections) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "innovation" << YAML::Value << c.innovation << YAML::Key
      << "source" << YAML::Value << c.source << YAML::Key << "target" << YAML::Value << c.target << YAML::Key
      << "weight" << YAML::Value << exact(c.weight) << YAML::Key << "enabled" << YAML::Value << c.enabled
      << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
}

// ---- reading -------------------------------------------------------------------------------

struct Reader {
  std::string origin;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InvalidInput(origin + ": " + path + ": " + what);
  }
  const YAML::Node need(const YAML::Node& n, const char* key, const std::string& path) const {
    if (!n.IsMap()) fail(path, "expected a mapping");
    const YAML::Node v = n[key];
    if (!v) fail(path.empty() ? key : path + "." + key, "missing");
    return v;
  }
  template <class T>
  T integer(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(path, "expected a whole number");
    const std::string& s = n.Scalar();
    T v{};
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size()) fail(path, "'" + s + "' is not a whole number in range");
    return v;
  }
  double real(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(path, "expected a number");
    const std::string& s = n.Scalar();
    double v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size()) fail(path, "'" + s + "' is not a number");
    if (!std::isfinite(v)) fail(path, "is not finite");
    return v;
  }
  bool flag(const YAML::Node& n, const std::string& path) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(path, "expected true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(path, "expected text");
    return n.Scalar();
  }
  const YAML::Node list(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence()) fail(path, "expected a list");
    return n;
  }
  // A mapping with only these keys, each once (a typo like `methdo:` is an error, not ignored).
  void only(const YAML::Node& n, std::initializer_list<const char*> keys, const std::string& path) const {
    if (!n.IsMap()) fail(path.empty() ? "(top level)" : path, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string where = path.empty() ? "" : path + ".";
      if (!kv.first.IsScalar()) fail(path.empty() ? "(top level)" : path, "a key is not a name");
      const std::string& k = kv.first.Scalar();
      if (std::find_if(keys.begin(), keys.end(), [&](const char* known) { return k == known; }) == keys.end())
        fail(where + k, "unknown key");
      if (!seen.insert(k).second) fail(where + k, "appears twice");
    }
  }

  Genome genome(const YAML::Node& n, const std::string& path) const {
    only(n, {"id", "inputs", "outputs", "nodes", "connections"}, path);
    Genome g;
    g.id = integer<std::uint64_t>(need(n, "id", path), path + ".id");
    g.num_inputs = integer<std::uint32_t>(need(n, "inputs", path), path + ".inputs");
    g.num_outputs = integer<std::uint32_t>(need(n, "outputs", path), path + ".outputs");
    const auto nodes = list(need(n, "nodes", path), path + ".nodes");
    const auto conns = list(need(n, "connections", path), path + ".connections");
    // The largest genome the system carries; checked before anything is built.
    if (nodes.size() > kGenomeMaxNodes)
      fail(path + ".nodes", std::to_string(nodes.size()) + " nodes; at most " + std::to_string(kGenomeMaxNodes));
    if (conns.size() > kGenomeMaxConnections)
      fail(path + ".connections",
           std::to_string(conns.size()) + " connections; at most " + std::to_string(kGenomeMaxConnections));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const std::string p = path + ".nodes[" + std::to_string(i) + "]";
      only(nodes[i], {"id", "kind", "activation"}, p);
      NodeGene node;
      node.id = integer<std::uint32_t>(need(nodes[i], "id", p), p + ".id");
      const std::string kind = text(need(nodes[i], "kind", p), p + ".kind");
      if (kind == "input")
        node.kind = NodeKind::input;
      else if (kind == "output")
        node.kind = NodeKind::output;
      else if (kind == "hidden")
        node.kind = NodeKind::hidden;
      else
        fail(p + ".kind", "'" + kind + "' is not input, output or hidden");
      const std::string act = text(need(nodes[i], "activation", p), p + ".activation");
      const auto a = activation_from_name(act);
      if (!a) fail(p + ".activation", "unknown activation '" + act + "'");
      node.activation = *a;
      g.nodes.push_back(node);
    }
    for (std::size_t i = 0; i < conns.size(); ++i) {
      const std::string p = path + ".connections[" + std::to_string(i) + "]";
      only(conns[i], {"innovation", "source", "target", "weight", "enabled"}, p);
      ConnectionGene c;
      c.innovation = integer<std::uint64_t>(need(conns[i], "innovation", p), p + ".innovation");
      c.source = integer<std::uint32_t>(need(conns[i], "source", p), p + ".source");
      c.target = integer<std::uint32_t>(need(conns[i], "target", p), p + ".target");
      c.weight = real(need(conns[i], "weight", p), p + ".weight");
      c.enabled = flag(need(conns[i], "enabled", p), p + ".enabled");
      g.connections.push_back(c);
    }
    try {
      validate(g);
    } catch (const InvalidInput& e) {
      fail(path, e.what());
    }
    return g;
  }
};

YAML::Node load_yaml(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(origin + ": not valid YAML (" + e.msg + " at line " + std::to_string(e.mark.line + 1) + ")");
  }
}

std::string read_text(const std::filesystem::path& path, const char* what, std::size_t max_bytes) {
  return config::read_input_file_or_throw<InvalidInput>(path, max_bytes, what);
}

}  // namespace

// ---- genome files ----------------------------------------------------------------------------

std::string genome_to_yaml(const GenomeFile& file) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "taugait_genome" << YAML::Value << kGenomeVersion;
  e << YAML::Key << "method" << YAML::Value << file.method;
  if (!file.info.empty()) {
    e << YAML::Key << "info" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : file.info) e << YAML::Key << k << YAML::Value << exact(v);
    e << YAML::EndMap;
  }
  e << YAML::Key << "genome" << YAML::Value;
  emit_genome(e, file.genome);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

GenomeFile parse_genome(const std::string& text, const std::string& origin) {
  // A first line "# checksum <fnv1a of the rest>" (save_genome writes it) catches truncated and
  // corrupted files; a file without it (written by hand) is read as it is.
  const std::optional<std::string> yaml = body_after_checksum_line(text);
  if (!yaml)
    throw InvalidInput(origin +
                       ": the genome's checksum does not match its content (truncated, corrupt or edited; to keep "
                       "a hand edit, delete the checksum line)");
  const YAML::Node root = load_yaml(*yaml, origin);
  Reader r{origin};
  if (!root.IsMap() || !root["taugait_genome"]) r.fail("taugait_genome", "missing: this is not a taugait genome file");
  r.only(root, {"taugait_genome", "method", "info", "genome"}, "");
  const int version = r.integer<int>(root["taugait_genome"], "taugait_genome");
  if (version != kGenomeVersion) r.fail("taugait_genome", "version " + std::to_string(version) + " is not supported");
  GenomeFile f;
  if (root["method"]) f.method = root["method"].IsNull() ? "" : r.text(root["method"], "method");
  if (root["info"]) {
    if (!root["info"].IsMap()) r.fail("info", "expected a mapping of names to numbers");
    for (const auto& kv : root["info"]) {
      if (!kv.first.IsScalar()) r.fail("info", "a key is not a name");
      f.info[kv.first.as<std::string>()] = r.real(kv.second, "info." + kv.first.as<std::string>());
    }
  }
  f.genome = r.genome(r.need(root, "genome", ""), "genome");
  return f;
}

void save_genome(const std::filesystem::path& path, const GenomeFile& file) {
  const std::string body = genome_to_yaml(file);
  write_file_atomically(path, checksum_line(body) + body);
}

GenomeFile load_genome(const std::filesystem::path& path) {
  // A genome of the largest size the system carries is about 250 kB; far beyond is not a genome.
  return parse_genome(read_text(path, "genome file", config::kMaxConfigBytes), path.string());
}

// ---- config --------------------------------------------------------------------------------

std::string neat_config_to_yaml(const NeatConfig& c) {
  auto name = [](auto v, std::initializer_list<std::pair<decltype(v), const char*>> names) {
    for (const auto& [k, n] : names) {
      if (k == v) return std::string(n);
    }
    return std::string("?");
  };
  std::ostringstream s;
  s << "population_size: " << c.population_size << "\n"
    << "generations: " << c.generations << "\n"
    << "excess_coefficient: " << exact(c.excess_coefficient) << "\n"
    << "disjoint_coefficient: " << exact(c.disjoint_coefficient) << "\n"
    << "weight_coefficient: " << exact(c.weight_coefficient) << "\n"
    << "distance_weights: "
    << name(c.distance_weights, {{DistanceWeights::mean, "mean"}, {DistanceWeights::sum, "sum"}}) << "\n"
    << "distance_small_genome: " << c.distance_small_genome << "\n"
    << "distance_small_weight_adjust: " << (c.distance_small_weight_adjust ? "true" : "false") << "\n"
    << "distance_enabled_only: " << (c.distance_enabled_only ? "true" : "false") << "\n"
    << "compatibility_threshold: " << exact(c.compatibility_threshold) << "\n"
    << "target_species: " << c.target_species << "\n"
    << "threshold_step: " << exact(c.threshold_step) << "\n"
    << "threshold_min: " << exact(c.threshold_min) << "\n"
    << "selection: "
    << name(c.selection, {{SelectionScheme::species, "species"},
                          {SelectionScheme::global_roulette, "global_roulette"},
                          {SelectionScheme::random_search, "random_search"}})
    << "\n"
    << "survival_threshold: " << exact(c.survival_threshold) << "\n"
    << "species_elitism: " << c.species_elitism << "\n"
    << "elitism_min_species_size: " << c.elitism_min_species_size << "\n"
    << "stagnation_generations: " << c.stagnation_generations << "\n"
    << "mutation_only_fraction: " << exact(c.mutation_only_fraction) << "\n"
    << "interspecies_mating: " << exact(c.interspecies_mating) << "\n"
    << "crossover_rule: "
    << name(c.crossover_rule, {{CrossoverRule::fitter, "fitter"}, {CrossoverRule::union_, "union"}}) << "\n"
    << "crossover_weight_mutation: " << (c.crossover_weight_mutation ? "true" : "false") << "\n"
    << "disabled_gene_inherit_disabled: " << exact(c.disabled_gene_inherit_disabled) << "\n"
    << "weight_mutation: "
    << name(c.weight_mutation, {{WeightMutationMode::gaussian, "gaussian"}, {WeightMutationMode::blend, "blend"}})
    << "\n"
    << "weight_mutation_genome_rate: " << exact(c.weight_mutation_genome_rate) << "\n"
    << "weight_mutation_connection_rate: " << exact(c.weight_mutation_connection_rate) << "\n"
    << "perturb_power: " << exact(c.perturb_power) << "\n"
    << "reset_rate: " << exact(c.reset_rate) << "\n"
    << "blend_keep: " << exact(c.blend_keep) << "\n"
    << "weight_limit: " << exact(c.weight_limit) << "\n"
    << "init_range: " << exact(c.init_range) << "\n"
    << "add_node_small: " << exact(c.add_node_small) << "\n"
    << "add_node_large: " << exact(c.add_node_large) << "\n"
    << "add_connection_small: " << exact(c.add_connection_small) << "\n"
    << "add_connection_large: " << exact(c.add_connection_large) << "\n"
    << "large_genome_connections: " << c.large_genome_connections << "\n"
    << "max_nodes: " << c.max_nodes << "\n"
    << "max_connections: " << c.max_connections << "\n"
    << "toggle_enable_rate: " << exact(c.toggle_enable_rate) << "\n"
    << "activations: [";
  for (std::size_t i = 0; i < c.activations.size(); ++i) s << (i ? ", " : "") << activation_name(c.activations[i]);
  s << "]\n"
    << "activation_mutation_rate: " << exact(c.activation_mutation_rate) << "\n"
    << "activation_scope: "
    << name(c.activation_scope, {{ActivationScope::hidden, "hidden"},
                                 {ActivationScope::hidden_and_outputs, "hidden_and_outputs"},
                                 {ActivationScope::all, "all"}})
    << "\n"
    << "input_activation: " << activation_name(c.input_activation) << "\n"
    << "output_activation: " << activation_name(c.output_activation) << "\n";
  return s.str();
}

// ---- checkpoints -----------------------------------------------------------------------------

namespace {
// The checkpoint's YAML written directly, byte for byte what yaml-cpp's emitter wrote for it
// (every committed checkpoint re-emits to its own bytes: test_serialization), at a fraction of
// the emitter's cost: the service writes a checkpoint every generation.
class CheckpointText {
 public:
  std::string out;

  template <class... Parts>
  void line(int indent, const Parts&... parts) {
    out.append(static_cast<std::size_t>(indent), ' ');
    (put(parts), ...);
    out += '\n';
  }
  // A genome as a block mapping; its first key follows `first` ("- " of a sequence item, or
  // nothing), the others are at `indent`.
  void genome(int indent, std::string_view first, const Genome& g) {
    line(indent - static_cast<int>(first.size()), first, "id: ", g.id);
    line(indent, "inputs: ", g.num_inputs);
    line(indent, "outputs: ", g.num_outputs);
    line(indent, "nodes:");
    if (g.nodes.empty()) line(indent + 2, "[]");
    for (const auto& n : g.nodes)
      line(indent + 2, "- {id: ", n.id, ", kind: ", kind_name(n.kind), ", activation: ", activation_name(n.activation),
           "}");
    line(indent, "connections:");
    if (g.connections.empty()) line(indent + 2, "[]");
    for (const auto& c : g.connections)
      line(indent + 2, "- {innovation: ", c.innovation, ", source: ", c.source, ", target: ", c.target,
           ", weight: ", Exact{c.weight}, ", enabled: ", c.enabled ? "true" : "false", "}");
  }
  // A flow sequence of triples: [[a, b, c], ...].
  template <class Map>
  void triples(const Map& m) {
    out += '[';
    bool first = true;
    for (const auto& [k, v] : m) {
      if (!first) out += ", ";
      first = false;
      out += '[';
      put(k.first), out += ", ", put(k.second), out += ", ", put(v);
      out += ']';
    }
    out += "]\n";
  }

  struct Exact {
    double x;
  };

 private:
  void put(std::string_view s) { out += s; }
  void put(const char* s) { out += s; }
  void put(Exact e) { out += exact(e.x); }
  template <class T>
  requires std::is_integral_v<T>
  void put(T v) { out += std::to_string(v); }
};
}  // namespace

std::string checkpoint_to_yaml(const NeatConfig& config, const PopulationState& st) {
  using Exact = CheckpointText::Exact;
  CheckpointText t;
  t.line(0, "taugait_checkpoint: ", kCheckpointVersion);
  t.line(0, "generation: ", st.generation);
  t.line(0, "inputs: ", st.num_inputs);
  t.line(0, "outputs: ", st.num_outputs);
  // A literal block: each line indented, empty lines left empty, and a blank line after it
  // (the text's last newline, then the one before the next key).
  t.line(0, "config: |");
  const std::string text = neat_config_to_yaml(config);
  for (std::size_t b = 0; b < text.size();) {
    const std::size_t e = std::min(text.find('\n', b), text.size());
    if (e > b)
      t.line(2, std::string_view(text).substr(b, e - b));
    else
      t.line(0);
    b = e + 1;
  }
  t.line(0);
  t.line(0, "rng: ", rng_state(st.rng));
  t.line(0, "next_genome_id: ", st.next_genome_id);
  t.line(0, "next_species_id: ", st.next_species_id);
  t.line(0, "threshold: ", Exact{st.threshold});
  t.line(0, "innovations:");
  t.line(2, "next_node: ", st.innovations.next_node_id());
  t.line(2, "next_innovation: ", st.innovations.next_innovation());
  t.out += "  connections: ";
  t.triples(st.innovations.connections());
  t.out += "  splits: ";
  t.triples(st.innovations.splits());
  t.line(0, "genomes:");
  if (st.genomes.empty()) t.line(2, "[]");
  for (const auto& g : st.genomes) t.genome(4, "- ", g);
  t.line(0, "species:");
  if (st.species.empty()) t.line(2, "[]");
  for (const auto& s : st.species) {
    t.line(2, "- id: ", s.id);
    t.line(4, "best_fitness: ", Exact{s.best_fitness});
    t.line(4, "last_improved: ", s.last_improved);
    t.line(4, "created: ", s.created);
    std::string members = "[";
    for (std::size_t i = 0; i < s.members.size(); ++i) members += (i ? ", " : "") + std::to_string(s.members[i]);
    t.line(4, "members: ", members, "]");
    t.line(4, "representative:");
    t.genome(6, "", s.representative);
  }
  if (st.champion) {
    t.line(0, "champion:");
    t.line(2, "fitness: ", Exact{st.champion->fitness});
    t.line(2, "generation: ", st.champion->generation);
    t.line(2, "genome:");
    t.genome(4, "", st.champion->genome);
  }
  t.line(0, "history:");
  if (st.history.empty()) t.line(2, "[]");
  for (const auto& h : st.history)
    t.line(2, "- [", h.generation, ", ", Exact{h.best}, ", ", Exact{h.mean}, ", ", Exact{h.stddev}, ", ",
           Exact{h.worst}, ", ", h.best_genome, ", ", h.species, ", ", Exact{h.threshold}, ", ",
           Exact{h.mean_connections}, ", ", Exact{h.mean_hidden}, "]");
  return t.out + checksum_line(t.out);
}

namespace {
// A checksum line's hash against `body`: "# checksum fnv1a64 <hex>" is the standard FNV-1a; the
// bare "# checksum <hex>" of older files is the same loop from the legacy basis.
bool checksum_matches(const char* line, const std::string& body) {
  unsigned long long want = 0;
  if (std::sscanf(line, "# checksum fnv1a64 %llx", &want) == 1) return want == config::fnv1a64(body);
  if (std::sscanf(line, "# checksum %llx", &want) == 1) return want == config::fnv1a64(body, config::kLegacyBasis);
  return false;
}
}  // namespace

std::optional<std::string> body_after_checksum_line(const std::string& text) {
  if (text.rfind("# checksum ", 0) != 0) return text;
  const auto newline = text.find('\n');
  std::string body = newline == std::string::npos ? "" : text.substr(newline + 1);
  if (!checksum_matches(text.c_str(), body)) return std::nullopt;
  return body;
}

std::string checksum_line(const std::string& body) {
  char sum[64];
  std::snprintf(sum, sizeof sum, "# checksum fnv1a64 %016llx\n",
                static_cast<unsigned long long>(config::fnv1a64(body)));
  return sum;
}

namespace {
// The checkpoint's text without its last line, which carries the checksum of everything before
// it: a truncated or altered file fails here.
std::string checked_checkpoint_body(const std::string& text, const std::string& origin) {
  const auto pos = text.rfind("# checksum ");
  if (pos == std::string::npos || text.size() < pos + 28 || text.back() != '\n') {
    throw InvalidInput(origin + ": checkpoint is truncated (no checksum line at its end)");
  }
  std::string body = text.substr(0, pos);
  if (!checksum_matches(text.c_str() + pos, body)) {
    throw InvalidInput(origin + ": checkpoint checksum does not match its content (corrupt or edited)");
  }
  return body;
}
}  // namespace

namespace {

// The innovation record: every link's innovation number (each once) and every split's node.
InnovationRecord read_innovations(const Reader& r, const YAML::Node& inn) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t> conns;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> splits;
  std::set<std::uint64_t> innovation_numbers;
  const auto cl = r.list(r.need(inn, "connections", "innovations"), "innovations.connections");
  for (std::size_t i = 0; i < cl.size(); ++i) {
    const std::string p = "innovations.connections[" + std::to_string(i) + "]";
    if (!cl[i].IsSequence() || cl[i].size() != 3) r.fail(p, "expected [source, target, innovation]");
    const auto innovation = r.integer<std::uint64_t>(cl[i][2], p);
    if (!innovation_numbers.insert(innovation).second) r.fail(p, "duplicate innovation " + std::to_string(innovation));
    if (!conns
             .emplace(std::pair{r.integer<std::uint32_t>(cl[i][0], p), r.integer<std::uint32_t>(cl[i][1], p)},
                      innovation)
             .second) {
      r.fail(p, "duplicate link");
    }
  }
  const auto sl = r.list(r.need(inn, "splits", "innovations"), "innovations.splits");
  for (std::size_t i = 0; i < sl.size(); ++i) {
    const std::string p = "innovations.splits[" + std::to_string(i) + "]";
    if (!sl[i].IsSequence() || sl[i].size() != 3) r.fail(p, "expected [source, target, node]");
    splits[{r.integer<std::uint32_t>(sl[i][0], p), r.integer<std::uint32_t>(sl[i][1], p)}] =
        r.integer<std::uint32_t>(sl[i][2], p);
  }
  return InnovationRecord::restore(
      r.integer<std::uint32_t>(r.need(inn, "next_node", "innovations"), "innovations.next_node"),
      r.integer<std::uint64_t>(r.need(inn, "next_innovation", "innovations"), "innovations.next_innovation"),
      std::move(conns), std::move(splits));
}

// A genome of the population agrees with the run: its counts, its id below next_genome_id, its
// links and nodes in the innovation record.
void check_against_record(const Reader& r, const PopulationState& st, const Genome& g, const std::string& p) {
  if (g.num_inputs != st.num_inputs || g.num_outputs != st.num_outputs)
    r.fail(p, "input/output counts differ from the run's");
  if (g.id >= st.next_genome_id) r.fail(p, "genome id " + std::to_string(g.id) + " is not below next_genome_id");
  for (const auto& c : g.connections) {
    const auto* known = st.innovations.find_connection(c.source, c.target);
    if (!known || *known != c.innovation) {
      r.fail(p, "connection " + std::to_string(c.source) + " -> " + std::to_string(c.target) +
                    " does not match the innovation record");
    }
  }
  for (const auto& n : g.nodes) {
    if (n.id >= st.innovations.next_node_id())
      r.fail(p, "node " + std::to_string(n.id) + " is beyond the innovation record");
  }
}

// The species: each member a genome of the population (`ids`), every genome in exactly one.
std::vector<Species> read_species(const Reader& r, const YAML::Node& root, const std::set<std::uint64_t>& ids) {
  std::vector<Species> out;
  std::set<std::uint64_t> assigned;
  const auto spl = r.list(r.need(root, "species", ""), "species");
  for (std::size_t i = 0; i < spl.size(); ++i) {
    const std::string p = "species[" + std::to_string(i) + "]";
    Species s;
    s.id = r.integer<std::uint32_t>(r.need(spl[i], "id", p), p + ".id");
    s.best_fitness = r.real(r.need(spl[i], "best_fitness", p), p + ".best_fitness");
    s.last_improved = r.integer<std::uint32_t>(r.need(spl[i], "last_improved", p), p + ".last_improved");
    s.created = r.integer<std::uint32_t>(r.need(spl[i], "created", p), p + ".created");
    const auto members = r.list(r.need(spl[i], "members", p), p + ".members");
    for (std::size_t m = 0; m < members.size(); ++m) {
      const auto id = r.integer<std::uint64_t>(members[m], p + ".members");
      if (!ids.count(id)) r.fail(p + ".members", "genome " + std::to_string(id) + " is not in the population");
      if (!assigned.insert(id).second) r.fail(p + ".members", "genome " + std::to_string(id) + " is in two species");
      s.members.push_back(id);
    }
    s.representative = r.genome(r.need(spl[i], "representative", p), p + ".representative");
    out.push_back(std::move(s));
  }
  if (assigned.size() != ids.size()) r.fail("species", "some genomes belong to no species");
  return out;
}

// One row of statistics per finished generation.
std::vector<GenerationStats> read_history(const Reader& r, const YAML::Node& root) {
  std::vector<GenerationStats> out;
  const auto hl = r.list(r.need(root, "history", ""), "history");
  for (std::size_t i = 0; i < hl.size(); ++i) {
    const std::string p = "history[" + std::to_string(i) + "]";
    if (!hl[i].IsSequence() || hl[i].size() != 10) r.fail(p, "expected 10 values");
    GenerationStats h;
    h.generation = r.integer<std::uint32_t>(hl[i][0], p);
    h.best = r.real(hl[i][1], p);
    h.mean = r.real(hl[i][2], p);
    h.stddev = r.real(hl[i][3], p);
    h.worst = r.real(hl[i][4], p);
    h.best_genome = r.integer<std::uint64_t>(hl[i][5], p);
    h.species = r.integer<std::uint32_t>(hl[i][6], p);
    h.threshold = r.real(hl[i][7], p);
    h.mean_connections = r.real(hl[i][8], p);
    h.mean_hidden = r.real(hl[i][9], p);
    out.push_back(h);
  }
  return out;
}

}  // namespace

Checkpoint parse_checkpoint(const std::string& text, const std::string& origin) {
  const std::string body = checked_checkpoint_body(text, origin);
  const YAML::Node root = load_yaml(body, origin);
  Reader r{origin};
  if (!root.IsMap() || !root["taugait_checkpoint"]) r.fail("taugait_checkpoint", "missing: not a taugait checkpoint");
  const int version = r.integer<int>(root["taugait_checkpoint"], "taugait_checkpoint");
  if (version != kCheckpointVersion)
    r.fail("taugait_checkpoint", "version " + std::to_string(version) + " is not supported");
  Checkpoint cp;
  cp.config = parse_neat_config(r.text(r.need(root, "config", ""), "config"), origin + ": config");
  auto& st = cp.state;
  st.generation = r.integer<std::uint32_t>(r.need(root, "generation", ""), "generation");
  st.num_inputs = r.integer<std::uint32_t>(r.need(root, "inputs", ""), "inputs");
  st.num_outputs = r.integer<std::uint32_t>(r.need(root, "outputs", ""), "outputs");
  try {
    set_rng_state(st.rng, r.text(r.need(root, "rng", ""), "rng"));
  } catch (const std::invalid_argument& e) {
    r.fail("rng", e.what());
  }
  st.next_genome_id = r.integer<std::uint64_t>(r.need(root, "next_genome_id", ""), "next_genome_id");
  st.next_species_id = r.integer<std::uint32_t>(r.need(root, "next_species_id", ""), "next_species_id");
  st.threshold = r.real(r.need(root, "threshold", ""), "threshold");
  st.innovations = read_innovations(r, r.need(root, "innovations", ""));
  const auto gl = r.list(r.need(root, "genomes", ""), "genomes");
  std::set<std::uint64_t> ids;
  for (std::size_t i = 0; i < gl.size(); ++i) {
    const std::string p = "genomes[" + std::to_string(i) + "]";
    Genome g = r.genome(gl[i], p);
    check_against_record(r, st, g, p);
    if (!ids.insert(g.id).second) r.fail(p, "duplicate genome id " + std::to_string(g.id));
    st.genomes.push_back(std::move(g));
  }
  if (st.genomes.empty()) r.fail("genomes", "the population is empty");
  st.species = read_species(r, root, ids);
  if (root["champion"]) {
    const auto c = root["champion"];
    ChampionRecord ch;
    ch.fitness = r.real(r.need(c, "fitness", "champion"), "champion.fitness");
    ch.generation = r.integer<std::uint32_t>(r.need(c, "generation", "champion"), "champion.generation");
    ch.genome = r.genome(r.need(c, "genome", "champion"), "champion.genome");
    st.champion = std::move(ch);
  }
  st.history = read_history(r, root);
  return cp;
}

void write_checkpoint(const std::filesystem::path& path, const NeatConfig& config, const PopulationState& state) {
  write_file_atomically(path, checkpoint_to_yaml(config, state));
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  return parse_checkpoint(read_text(path, "checkpoint", config::kMaxTableBytes), path.string());
}

void save_run_checkpoint(const std::filesystem::path& dir, const NeatConfig& config, const PopulationState& state) {
  const auto current = dir / kCheckpointFile;
  std::error_code ec;
  if (std::filesystem::exists(current)) {
    // Only an intact checkpoint becomes the previous one: renaming a damaged file over a good
    // checkpoint.prev.yaml would leave nothing usable if this write failed too. Intact means its
    // checksum holds, which catches truncation and damage; a resume still parses it in full.
    // (Parsing it here each generation cost more than the rest of the service's work per genome.)
    bool readable = true;
    try {
      checked_checkpoint_body(read_text(current, "checkpoint", config::kMaxTableBytes), current.string());
    } catch (const InvalidInput&) {
      readable = false;
    }
    std::filesystem::rename(current, dir / (readable ? kPreviousCheckpointFile : kUnreadableCheckpointFile), ec);
  }
  if (ec) throw InvalidInput("cannot keep the previous checkpoint '" + current.string() + "': " + ec.message());
  write_checkpoint(current, config, state);
}

bool has_run_checkpoint(const std::filesystem::path& dir) {
  return std::filesystem::exists(dir / kCheckpointFile) || std::filesystem::exists(dir / kPreviousCheckpointFile);
}

LoadedCheckpoint load_run_checkpoint(const std::filesystem::path& dir) {
  const auto current = dir / kCheckpointFile, previous = dir / kPreviousCheckpointFile;
  std::string why;
  if (std::filesystem::exists(current)) {
    try {
      return {read_checkpoint(current), current, ""};
    } catch (const InvalidInput& e) {
      why = e.what();
    }
  } else {
    why = "'" + current.string() + "' is missing";
  }
  if (!std::filesystem::exists(previous)) {
    throw InvalidInput(why + "; and there is no '" + previous.string() + "' to fall back to");
  }
  try {
    return {read_checkpoint(previous), previous, why};
  } catch (const InvalidInput& e) {
    throw InvalidInput(why + "; and the previous checkpoint is unusable too: " + e.what());
  }
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  config::write_file_atomically_or_throw<InvalidInput>(path, content);
}

}  // namespace taugait::evolution
