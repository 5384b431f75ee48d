// main() of every test executable that opens DDS participants: refuses to run anywhere but in a
// private, loopback-only network namespace.
#include <gtest/gtest.h>

#include <cstdio>

#include "isolation.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing tests (ctest discovery) opens nothing and may run anywhere.
  if (!::testing::GTEST_FLAG(list_tests)) {
    const std::string problem = taugait::test::isolation_problem();
    if (!problem.empty()) {
      std::fprintf(stderr, "refusing to open DDS participants: %s\n", problem.c_str());
      return 2;
    }
  }
  return RUN_ALL_TESTS();
}
