// Fuzz target: the YAML configuration readers (NEAT parameters, substrate layout, trial). The
// first byte picks the reader. Either a configuration or an error naming the key (ConfigError,
// InvalidInput); any other exception, or a crash, is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include <taugait/config/field_reader.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/sim/sim_config.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: taugait::evolution::parse_neat_config(text, "fuzz"); break;
      case 1: taugait::evolution::parse_substrate_layout(text, "fuzz"); break;
      default: taugait::sim::parse_trial_params(text, "fuzz"); break;
    }
  } catch (const taugait::config::ConfigError&) {
  } catch (const taugait::evolution::InvalidInput&) {
  }
  return 0;
}
