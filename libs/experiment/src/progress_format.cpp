#include <taugait/experiment/progress_format.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace taugait::experiment {

std::string progress_bar(double fraction, int width) {
  const int full = static_cast<int>(std::clamp(std::lround(fraction * width), 0L, static_cast<long>(width)));
  return std::string(static_cast<std::size_t>(full), '#') + std::string(static_cast<std::size_t>(width - full), '-');
}

std::string format_duration(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const long t = std::lround(s);
  return t >= 3600 ? fmt::format("{}h{:02}m", t / 3600, t / 60 % 60) : fmt::format("{}m{:02}s", t / 60, t % 60);
}

}  // namespace taugait::experiment
