#include <taugait/gait/genome_msg.hpp>

#include <taugait/errors/errors.hpp>

namespace taugait::gait {

namespace ev = evolution;

static_assert(ev::kGenomeMaxNodes == msg::GENOME_MAX_NODES && ev::kGenomeMaxConnections == msg::GENOME_MAX_CONNECTIONS,
              "evolution's genome size cap must be the genome message's bounds");

msg::Genome to_msg(const ev::Genome& g, const std::string& method) {
  if (g.nodes.size() > msg::GENOME_MAX_NODES || g.connections.size() > msg::GENOME_MAX_CONNECTIONS) {
    throw BadInput("genome " + std::to_string(g.id) + " is too large for the wire (" + std::to_string(g.nodes.size()) +
                   " nodes, " + std::to_string(g.connections.size()) + " connections)");
  }
  msg::Genome m;
  m.id(g.id);
  m.method(method);
  m.num_inputs(g.num_inputs);
  m.num_outputs(g.num_outputs);
  for (const auto& n : g.nodes) {
    msg::NodeGene ng;
    ng.id(n.id);
    ng.kind(n.kind == ev::NodeKind::input    ? msg::NODE_INPUT
            : n.kind == ev::NodeKind::output ? msg::NODE_OUTPUT
                                             : msg::NODE_HIDDEN);
    ng.activation(std::string(ev::activation_name(n.activation)));
    m.nodes().push_back(ng);
  }
  for (const auto& c : g.connections) {
    msg::ConnectionGene cg;
    cg.innovation(c.innovation);
    cg.source(c.source);
    cg.target(c.target);
    cg.weight(c.weight);
    cg.enabled(c.enabled);
    m.connections().push_back(cg);
  }
  return m;
}

ev::Genome from_msg(const msg::Genome& m) {
  ev::Genome g;
  g.id = m.id();
  g.num_inputs = m.num_inputs();
  g.num_outputs = m.num_outputs();
  for (const auto& n : m.nodes()) {
    ev::NodeGene ng;
    ng.id = n.id();
    switch (n.kind()) {
      case msg::NODE_INPUT: ng.kind = ev::NodeKind::input; break;
      case msg::NODE_OUTPUT: ng.kind = ev::NodeKind::output; break;
      case msg::NODE_HIDDEN: ng.kind = ev::NodeKind::hidden; break;
      default:
        throw BadInput("genome " + std::to_string(g.id) + ": node " + std::to_string(n.id()) + " has unknown kind " +
                       std::to_string(n.kind()));
    }
    const auto a = ev::activation_from_name(n.activation().to_string());
    if (!a)
      throw BadInput("genome " + std::to_string(g.id) + ": node " + std::to_string(n.id()) +
                     " has unknown activation '" + n.activation().to_string() + "'");
    ng.activation = *a;
    g.nodes.push_back(ng);
  }
  for (const auto& c : m.connections())
    g.connections.push_back({c.innovation(), c.source(), c.target(), c.weight(), c.enabled()});
  ev::validate(g);
  return g;
}

}  // namespace taugait::gait
