// Writing a file so that a reader never sees half of it: the bytes go to a temporary file beside
// it, are synced, and the temporary file is renamed over the target. A crash leaves the old file
// or the new one, never a mix. Checkpoints, run files, results and readiness files go through here.
#pragma once

#include <filesystem>
#include <string>

namespace taugait::config {

// "" on success, else a sentence naming the file and the cause (cannot create, disk full,
// cannot rename); the temporary file is then removed.
std::string write_file_atomically(const std::filesystem::path& path, const std::string& content);

// The same, throwing E(sentence).
template <class E>
void write_file_atomically_or_throw(const std::filesystem::path& path, const std::string& content) {
  if (std::string error = write_file_atomically(path, content); !error.empty()) throw E(error);
}

}  // namespace taugait::config
