cmake_minimum_required(VERSION 3.25)
project(taugait VERSION 0.1.0 DESCRIPTION "Quadratot gait learning with NEAT, HyperNEAT and tau-HyperNEAT over DDS"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Physics-heavy tests want optimisation; debug info keeps gdb useful.
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TAUGAIT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TAUGAIT_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(TAUGAIT_BUILD_PYTHON "Build the Python module taugait (pybind11) under python/" ON)
if(TAUGAIT_BUILD_PYTHON)
  # The static libraries go into the Python module too, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
option(TAUGAIT_FUZZ "Build the libFuzzer targets (clang), everything with ASan and UBSan (scripts/fuzz.sh)" OFF)

# The whole suite under a sanitizer (scripts/sanitize.sh): "address" (ASan + UBSan, aborting on
# the first report) or "thread" (TSan). Fast DDS itself is not instrumented.
set(TAUGAIT_SANITIZE "" CACHE STRING "Build everything with a sanitizer: address (with undefined) or thread")
if(TAUGAIT_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(TAUGAIT_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT TAUGAIT_SANITIZE STREQUAL "")
  message(FATAL_ERROR "TAUGAIT_SANITIZE='${TAUGAIT_SANITIZE}': give address or thread")
endif()

if(TAUGAIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TAUGAIT_FUZZ needs clang (CXX=clang++-14); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # the security check reads certificates and S/MIME like the plugins

include(cmake/TaugaitWarnings.cmake)
include(cmake/TaugaitEmbed.cmake)

enable_testing()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(evolution)
add_subdirectory(sim)
add_subdirectory(hardware)
add_subdirectory(libs)
add_subdirectory(services)

if(TAUGAIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The fuzz build instruments everything with ASan, which a module loaded into python3 cannot be.
if(TAUGAIT_BUILD_PYTHON AND NOT TAUGAIT_FUZZ AND TAUGAIT_SANITIZE STREQUAL "")
  add_subdirectory(python)
endif()

if(TAUGAIT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# An installed taugait: the binary, and its data in <prefix>/share/taugait, where the binary
# finds them (config::data_dir). `taugait render` and the viewer's page bundling need the source
# tree's node_modules and stay development tools.
include(GNUInstallDirs)
install(TARGETS taugait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/taugait/configs)
install(PROGRAMS scripts/plot_run.py scripts/plot_study.py scripts/plot_comparison.py scripts/isolated
        DESTINATION ${CMAKE_INSTALL_DATADIR}/taugait/scripts)
