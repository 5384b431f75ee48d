// Fuzz target: the checkpoint reader (YAML with a trailing checksum line). Either a checkpoint
// whose every genome validates, or InvalidInput. The checksum is checked first, so the fuzzer
// also gets inputs with the checksum recomputed (first byte odd) to reach the parser behind it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/serialization.hpp>

namespace ev = taugait::evolution;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) text += ev::checksum_line(text);
  try {
    const ev::Checkpoint cp = ev::parse_checkpoint(text, "fuzz");
    const std::string written = ev::checkpoint_to_yaml(cp.config, cp.state);
    ev::parse_checkpoint(written, "fuzz round trip");  // what we write, we must read
  } catch (const ev::InvalidInput&) {
  }
  return 0;
}
