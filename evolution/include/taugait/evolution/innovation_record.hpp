// Historical markings shared by a whole run: the same structural change always gets the same
// number. A connection's innovation is keyed by its (source, target) for the whole run (as the
// paper's code and SharpNEAT do); the hidden node made by splitting connection (source, target)
// always gets the same id, so identical splits in different genomes align in crossover.
#pragma once

#include <cstdint>
#include <map>
#include <utility>

namespace taugait::evolution {

class InnovationRecord {
 public:
  InnovationRecord() = default;
  // Ids below `first_node_id` are taken by inputs and outputs; innovations below
  // `first_innovation` by the initial connections.
  InnovationRecord(std::uint32_t first_node_id, std::uint64_t first_innovation)
      : next_node_(first_node_id), next_innovation_(first_innovation) {}

  std::uint64_t connection(std::uint32_t source, std::uint32_t target);
  std::uint32_t split_node(std::uint32_t source, std::uint32_t target);
  // Lookups without side effects.
  const std::uint64_t* find_connection(std::uint32_t source, std::uint32_t target) const;
  const std::uint32_t* find_split(std::uint32_t source, std::uint32_t target) const;

  std::uint32_t next_node_id() const { return next_node_; }
  std::uint64_t next_innovation() const { return next_innovation_; }
  const std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t>& connections() const { return connections_; }
  const std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>& splits() const { return splits_; }

  // Rebuilds a record from checkpointed tables (checked by the checkpoint reader).
  static InnovationRecord restore(std::uint32_t next_node, std::uint64_t next_innovation,
                                  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t> connections,
                                  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> splits);
  bool operator==(const InnovationRecord&) const = default;

 private:
  std::uint32_t next_node_ = 0;
  std::uint64_t next_innovation_ = 0;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t> connections_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> splits_;
};

}  // namespace taugait::evolution
