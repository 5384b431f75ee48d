// Fuzz target: the genome file reader. Any input either parses into a genome that validates and
// survives a write/read round trip unchanged, or is refused with InvalidInput (a message naming
// the defect). Any other exception, or a crash, is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/serialization.hpp>

namespace ev = taugait::evolution;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ev::GenomeFile file;
  try {
    file = ev::parse_genome(text, "fuzz");
  } catch (const ev::InvalidInput&) {
    return 0;
  }
  const std::string written = ev::genome_to_yaml(file);
  const ev::GenomeFile again = ev::parse_genome(written, "fuzz round trip");
  if (ev::genome_to_yaml(again) != written) std::abort();
  return 0;
}
