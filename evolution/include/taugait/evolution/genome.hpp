// A NEAT genome: node genes and connection genes, both kept sorted (nodes by id, connections by
// innovation). Inputs come first with ids 0..inputs-1, outputs next with ids
// inputs..inputs+outputs-1; hidden nodes get ids from the innovation record. CPPN genomes are
// acyclic by construction.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <taugait/evolution/activation.hpp>

namespace taugait::evolution {

// The largest genome the system carries (the genome message's bounds; the converter to the
// message checks that they agree). Evolution never grows a genome past them.
inline constexpr std::uint32_t kGenomeMaxNodes = 256;
inline constexpr std::uint32_t kGenomeMaxConnections = 2048;

enum class NodeKind : unsigned char { input, output, hidden };

struct NodeGene {
  std::uint32_t id = 0;
  NodeKind kind = NodeKind::hidden;
  Activation activation = Activation::sigmoid;
  bool operator==(const NodeGene&) const = default;
};

struct ConnectionGene {
  std::uint64_t innovation = 0;
  std::uint32_t source = 0;
  std::uint32_t target = 0;
  double weight = 0;
  bool enabled = true;
  bool operator==(const ConnectionGene&) const = default;
};

struct Genome {
  std::uint64_t id = 0;
  std::uint32_t num_inputs = 0;
  std::uint32_t num_outputs = 0;
  std::vector<NodeGene> nodes;              // sorted by id
  std::vector<ConnectionGene> connections;  // sorted by innovation
  bool operator==(const Genome&) const = default;

  const NodeGene* node(std::uint32_t node_id) const;
  const ConnectionGene* connection(std::uint32_t source, std::uint32_t target) const;
  bool has_node(std::uint32_t node_id) const { return node(node_id) != nullptr; }
  void add_node(const NodeGene& n);              // keeps order; the id must be new
  void add_connection(const ConnectionGene& c);  // keeps order; innovation and endpoints must be new
  // True when a path source -> ... -> target exists over enabled or disabled connections.
  bool reaches(std::uint32_t from, std::uint32_t to) const;
};

// Throws InvalidInput naming the first defect: wrong input/output counts or kinds, unsorted or
// duplicate node ids or innovations, dangling or duplicate endpoints, a connection into an input,
// a cycle, a non-finite weight. `expected_inputs/outputs` are checked when given.
void validate(const Genome& g, std::optional<std::uint32_t> expected_inputs = std::nullopt,
              std::optional<std::uint32_t> expected_outputs = std::nullopt);

}  // namespace taugait::evolution
