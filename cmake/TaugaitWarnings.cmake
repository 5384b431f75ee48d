# Our own code is compiled with every warning as an error. Generated code (fastddsgen output) is
# not ours and is consumed through SYSTEM include directories instead.
add_library(taugait_warnings INTERFACE)
target_compile_options(taugait_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror)
# Implicit narrowing (double to float or int, 64 to 32 bits) is an error too. GCC's -Wconversion
# only: clang's also turns on -Wsign-conversion, which flags every size_t/int index mix; the
# clang builds (fuzzing, clang-tidy) leave it out.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(taugait_warnings INTERFACE -Wconversion)
endif()
# No -ffast-math, no -march=native: bit-reproducible physics and control need IEEE semantics and
# one instruction selection (docs/simulator-performance.md; determinism needs the same binary and CPU class).
# GCC 12 reports false -Wrestrict (and -Warray-bounds) errors inside libstdc++'s std::string
# code at -O3 (GCC bug 105651); the Release build would fail on code that is correct. That one
# diagnostic is left out on GCC 12; every other warning stays an error.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(taugait_warnings INTERFACE -Wno-restrict)
endif()
# Under the sanitizers (TAUGAIT_SANITIZE), GCC 12's flow analysis reports uninitialised reads
# inside libstdc++'s std::function and std::regex (false positives of the instrumented code):
# they stay warnings in that build only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT TAUGAIT_SANITIZE STREQUAL "")
  target_compile_options(taugait_warnings INTERFACE -Wno-error=maybe-uninitialized)
endif()
