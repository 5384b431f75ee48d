#include <taugait/experiment/csv_table.hpp>

#include <fmt/format.h>

#include <charconv>
#include <sstream>

#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>

namespace taugait::experiment {

CsvTable read_csv_table(const std::filesystem::path& file, const std::set<std::string>& text_columns) {
  std::istringstream in(config::read_input_file_or_throw<BadInput>(file, config::kMaxTableBytes, "table"));
  std::string line;
  std::vector<std::string> header;
  if (std::getline(in, line)) {
    std::stringstream s(line);
    for (std::string h; std::getline(s, h, ',');) header.push_back(h);
  }
  CsvTable table;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    NumberRow row;
    std::map<std::string, std::string> text;
    std::stringstream s(line);
    std::size_t col = 0;
    for (std::string cell; std::getline(s, cell, ','); ++col) {
      if (col >= header.size()) break;
      if (text_columns.count(header[col])) {
        text[header[col]] = cell;
        continue;
      }
      // from_chars, not stod: stod throws on a subnormal (a fitness of 1e-309 is a number), and
      // it would take "1.5x" for 1.5.
      double v = 0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size())
        throw BadInput(
            fmt::format("'{}' line {}: column '{}' is not a number: '{}'", file.string(), line_no, header[col], cell));
      row[header[col]] = v;
    }
    if (col != header.size()) {
      throw BadInput(
          fmt::format("'{}' line {}: {} columns, the header has {}", file.string(), line_no, col, header.size()));
    }
    table.rows.push_back(std::move(row));
    table.text.push_back(std::move(text));
  }
  return table;
}

double at(const NumberRow& row, const std::string& key, const std::filesystem::path& file) {
  auto it = row.find(key);
  if (it == row.end()) throw BadInput("'" + file.string() + "' has no column '" + key + "'");
  return it->second;
}

}  // namespace taugait::experiment
