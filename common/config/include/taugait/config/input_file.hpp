// Reading an input file whole, safely. Every file a command reads (configs, genomes, URDFs,
// profiles, CSVs) goes through here, so that a device (/dev/zero), a FIFO, a directory or a huge
// file is refused at once with its name, instead of blocking, or growing until the OOM killer
// comes (st_size is 0 for a device, so a size check alone would not stop it).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace taugait::config {

// Caps by kind of file: text configs and genomes are small; tables and checkpoints can be big.
inline constexpr std::size_t kMaxConfigBytes = 16u << 20;
inline constexpr std::size_t kMaxTableBytes = 512u << 20;

// The file's bytes, or "" with `error` set to a sentence naming `what` and `path`: not found,
// not a regular file (a FIFO is opened without blocking), larger than `max_bytes` (counted while
// reading, so a file that grows is caught too), or a read error.
std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what,
                            std::string& error);

// The same, throwing E(error).
template <class E>
std::string read_input_file_or_throw(const std::filesystem::path& path, std::size_t max_bytes,
                                     const std::string& what) {
  std::string error;
  std::string text = read_input_file(path, max_bytes, what, error);
  if (!error.empty()) throw E(error);
  return text;
}

// "" when `path` opens as a regular file, else the sentence read_input_file would give (for
// readers that stream a file rather than read it whole: recordings).
std::string regular_file_problem(const std::filesystem::path& path, const std::string& what);

}  // namespace taugait::config
