#pragma once

#include <stdexcept>

namespace taugait::evolution {

// A genome, checkpoint or config that cannot be used; the message names the defect.
struct InvalidInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace taugait::evolution
