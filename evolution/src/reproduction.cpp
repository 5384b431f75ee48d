#include <taugait/evolution/reproduction.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

namespace {

Activation random_activation(const NeatConfig& config, Rng& rng) {
  return config.activations[below(rng, config.activations.size())];
}

bool in_scope(const NodeGene& n, ActivationScope scope) {
  switch (scope) {
    case ActivationScope::hidden: return n.kind == NodeKind::hidden;
    case ActivationScope::hidden_and_outputs: return n.kind != NodeKind::input;
    case ActivationScope::all: return true;
  }
  return false;
}

}  // namespace

Genome initial_genome(std::uint32_t inputs, std::uint32_t outputs, const NeatConfig& config, InnovationRecord& record,
                      Rng& rng) {
  if (inputs + outputs > config.max_nodes || inputs * outputs > config.max_connections) {
    throw InvalidInput("NEAT config: max_nodes " + std::to_string(config.max_nodes) + " / max_connections " +
                       std::to_string(config.max_connections) + " cannot hold the initial genome (" +
                       std::to_string(inputs + outputs) + " nodes, " + std::to_string(inputs * outputs) +
                       " connections)");
  }
  Genome g;
  g.num_inputs = inputs;
  g.num_outputs = outputs;
  for (std::uint32_t i = 0; i < inputs; ++i) g.nodes.push_back({i, NodeKind::input, config.input_activation});
  for (std::uint32_t o = 0; o < outputs; ++o)
    g.nodes.push_back({inputs + o, NodeKind::output, config.output_activation});
  for (std::uint32_t o = 0; o < outputs; ++o) {
    for (std::uint32_t i = 0; i < inputs; ++i) {
      g.add_connection(
          {record.connection(i, inputs + o), i, inputs + o, uniform(rng, -config.init_range, config.init_range), true});
    }
  }
  return g;
}

void mutate_weights(Genome& g, const NeatConfig& config, Rng& rng) {
  for (auto& c : g.connections) {
    if (!chance(rng, config.weight_mutation_connection_rate)) continue;
    if (config.weight_mutation == WeightMutationMode::blend) {
      c.weight = config.blend_keep * c.weight + (1.0 - config.blend_keep) * uniform(rng, -1.0, 1.0);
    } else if (chance(rng, config.reset_rate)) {
      c.weight = uniform(rng, -config.init_range, config.init_range);
    } else {
      c.weight += config.perturb_power * normal(rng);
    }
    c.weight = std::clamp(c.weight, -config.weight_limit, config.weight_limit);
  }
}

bool mutate_add_node(Genome& g, const NeatConfig& config, InnovationRecord& record, Rng& rng) {
  if (g.nodes.size() + 1 > config.max_nodes || g.connections.size() + 2 > config.max_connections) return false;
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < g.connections.size(); ++i) {
    const auto& c = g.connections[i];
    if (!c.enabled) continue;
    const std::uint32_t* split = record.find_split(c.source, c.target);
    if (split && g.has_node(*split)) continue;  // this genome already split this link
    candidates.push_back(i);
  }
  if (candidates.empty()) return false;
  const ConnectionGene old = g.connections[candidates[below(rng, candidates.size())]];
  const std::uint32_t node = record.split_node(old.source, old.target);
  for (auto& c : g.connections) {
    if (c.innovation == old.innovation) c.enabled = false;
  }
  g.add_node({node, NodeKind::hidden, random_activation(config, rng)});
  // in -> new carries 1.0, new -> out the old weight, so behaviour starts close to the parent's.
  g.add_connection({record.connection(old.source, node), old.source, node, 1.0, true});
  g.add_connection({record.connection(node, old.target), node, old.target, old.weight, true});
  return true;
}

bool mutate_add_connection(Genome& g, const NeatConfig& config, InnovationRecord& record, Rng& rng) {
  if (g.connections.size() + 1 > config.max_connections) return false;
  std::vector<std::uint32_t> sources, targets;
  for (const auto& n : g.nodes) {
    if (n.kind != NodeKind::output) sources.push_back(n.id);
    if (n.kind != NodeKind::input) targets.push_back(n.id);
  }
  // Random probing first (cheap), then an exhaustive scan so a possible link is never missed.
  for (int attempt = 0; attempt < 32; ++attempt) {
    const auto s = sources[below(rng, sources.size())];
    const auto t = targets[below(rng, targets.size())];
    if (s == t || g.connection(s, t) || g.reaches(t, s)) continue;
    g.add_connection({record.connection(s, t), s, t, uniform(rng, -config.init_range, config.init_range), true});
    return true;
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> open;
  for (auto s : sources) {
    for (auto t : targets) {
      if (s != t && !g.connection(s, t) && !g.reaches(t, s)) open.emplace_back(s, t);
    }
  }
  if (open.empty()) return false;
  const auto [s, t] = open[below(rng, open.size())];
  g.add_connection({record.connection(s, t), s, t, uniform(rng, -config.init_range, config.init_range), true});
  return true;
}

void mutate_activations(Genome& g, const NeatConfig& config, Rng& rng) {
  if (config.activation_mutation_rate <= 0) return;
  for (auto& n : g.nodes) {
    if (in_scope(n, config.activation_scope) && chance(rng, config.activation_mutation_rate)) {
      n.activation = random_activation(config, rng);
    }
  }
}

void mutate_toggle_enable(Genome& g, const NeatConfig& config, Rng& rng) {
  if (g.connections.empty() || !chance(rng, config.toggle_enable_rate)) return;
  auto& c = g.connections[below(rng, g.connections.size())];
  c.enabled = !c.enabled;  // acyclicity covers disabled genes too, so enabling is always safe
}

void mutate_child(Genome& g, bool weights, const NeatConfig& config, InnovationRecord& record, Rng& rng) {
  if (weights && chance(rng, config.weight_mutation_genome_rate)) mutate_weights(g, config, rng);
  const bool large = g.connections.size() > config.large_genome_connections;
  if (chance(rng, large ? config.add_node_large : config.add_node_small)) mutate_add_node(g, config, record, rng);
  if (chance(rng, large ? config.add_connection_large : config.add_connection_small)) {
    mutate_add_connection(g, config, record, rng);
  }
  mutate_activations(g, config, rng);
  mutate_toggle_enable(g, config, rng);
}

Genome crossover(const Genome& fitter, const Genome& other, std::uint64_t child_id, const NeatConfig& config,
                 Rng& rng) {
  Genome child;
  child.id = child_id;
  child.num_inputs = fitter.num_inputs;
  child.num_outputs = fitter.num_outputs;
  std::vector<ConnectionGene> from_other;  // other's disjoint/excess genes (union rule)
  std::size_t i = 0, j = 0;
  const auto& a = fitter.connections;
  const auto& b = other.connections;
  while (i < a.size() || j < b.size()) {
    if (i < a.size() && j < b.size() && a[i].innovation == b[j].innovation) {
      ConnectionGene c = chance(rng, 0.5) ? a[i] : b[j];
      if (!a[i].enabled || !b[j].enabled) c.enabled = !chance(rng, config.disabled_gene_inherit_disabled);
      child.connections.push_back(c);
      ++i;
      ++j;
    } else if (j >= b.size() || (i < a.size() && a[i].innovation < b[j].innovation)) {
      child.connections.push_back(a[i++]);
    } else {
      if (config.crossover_rule == CrossoverRule::union_) from_other.push_back(b[j]);
      ++j;
    }
  }
  // Nodes: all of the fitter parent's, with a matching node's activation from either parent.
  for (const auto& n : fitter.nodes) {
    const NodeGene* m = other.node(n.id);
    child.nodes.push_back(m && chance(rng, 0.5) ? *m : n);
  }
  for (const auto& c : from_other) {
    const std::size_t new_nodes = !child.has_node(c.source) + !child.has_node(c.target);
    if (child.connections.size() + 1 > config.max_connections || child.nodes.size() + new_nodes > config.max_nodes)
      continue;  // the size cap
    for (std::uint32_t id : {c.source, c.target}) {
      if (!child.has_node(id)) child.add_node(*other.node(id));
    }
    if (child.connection(c.source, c.target) || child.reaches(c.target, c.source)) continue;  // would close a loop
    child.add_connection(c);
  }
  return child;
}

}  // namespace taugait::evolution
