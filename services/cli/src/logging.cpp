#include <taugait/cli/logging.hpp>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include <stdexcept>

namespace taugait::cli {

void setup_logging(const std::string& level) {
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off") throw std::invalid_argument("unknown log level '" + level + "'");
  auto logger = spdlog::stderr_color_mt("taugait");
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  logger->set_level(lvl);
  spdlog::set_default_logger(logger);

  using eprosima::fastdds::dds::Log;
  Log::ClearConsumers();
  Log::RegisterConsumer(std::make_unique<eprosima::fastdds::dds::StdoutErrConsumer>());
  // Fast DDS warns about harmless things in private namespaces (no MAC address, SHM buffer
  // reuse); its warnings are shown from debug level on. QoS trouble is logged by our listeners.
  Log::SetVerbosity(lvl <= spdlog::level::trace ? Log::Info : lvl <= spdlog::level::debug ? Log::Warning : Log::Error);
}

}  // namespace taugait::cli
