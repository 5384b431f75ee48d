# Benchmarks, separate from the tests. Build Release for numbers:
#   cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release && cmake --build build-release -j
#   build-release/bin/bench_evolution
find_package(benchmark REQUIRED)
add_executable(bench_evolution bench_evolution.cpp)
target_link_libraries(bench_evolution PRIVATE taugait_evolution taugait_gait benchmark::benchmark taugait_warnings)
target_compile_definitions(bench_evolution PRIVATE TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE taugait_sim benchmark::benchmark taugait_warnings)
target_compile_definitions(bench_sim PRIVATE TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_realtime_loop realtime_loop.cpp)
target_link_libraries(bench_realtime_loop PRIVATE taugait_dds taugait_warnings)
add_executable(bench_trial bench_trial.cpp)
target_link_libraries(bench_trial PRIVATE taugait_gait taugait_warnings)

add_executable(bench_bus bench_bus.cpp)
target_link_libraries(bench_bus PRIVATE taugait_hardware benchmark::benchmark taugait_warnings)
target_compile_definitions(bench_bus PRIVATE TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The physics convergence suite: candidate settings against a fine reference (not a timing).
add_executable(bench_convergence bench_convergence.cpp)
target_link_libraries(bench_convergence PRIVATE taugait_gait taugait_warnings)
target_compile_definitions(bench_convergence PRIVATE TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The MuJoCo speed anchor, only where Debian's libmujoco-dev is installed (benchmark-only).
# Found by header and library: Debian's mujocoConfig.cmake names /usr/include/libqhull_r, which
# only libqhull-dev provides, and CMake refuses such a target.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_executable(bench_mujoco bench_mujoco.cpp)
  target_include_directories(bench_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(bench_mujoco PRIVATE taugait_sim ${MUJOCO_LIBRARY} taugait_warnings)
  target_compile_definitions(bench_mujoco PRIVATE TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "libmujoco-dev not found: bench_mujoco (the MuJoCo speed anchor) is not built")
endif()

# The raw Fast DDS ping-pong floor of a lock-step tick (bench/pingpong.sh).
add_executable(bench_pingpong pingpong.cpp)
target_link_libraries(bench_pingpong PRIVATE taugait_dds taugait_warnings)

add_executable(bench_rtps_guard bench_rtps_guard.cpp)
target_link_libraries(bench_rtps_guard PRIVATE taugait_dds benchmark::benchmark taugait_warnings)

# One evolution service against N zero-cost workers (bench-only, in a child process): its capacity.
add_executable(bench_service_capacity bench_service_capacity.cpp)
target_link_libraries(bench_service_capacity PRIVATE taugait_evolution_service taugait_gait taugait_robot_dds taugait_config taugait_process taugait_warnings)
