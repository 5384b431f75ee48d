#include <taugait/sim/signals_csv.hpp>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <taugait/config/input_file.hpp>

namespace taugait::sim {

namespace {

const char* const kBase[] = {"base_x", "base_y", "base_z"};
const char* const kQuaternion[] = {"base_qx", "base_qy", "base_qz", "base_qw"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

void write_signals_csv(std::ostream& out, const TrialSignals& s, const std::vector<std::string>& joint_names) {
  out << "time";
  for (const auto& n : joint_names) out << ",command_" << n;
  for (const auto& n : joint_names) out << ",position_" << n;
  for (const char* c : kBase) out << "," << c;
  for (const char* c : kQuaternion) out << "," << c;
  out << "\n";
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    out << fmt::format("{}", s.time[i]);
    for (double v : s.command[i]) out << fmt::format(",{}", v);
    for (double v : s.position[i]) out << fmt::format(",{}", v);
    for (double v : s.base_position[i]) out << fmt::format(",{}", v);
    const std::array<double, 4> q =
        i < s.base_orientation.size() ? s.base_orientation[i] : std::array<double, 4>{0, 0, 0, 1};
    for (double v : q) out << fmt::format(",{}", v);
    out << "\n";
  }
}

namespace {
constexpr double kMaxSignalsSpan = 86400;  // s: a day of signals is far beyond any trial or session
}  // namespace

SignalsFile read_signals_csv(const std::filesystem::path& file, const std::vector<std::string>& joint_names) {
  std::istringstream in(
      config::read_input_file_or_throw<std::invalid_argument>(file, config::kMaxTableBytes, "the signals file"));
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(file.string() + " is empty: expected a CSV header");
  if (line.find('\0') != std::string::npos)
    throw std::invalid_argument(file.string() + " is not a signals CSV (its first line holds binary bytes)");
  const auto header = split(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  auto find = [&](const std::string& name) -> std::optional<std::size_t> {
    auto it = column.find(name);
    return it == column.end() ? std::nullopt : std::optional(it->second);
  };
  auto required = [&](const std::string& name) {
    auto c = find(name);
    if (!c) throw std::invalid_argument(file.string() + ": no column '" + name + "' in the header");
    return *c;
  };
  // All of a group, or none of it.
  auto group = [&](const std::vector<std::string>& names) -> std::optional<std::vector<std::size_t>> {
    std::vector<std::size_t> cols;
    for (const auto& n : names)
      if (auto c = find(n)) cols.push_back(*c);
    if (cols.empty()) return std::nullopt;
    if (cols.size() != names.size())
      for (const auto& n : names) required(n);  // names the first one missing
    return cols;
  };
  const std::size_t time_col = required("time");
  std::vector<std::string> position_names, command_names;
  for (const auto& n : joint_names) position_names.push_back("position_" + n), command_names.push_back("command_" + n);
  std::vector<std::size_t> position_cols;
  position_cols.reserve(position_names.size());
  for (const auto& n : position_names) position_cols.push_back(required(n));
  const auto command_cols = group(command_names);
  const auto base_cols = group({kBase[0], kBase[1], kBase[2]});
  const auto quat_cols = group({kQuaternion[0], kQuaternion[1], kQuaternion[2], kQuaternion[3]});

  SignalsFile f;
  f.has_command = command_cols.has_value();
  f.has_base = base_cols.has_value();
  f.has_orientation = quat_cols.has_value();
  auto& s = f.signals;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto cells = split(line);
    auto value = [&](std::size_t col) {
      if (col >= cells.size())
        throw std::invalid_argument(fmt::format("{}:{}: {} cells, the header has {}: no value for '{}'", file.string(),
                                                line_no, cells.size(), header.size(), header[col]));
      const std::string& text = cells[col];
      double v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        throw std::invalid_argument(
            fmt::format("{}:{}: column '{}' is '{}', not a finite number", file.string(), line_no, header[col], text));
      return v;
    };
    const double time = value(time_col);
    if (!s.time.empty() && time < s.time.back())
      throw std::invalid_argument(
          fmt::format("{}:{}: time {} is before the previous row's {}: rows must be in time order", file.string(),
                      line_no, time, s.time.back()));
    if (!s.time.empty() && time - s.time.front() > kMaxSignalsSpan)
      throw std::invalid_argument(fmt::format("{}:{}: time {} is more than {} s after the first row's: not a trial's",
                                              file.string(), line_no, time, kMaxSignalsSpan));
    s.time.push_back(time);
    robot::JointArray position(joint_names.size()), command(joint_names.size());
    for (std::size_t j = 0; j < position_cols.size() && j < position.size(); ++j) position[j] = value(position_cols[j]);
    if (command_cols)
      for (std::size_t j = 0; j < command_cols->size() && j < command.size(); ++j)
        command[j] = value((*command_cols)[j]);
    s.position.push_back(position);
    s.command.push_back(command);
    std::array<double, 3> p{};
    if (base_cols)
      for (int k = 0; k < 3; ++k) p[k] = value((*base_cols)[k]);
    s.base_position.push_back(p);
    std::array<double, 4> q{0, 0, 0, 1};
    if (quat_cols)
      for (int k = 0; k < 4; ++k) q[k] = value((*quat_cols)[k]);
    s.base_orientation.push_back(q);
  }
  if (s.time.empty()) throw std::invalid_argument(file.string() + " has a header but no rows");
  return f;
}

}  // namespace taugait::sim
