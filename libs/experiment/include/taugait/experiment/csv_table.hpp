// The tables studies write (generations.csv, the robustness CSVs): a header line, then rows of
// numbers, with named text columns (a method's name, a genome's kind) kept apart from them.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace taugait::experiment {

using NumberRow = std::map<std::string, double>;

struct CsvTable {
  std::vector<NumberRow> rows;
  std::vector<std::map<std::string, std::string>> text;  // per row, its cells of the text columns
};

// BadInput naming the file, the line and the column for a cell that is not a number, and the
// file and line for a row whose cell count differs from the header's.
CsvTable read_csv_table(const std::filesystem::path& file, const std::set<std::string>& text_columns = {});
// The row's `key`; BadInput naming the file and the column when it has none.
double at(const NumberRow& row, const std::string& key, const std::filesystem::path& file);

}  // namespace taugait::experiment
