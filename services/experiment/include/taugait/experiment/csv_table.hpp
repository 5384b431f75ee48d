// The tables studies write (generations.csv, the robustness CSVs): a header line, then rows of
// numbers, with at most one text column (a method's name) kept apart from the numbers.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace taugait::experiment {

using NumberRow = std::map<std::string, double>;

struct CsvTable {
  std::vector<NumberRow> rows;
  std::vector<std::string> labels;  // per row, its `label_column` cell (empty without one)
};

// BadInput naming the file, the line and the column for a cell that is not a number, and the
// file and line for a row whose cell count differs from the header's.
CsvTable read_csv_table(const std::filesystem::path& file, const std::string& label_column = "");
// The row's `key`; BadInput naming the file and the column when it has none.
double at(const NumberRow& row, const std::string& key, const std::filesystem::path& file);

}  // namespace taugait::experiment
