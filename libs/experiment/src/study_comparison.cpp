#include <taugait/experiment/study_comparison.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/experiment/csv_table.hpp>
#include <taugait/experiment/effect_size.hpp>
#include <taugait/experiment/multiple_comparisons.hpp>
#include <taugait/experiment/rank_sum_test.hpp>
#include <taugait/experiment/report_cells.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;

namespace {

struct Endpoint {
  const char* file;    // under the study directory
  const char* column;  // the per-run value's column (or its name, for a computed one)
  const char* what;
  bool champions_only = false;                                   // robustness.csv: the champions' rows
  double (*value)(const NumberRow&, const fs::path&) = nullptr;  // computed from the row, else `column`
};

// A robustness.csv row's mean F over its perturbations (columns f1, f2, ...).
double mean_perturbed(const NumberRow& row, const fs::path& file) {
  double sum = 0;
  std::size_t n = 0;
  for (; row.count("f" + std::to_string(n + 1)); ++n) sum += row.at("f" + std::to_string(n + 1));
  if (n == 0) throw BadInput("'" + file.string() + "' has no perturbation columns f1, f2, ...");
  return sum / static_cast<double>(n);
}

// Every per-run endpoint a robust_top10 study reports, primary first.
const Endpoint kEndpoints[] = {
    {"robustness/robust_top10.csv", "robust_share", "robust_top10: share of the final best 10 that are robust"},
    {"analysis/runs.csv", "champion_fitness", "champion's F"},
    {"robustness/secondary.csv", "champion_fine_fitness", "champion's F at 960 Hz"},
    {"robustness/robustness.csv", "champion_perturbed_mean", "champion: mean F under the perturbations", true,
     mean_perturbed},
    {"robustness/robustness.csv", "kept_fraction", "champion: fraction of F kept", true},
    {"robustness/secondary.csv", "final_best", "best F, last generation"},
    {"robustness/secondary.csv", "last20_mean", "population mean F, last 20 generations"},
    {"robustness/secondary.csv", "sustained_share", "share of the final best 10 whose hips swing late"},
};

// A study's tables, each read once however many endpoints it holds.
class StudyTables {
 public:
  explicit StudyTables(fs::path study) : study_(std::move(study)) {}
  const CsvTable& get(const char* name) {
    auto it = tables_.find(name);
    if (it != tables_.end()) return it->second;
    const fs::path file = study_ / name;
    if (!fs::exists(file))
      throw BadInput(fmt::format("'{}' is missing: run `experiment {}` on '{}' first", file.string(),
                                 std::string(name).rfind("analysis", 0) == 0 ? "analyze" : "robustness",
                                 study_.string()));
    return tables_.emplace(name, read_csv_table(file, {"method", "kind"})).first->second;
  }
  const fs::path& dir() const { return study_; }

 private:
  fs::path study_;
  std::map<std::string, CsvTable> tables_;
};

// Per method, the endpoint's values in run order.
std::map<std::string, std::vector<double>> per_method(StudyTables& study, const Endpoint& e) {
  const fs::path file = study.dir() / e.file;
  const CsvTable& t = study.get(e.file);
  std::map<std::string, std::map<double, double>> by_run;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (e.champions_only) {
      const auto kind = t.text[i].find("kind");
      if (kind == t.text[i].end()) throw BadInput("'" + file.string() + "' has no column 'kind'");
      if (kind->second != "champion") continue;
    }
    const auto method = t.text[i].find("method");
    if (method == t.text[i].end()) throw BadInput("'" + file.string() + "' has no column 'method'");
    by_run[method->second][at(t.rows[i], "run", file)] =
        e.value ? e.value(t.rows[i], file) : at(t.rows[i], e.column, file);
  }
  std::map<std::string, std::vector<double>> out;
  for (const auto& [method, runs] : by_run)
    for (const auto& [run, v] : runs) out[method].push_back(v);
  return out;
}

}  // namespace

StudyComparison compare_studies(const fs::path& a, const fs::path& b) {
  StudyComparison c;
  c.a = read_study_file(a), c.b = read_study_file(b);
  c.a_dir = a, c.b_dir = b;
  std::vector<std::string> shared;
  for (const auto& m : c.a.methods)
    if (std::find(c.b.methods.begin(), c.b.methods.end(), m) != c.b.methods.end()) shared.push_back(m);
  if (shared.empty())
    throw BadInput(fmt::format("'{}' and '{}' share no method: nothing to compare", a.string(), b.string()));
  StudyTables ta(a), tb(b);
  for (const Endpoint& e : kEndpoints) {
    const auto va = per_method(ta, e), vb = per_method(tb, e);
    for (const auto& m : shared) {
      ComparedEndpoint row;
      row.endpoint = e.column, row.what = e.what, row.method = m;
      if (auto it = va.find(m); it != va.end()) row.a = it->second;
      if (auto it = vb.find(m); it != vb.end()) row.b = it->second;
      row.p = rank_test_p(row.a, row.b);
      c.rows.push_back(std::move(row));
    }
  }
  std::vector<double> p;
  for (const auto& r : c.rows) p.push_back(r.p);
  const std::vector<double> holm = holm_adjusted_secondary(p, std::vector<bool>(p.size(), false));
  for (std::size_t i = 0; i < c.rows.size(); ++i) c.rows[i].holm = holm[i];
  return c;
}

fs::path write_study_comparison(const StudyComparison& c) {
  const fs::path dir = c.a_dir / "comparison";
  fs::create_directories(dir);
  std::ostringstream csv;
  csv << "method,endpoint,runs_a,runs_b,mean_a,mean_b,p,holm_p,cliffs_delta\n";
  for (const auto& r : c.rows) {
    const auto mean = [](const std::vector<double>& v) { return v.empty() ? std::nan("") : summarize(v).mean; };
    csv << fmt::format("{},{},{},{},{},{},{},{},{}\n", r.method, r.endpoint, r.a.size(), r.b.size(), mean(r.a),
                       mean(r.b), r.p, r.holm, r.a.empty() || r.b.empty() ? std::nan("") : cliffs_delta(r.a, r.b));
  }
  evolution::write_file_atomically(dir / (c.b.name + ".csv"), csv.str());
  // Every run's value, for the figure (scripts/plot_comparison.py).
  std::ostringstream runs;
  runs << "endpoint,method,study,value\n";
  for (const auto& r : c.rows) {
    for (const auto& [study, values] : {std::pair(&c.a.name, &r.a), std::pair(&c.b.name, &r.b)})
      for (double v : *values) runs << fmt::format("{},{},{},{}\n", r.endpoint, r.method, *study, v);
  }
  evolution::write_file_atomically(dir / (c.b.name + "_runs.csv"), runs.str());

  std::ostringstream md;
  md << fmt::format("# `{}` against `{}` (exploratory)\n\n", c.a.name, c.b.name);
  md << fmt::format(
      "Each method both studies ran, on the per-run endpoints both measured: `{}` ({} runs per method) against "
      "`{}` ({} runs per method). Neither study's pre-registration includes this comparison, so it is exploratory: "
      "two-sided Mann-Whitney U per row, Holm over all {} rows that test something, effects as in the study "
      "reports. Values per row in `{}.csv`.\n\n",
      c.a.name, c.a.runs, c.b.name, c.b.runs,
      std::count_if(c.rows.begin(), c.rows.end(), [](const auto& r) { return !std::isnan(r.p); }), c.b.name);
  for (const StudyPlan* s : {&c.a, &c.b})
    if (!s->description.empty()) md << "- `" << s->name << "`: " << s->description << "\n";
  if (!c.a.description.empty() || !c.b.description.empty()) md << "\n";
  md << "| endpoint | method | " << c.a.name << " | " << c.b.name << " | test | Holm p | effect (" << c.a.name << " − "
     << c.b.name << ") |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : c.rows)
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r.what, label(r.method), mean_std(r.a), mean_std(r.b),
                      test_cell(r.a, r.b), std::isnan(r.holm) ? std::string("–") : fmt::format("{:.3g}", r.holm),
                      effect_cell(r.a, r.b));
  fs::path file = dir / (c.b.name + ".md");
  evolution::write_file_atomically(file, md.str());
  return file;
}

}  // namespace taugait::experiment
