// Text for progress lines: a bar and a short duration.
#pragma once

#include <string>

namespace taugait::experiment {

std::string progress_bar(double fraction, int width);  // "#####-----"
std::string format_duration(double seconds);           // "4m05s", "1h02m"; "?" if unknown

}  // namespace taugait::experiment
