// Drawings of what evolution built, as Graphviz DOT text (render with `dot -Tsvg`, or
// `neato -n2 -Tsvg` for the substrate, whose nodes carry fixed positions):
// - the CPPN genome: inputs on the top rank, outputs on the bottom one, each node labelled by its
//   activation; edge colour = sign of the weight (blue positive, red negative), width = |w|,
//   disabled genes dashed grey. A CPPN that never grew shows as one layer of edges at once.
// - the decoded substrate at its grid coordinates: the three layers side by side, every
//   expressed link with its weight (colour and width as above) and, for tau-HyperNEAT, its
//   delay in ticks: as the edge label when there are at most 60 links, else in the tooltip.
// Deterministic text (fixed order and number formatting), so drawings can be golden-tested.
#pragma once

#include <string>

#include <taugait/evolution/genome.hpp>
#include <taugait/evolution/substrate.hpp>

namespace taugait::evolution {

std::string cppn_dot(const Genome& genome, Method method, const std::string& title = "");
std::string substrate_dot(const SubstrateSpec& spec, const SubstrateLayout& layout, Method method,
                          const std::string& title = "");

}  // namespace taugait::evolution
