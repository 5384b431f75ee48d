#include <taugait/evolution_service/generation_table.hpp>

#include <fmt/format.h>

#include <array>

namespace taugait::evolution_service {

namespace {

// Doubles shortest-exact ("{}"), so a row reads back to the values computed; wall times rounded.
template <class T>
std::string exact(T v) {
  return fmt::format("{}", v);
}

constexpr std::array<GenerationColumn, 21> kColumns{{
    {"generation", [](const GenerationRow& r) { return exact(r.record.generation); }},
    {"best_fitness", [](const GenerationRow& r) { return exact(r.record.stats.best); }},
    {"mean_fitness", [](const GenerationRow& r) { return exact(r.record.stats.mean); }},
    {"std_fitness", [](const GenerationRow& r) { return exact(r.record.stats.stddev); }},
    {"best_fd", [](const GenerationRow& r) { return exact(r.record.fitness_distance.best); }},
    {"mean_fd", [](const GenerationRow& r) { return exact(r.record.fitness_distance.mean); }},
    {"std_fd", [](const GenerationRow& r) { return exact(r.record.fitness_distance.stddev); }},
    {"best_fm", [](const GenerationRow& r) { return exact(r.record.fitness_frequency.best); }},
    {"mean_fm", [](const GenerationRow& r) { return exact(r.record.fitness_frequency.mean); }},
    {"std_fm", [](const GenerationRow& r) { return exact(r.record.fitness_frequency.stddev); }},
    {"best_distance", [](const GenerationRow& r) { return exact(r.record.distance.best); }},
    {"mean_distance", [](const GenerationRow& r) { return exact(r.record.distance.mean); }},
    {"falls", [](const GenerationRow& r) { return exact(r.record.falls); }},
    {"errors", [](const GenerationRow& r) { return exact(r.record.errors); }},
    {"species", [](const GenerationRow& r) { return exact(r.record.stats.species); }},
    {"threshold", [](const GenerationRow& r) { return exact(r.record.stats.threshold); }},
    {"mean_connections", [](const GenerationRow& r) { return exact(r.record.stats.mean_connections); }},
    {"mean_hidden", [](const GenerationRow& r) { return exact(r.record.stats.mean_hidden); }},
    {"evaluations", [](const GenerationRow& r) { return exact(r.evaluations); }},
    {"seconds", [](const GenerationRow& r) { return fmt::format("{:.3f}", r.seconds); }},
    {"evaluations_per_second",
     [](const GenerationRow& r) { return fmt::format("{:.2f}", static_cast<double>(r.evaluations) / r.seconds); }},
}};

}  // namespace

std::span<const GenerationColumn> generation_columns() {
  return kColumns;
}

std::string generation_csv_header() {
  std::string line;
  for (std::size_t i = 0; i < kColumns.size(); ++i) line += (i ? "," : "") + std::string(kColumns[i].name);
  return line + "\n";
}

std::string generation_csv_row(const GenerationRow& row) {
  std::string line;
  for (std::size_t i = 0; i < kColumns.size(); ++i) line += (i ? "," : "") + kColumns[i].cell(row);
  return line + "\n";
}

}  // namespace taugait::evolution_service
