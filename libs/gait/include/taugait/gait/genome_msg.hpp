// evolution::Genome <-> msg::Genome (the IDL type on rt/taugait/genome, evaluation requests and
// the champion). Decoding validates: a malformed genome from the wire (cycles, dangling ids,
// unknown activations, too many genes) is an BadInput naming the defect.
#pragma once

#include <string>

#include <taugait/msg/genome.h>
#include <taugait/evolution/genome.hpp>

namespace taugait::gait {

msg::Genome to_msg(const evolution::Genome& g, const std::string& method);
evolution::Genome from_msg(const msg::Genome& m);

}  // namespace taugait::gait
