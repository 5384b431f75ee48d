// Two studies compared on the per-run endpoints both measured: the values per method in run order,
// the rank test and Holm over every row, the files written, and the errors for missing inputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <taugait/errors/errors.hpp>
#include <taugait/experiment/csv_table.hpp>
#include <taugait/experiment/multiple_comparisons.hpp>
#include <taugait/experiment/rank_sum_test.hpp>
#include <taugait/experiment/study_comparison.hpp>

namespace fs = std::filesystem;
using namespace taugait::experiment;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// A study with the four CSVs compare_studies reads; `share(method, run)` and `best(method, run)`
// give its robust_top10 and final best values, run r's champion scores r and r + 1 under the two
// perturbations (its top genome 100: not a champion), every other endpoint is the same in every run.
template <class Share, class Best>
fs::path study(const std::string& name, const std::vector<std::string>& methods, std::uint32_t runs, Share share,
               Best best) {
  const fs::path d = fs::path(::testing::TempDir()) / ("comparison_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  StudyPlan p;
  p.name = name, p.methods = methods, p.runs = runs, p.primary_endpoint = "robust_top10";
  write_study_file(d, p);
  std::string robust = "method,run,robust_share\n",
              secondary = "method,run,last20_mean,final_best,champion_fine_fitness,sustained_share,last20_species\n",
              analysis = "method,run,seed,champion_fitness\n",
              trials = "method,run,kind,genome,nominal_fitness,kept_fraction,f1,f2\n";
  for (const auto& m : methods) {
    for (std::uint32_t r = runs; r >= 1; --r) {  // newest first: the values must come back in run order
      robust += m + "," + std::to_string(r) + "," + std::to_string(share(m, r)) + "\n";
      secondary += m + "," + std::to_string(r) + ",1.5," + std::to_string(best(m, r)) + ",2,0.5,7\n";
      analysis += m + "," + std::to_string(r) + "," + std::to_string(r) + ",3\n";
      trials += m + "," + std::to_string(r) + ",champion,7,3,0.5," + std::to_string(r) + "," + std::to_string(r + 1) +
                "\n" + m + "," + std::to_string(r) + ",top 1,8,3,0.5,100,100\n";
    }
  }
  write(d / "robustness" / "robust_top10.csv", robust);
  write(d / "robustness" / "secondary.csv", secondary);
  write(d / "analysis" / "runs.csv", analysis);
  write(d / "robustness" / "robustness.csv", trials);
  return d;
}

const ComparedEndpoint& row(const StudyComparison& c, const std::string& endpoint, const std::string& method) {
  for (const auto& r : c.rows)
    if (r.endpoint == endpoint && r.method == method) return r;
  throw std::runtime_error("no row " + endpoint + " " + method);
}

}  // namespace

TEST(StudyComparison, SharedMethodsPerEndpointInRunOrderWithHolmOverEveryTestingRow) {
  const fs::path a = study(
      "baseline", {"tau-hyperneat", "hyperneat"}, 3, [](const std::string&, std::uint32_t r) { return 0.1 * (r - 1); },
      [](const std::string& m, std::uint32_t r) { return m == "hyperneat" ? 1.0 : 2.0 + r; });
  const fs::path b = study(
      "reference", {"tau-hyperneat", "hyperneat", "tau-zero"}, 4,
      [](const std::string&, std::uint32_t r) { return 0.5 + 0.1 * r; },
      [](const std::string& m, std::uint32_t r) { return m == "hyperneat" ? 1.0 : 5.0 + r; });
  const StudyComparison c = compare_studies(a, b);
  ASSERT_EQ(c.rows.size(), 16u);  // 8 endpoints x the 2 shared methods; tau-zero is b's alone
  for (const auto& r : c.rows) EXPECT_NE(r.method, "tau-zero");

  const auto& share = row(c, "robust_share", "tau-hyperneat");
  EXPECT_EQ(share.a, (std::vector<double>{0, 0.1, 0.2}));
  EXPECT_EQ(share.b, (std::vector<double>{0.6, 0.7, 0.8, 0.9}));
  EXPECT_DOUBLE_EQ(share.p, mann_whitney_u(share.a, share.b).p_two_sided);

  // The champions' rows of robustness.csv only, each the mean over its perturbations.
  EXPECT_EQ(row(c, "champion_perturbed_mean", "hyperneat").a, (std::vector<double>{1.5, 2.5, 3.5}));
  EXPECT_EQ(row(c, "champion_perturbed_mean", "hyperneat").b, (std::vector<double>{1.5, 2.5, 3.5, 4.5}));
  // Every value the same on both sides tests nothing: no p, and no share of the Holm family.
  EXPECT_TRUE(std::isnan(row(c, "final_best", "hyperneat").p));
  EXPECT_TRUE(std::isnan(row(c, "champion_fitness", "tau-hyperneat").holm));
  std::vector<double> p;
  for (const auto& r : c.rows)
    if (!std::isnan(r.p)) p.push_back(r.p);
  ASSERT_EQ(p.size(), 5u);  // robust_share and champion_perturbed_mean twice, final_best for tau
  const auto holm = holm_adjusted(p);
  std::size_t k = 0;
  for (const auto& r : c.rows)
    if (!std::isnan(r.p)) {
      EXPECT_DOUBLE_EQ(r.holm, holm[k++]) << r.endpoint << " " << r.method;
    }

  const fs::path md = write_study_comparison(c);
  EXPECT_EQ(md, a / "comparison" / "reference.md");
  std::ifstream csv(a / "comparison" / "reference.csv");
  std::string header, first;
  std::getline(csv, header), std::getline(csv, first);
  EXPECT_EQ(header, "method,endpoint,runs_a,runs_b,mean_a,mean_b,p,holm_p,cliffs_delta");
  EXPECT_THAT(first, ::testing::StartsWith("tau-hyperneat,robust_share,3,4,0.1"));
  EXPECT_THAT(first, ::testing::EndsWith(",-1"));  // every baseline run below every reference run
  std::ifstream runs(a / "comparison" / "reference_runs.csv");
  std::string line;
  std::getline(runs, line);
  EXPECT_EQ(line, "endpoint,method,study,value");
  std::size_t n = 0;
  for (; std::getline(runs, line); ++n) {
  }
  EXPECT_EQ(n, 16u * (3 + 4));  // every row, each baseline run and each reference run
}

TEST(StudyComparison, MissingInputsAndNoSharedMethodAreNamed) {
  const auto one = [](const std::string&, std::uint32_t) { return 1.0; };
  const fs::path a = study("lonely", {"hyperneat"}, 2, one, one);
  const fs::path b = study("other", {"tau-hyperneat"}, 2, one, one);
  EXPECT_THAT([&] { compare_studies(a, b); }, ThrowsMessage<taugait::BadInput>(HasSubstr("share no method")));
  const fs::path c = study("unassessed", {"hyperneat"}, 2, one, one);
  fs::remove(c / "robustness" / "robust_top10.csv");
  EXPECT_THAT([&] { compare_studies(a, c); },
              ThrowsMessage<taugait::BadInput>(
                  AllOf(HasSubstr("robust_top10.csv' is missing"), HasSubstr("experiment robustness"))));
  const fs::path d = study("garbled", {"hyperneat"}, 2, one, one);
  write(d / "analysis" / "runs.csv", "method,run,seed,champion_fitness\nhyperneat,1,1,ten\n");
  EXPECT_THAT([&] { compare_studies(a, d); },
              ThrowsMessage<taugait::BadInput>(HasSubstr("line 2: column 'champion_fitness' is not a number: 'ten'")));
}

TEST(CsvTable, ReadsEveryNumberTheStudiesWriteAndNamesACellThatIsNone) {
  const fs::path f = fs::path(::testing::TempDir()) / "csv_table.csv";
  // A best F of 1e-309 (a subnormal, which std::stod refuses), a NaN gait measure, a negative zero.
  write(f, "method,run,best_fitness,phase_shift,mean\nhyperneat,1,1.088302026407983e-309,nan,-0\n");
  const CsvTable t = read_csv_table(f, {"method"});
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.text[0].at("method"), "hyperneat");
  EXPECT_EQ(at(t.rows[0], "best_fitness", f), 1.088302026407983e-309);
  EXPECT_TRUE(std::isnan(at(t.rows[0], "phase_shift", f)));
  EXPECT_EQ(t.rows[0].count("method"), 0u);  // a text column is not a number column
  write(f, "run,best_fitness\n1,1.5x\n");
  EXPECT_THAT([&] { read_csv_table(f); },
              ThrowsMessage<taugait::BadInput>(HasSubstr("line 2: column 'best_fitness' is not a number: '1.5x'")));
  write(f, "run,best_fitness,species\n1,,2\n");
  EXPECT_THAT([&] { read_csv_table(f); }, ThrowsMessage<taugait::BadInput>(HasSubstr("is not a number: ''")));
}
