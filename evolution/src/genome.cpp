#include <taugait/evolution/genome.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

const NodeGene* Genome::node(std::uint32_t node_id) const {
  auto it = std::lower_bound(nodes.begin(), nodes.end(), node_id,
                             [](const NodeGene& n, std::uint32_t v) { return n.id < v; });
  return it != nodes.end() && it->id == node_id ? &*it : nullptr;
}

const ConnectionGene* Genome::connection(std::uint32_t source, std::uint32_t target) const {
  for (const auto& c : connections) {
    if (c.source == source && c.target == target) return &c;
  }
  return nullptr;
}

void Genome::add_node(const NodeGene& n) {
  auto it =
      std::lower_bound(nodes.begin(), nodes.end(), n.id, [](const NodeGene& a, std::uint32_t v) { return a.id < v; });
  nodes.insert(it, n);
}

void Genome::add_connection(const ConnectionGene& c) {
  auto it = std::lower_bound(connections.begin(), connections.end(), c.innovation,
                             [](const ConnectionGene& a, std::uint64_t v) { return a.innovation < v; });
  connections.insert(it, c);
}

bool Genome::reaches(std::uint32_t from, std::uint32_t to) const {
  if (from == to) return true;
  std::vector<std::uint32_t> stack{from};
  std::set<std::uint32_t> seen{from};
  while (!stack.empty()) {
    const auto n = stack.back();
    stack.pop_back();
    for (const auto& c : connections) {
      if (c.source != n) continue;
      if (c.target == to) return true;
      if (seen.insert(c.target).second) stack.push_back(c.target);
    }
  }
  return false;
}

namespace {
[[noreturn]] void defect(const Genome& g, const std::string& what) {
  throw InvalidInput("genome " + std::to_string(g.id) + ": " + what);
}
}  // namespace

void validate(const Genome& g, std::optional<std::uint32_t> expected_inputs,
              std::optional<std::uint32_t> expected_outputs) {
  if (expected_inputs && g.num_inputs != *expected_inputs) {
    defect(g, "has " + std::to_string(g.num_inputs) + " inputs, expected " + std::to_string(*expected_inputs));
  }
  if (expected_outputs && g.num_outputs != *expected_outputs) {
    defect(g, "has " + std::to_string(g.num_outputs) + " outputs, expected " + std::to_string(*expected_outputs));
  }
  if (g.num_inputs == 0 || g.num_outputs == 0) defect(g, "needs at least one input and one output");
  const std::uint32_t io = g.num_inputs + g.num_outputs;
  if (g.nodes.size() < io) defect(g, "has fewer node genes than inputs + outputs");
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const auto& n = g.nodes[i];
    if (i > 0 && n.id <= g.nodes[i - 1].id) {
      defect(g,
             n.id == g.nodes[i - 1].id ? "duplicate node id " + std::to_string(n.id) : "node genes not sorted by id");
    }
    const NodeKind expected = n.id < g.num_inputs ? NodeKind::input : n.id < io ? NodeKind::output : NodeKind::hidden;
    if (n.kind != expected) defect(g, "node " + std::to_string(n.id) + " has the wrong kind for its id");
  }
  for (std::uint32_t id = 0; id < io; ++id) {
    if (!g.has_node(id)) defect(g, "missing input/output node " + std::to_string(id));
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> endpoints;
  for (std::size_t i = 0; i < g.connections.size(); ++i) {
    const auto& c = g.connections[i];
    const std::string name = "connection " + std::to_string(c.innovation);
    if (i > 0 && c.innovation <= g.connections[i - 1].innovation) {
      defect(g, c.innovation == g.connections[i - 1].innovation ? "duplicate innovation " + std::to_string(c.innovation)
                                                                : "connection genes not sorted by innovation");
    }
    if (!g.has_node(c.source)) defect(g, name + " has a dangling source " + std::to_string(c.source));
    if (!g.has_node(c.target)) defect(g, name + " has a dangling target " + std::to_string(c.target));
    if (c.target < g.num_inputs) defect(g, name + " leads into input " + std::to_string(c.target));
    if (!std::isfinite(c.weight)) defect(g, name + " has a non-finite weight");
    if (!endpoints.insert({c.source, c.target}).second) {
      defect(g, name + " duplicates the link " + std::to_string(c.source) + " -> " + std::to_string(c.target));
    }
  }
  // Acyclic: Kahn's algorithm over all connection genes (disabled ones may be re-enabled).
  std::map<std::uint32_t, int> indegree;
  for (const auto& n : g.nodes) indegree[n.id] = 0;
  for (const auto& c : g.connections) ++indegree[c.target];
  std::vector<std::uint32_t> ready;
  for (const auto& [id, d] : indegree) {
    if (d == 0) ready.push_back(id);
  }
  std::size_t visited = 0;
  while (!ready.empty()) {
    const auto n = ready.back();
    ready.pop_back();
    ++visited;
    for (const auto& c : g.connections) {
      if (c.source == n && --indegree[c.target] == 0) ready.push_back(c.target);
    }
  }
  if (visited != g.nodes.size()) defect(g, "has a cycle");
}

}  // namespace taugait::evolution
