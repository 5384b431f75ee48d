#pragma once

#include <taugait/errors/errors.hpp>

namespace taugait::evolution {

// A genome, checkpoint or config that cannot be used; the message names the defect. The
// project's BadInput under its evolution name (common/errors).
using InvalidInput = taugait::BadInput;

}  // namespace taugait::evolution
