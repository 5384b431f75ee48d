// Writing a substrate layout (reading it: substrate.hpp's parse_substrate_layout).
#pragma once

#include <string>

#include <taugait/evolution/substrate.hpp>

namespace taugait::evolution {

// The layout as a substrate file that parse_substrate_layout reads back to the same values
// (numbers in their shortest exact form). `header` is put first, as '# ' comment lines.
std::string format_substrate_layout(const SubstrateLayout& layout, const std::string& header = "");

}  // namespace taugait::evolution
