// generations.csv: one row per generation. Its columns are listed once (name and cell), so the
// header and every row come from the same table and cannot drift apart.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <taugait/evolution_service/evolution_run.hpp>

namespace taugait::evolution_service {

// A finished generation as the table sees it.
struct GenerationRow {
  const GenerationRecord& record;
  std::size_t evaluations = 0;  // trials scored
  double seconds = 0;           // wall time of its evaluation
};

struct GenerationColumn {
  std::string_view name;
  std::string (*cell)(const GenerationRow&);
};

// generation, best/mean/std of F, F_d and F_m, best and mean distance, falls, errors, species,
// threshold, mean connections and hidden nodes, evaluations, seconds, evaluations per second.
std::span<const GenerationColumn> generation_columns();

std::string generation_csv_header();  // with its newline
std::string generation_csv_row(const GenerationRow& row);

}  // namespace taugait::evolution_service
