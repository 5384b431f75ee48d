// One logging set-up for every taugait process: spdlog to stderr (stdout stays for data, e.g.
// `topic echo`), and Fast DDS's own log sent to stderr at warning level and above.
#pragma once

#include <string>

namespace taugait::cli {

// `level` is one of trace, debug, info, warn, error, critical, off; anything else throws
// std::invalid_argument naming it.
void setup_logging(const std::string& level);

}  // namespace taugait::cli
