// The zero-cost workers of bench_service_capacity can never score a real run: they announce a
// set-up fingerprint of their own, so a real evolution service sends them nothing and its run is
// the one a real worker alone gives.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <regex>

#include "process.hpp"
#include "run_files.hpp"
#include "waiting.hpp"

using taugait::test::finish;
using taugait::test::Process;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

TEST(BenchWorkers, ARealServiceSendsTheZeroCostWorkersNothing) {
  const fs::path bench = fs::path(taugait::test::taugait_bin()).parent_path() / "bench_service_capacity";
  const fs::path dir = fs::path(::testing::TempDir()) / "bench_workers_run";
  fs::remove_all(dir);
  Process fakes({bench.string(), "--fake-workers", "2", "--fingerprint", "bench-only test", "--delay-ms", "0"});
  Process evolution({taugait::test::taugait_bin(), "evolution", "--out", dir.string(), "--population", "8",
                     "--generations", "2", "--no-plot"});
  // The real worker joins only once the service has seen both zero-cost ones: a run that ends
  // before they announce themselves would show nothing.
  for (const char* fake :
       {"worker zero-cost-1 on bench has other configs", "worker zero-cost-2 on bench has other configs"})
    ASSERT_TRUE(evolution.wait_for_stderr(fake, 60s)) << evolution.err();
  Process worker({taugait::test::taugait_bin(), "worker", "--id", "real"});
  ASSERT_EQ(finish(evolution), 0) << evolution.err();
  fakes.signal(SIGTERM);
  ASSERT_EQ(fakes.wait(20s).value_or(-1), 0) << fakes.err();
  // Both were seen, and both were refused for their configs: not one request reached them.
  EXPECT_TRUE(std::regex_search(fakes.out(), std::regex("^zero-cost-1 0$", std::regex::multiline))) << fakes.out();
  EXPECT_TRUE(std::regex_search(fakes.out(), std::regex("^zero-cost-2 0$", std::regex::multiline))) << fakes.out();
  EXPECT_EQ(taugait::test::dispatch_count(dir, "mismatched_workers"), 2) << evolution.err();
  EXPECT_EQ(taugait::test::dispatch_count(dir, "requests"), 16) << evolution.err();  // all to the real one
}
