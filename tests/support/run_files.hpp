// Reading what a run leaves behind, for tests that compare runs.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace taugait::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The cells of one CSV line (the analysis CSVs quote nothing).
inline std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
  return cells;
}

// A run's generations.csv without its timing columns (seconds, evaluations per second): what
// must be equal between two runs of the same seed, wherever and however they were evaluated.
inline std::string run_statistics(const std::filesystem::path& run_dir) {
  std::istringstream in(read_text(run_dir / "generations.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    for (int k = 0; k < 2; ++k) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

// One count of a run's dispatch.yaml (`key: N` per line); -1 when the file or key is missing.
inline long long dispatch_count(const std::filesystem::path& run_dir, const std::string& key) {
  std::istringstream in(read_text(run_dir / "dispatch.yaml"));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ": ", 0) == 0) return std::stoll(line.substr(key.size() + 2));
  }
  return -1;
}

}  // namespace taugait::test
