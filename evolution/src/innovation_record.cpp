#include <taugait/evolution/innovation_record.hpp>

namespace taugait::evolution {

std::uint64_t InnovationRecord::connection(std::uint32_t source, std::uint32_t target) {
  auto [it, inserted] = connections_.try_emplace({source, target}, next_innovation_);
  if (inserted) ++next_innovation_;
  return it->second;
}

std::uint32_t InnovationRecord::split_node(std::uint32_t source, std::uint32_t target) {
  auto [it, inserted] = splits_.try_emplace({source, target}, next_node_);
  if (inserted) ++next_node_;
  return it->second;
}

const std::uint64_t* InnovationRecord::find_connection(std::uint32_t source, std::uint32_t target) const {
  auto it = connections_.find({source, target});
  return it == connections_.end() ? nullptr : &it->second;
}

const std::uint32_t* InnovationRecord::find_split(std::uint32_t source, std::uint32_t target) const {
  auto it = splits_.find({source, target});
  return it == splits_.end() ? nullptr : &it->second;
}

InnovationRecord InnovationRecord::restore(std::uint32_t next_node, std::uint64_t next_innovation,
                                           std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint64_t> connections,
                                           std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> splits) {
  InnovationRecord r(next_node, next_innovation);
  r.connections_ = std::move(connections);
  r.splits_ = std::move(splits);
  return r;
}

}  // namespace taugait::evolution
