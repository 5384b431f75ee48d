# The simulator: URDF (urdfdom) -> Bullet btMultiBody (double precision), the AX-12A servo model,
# the gait trial and the paper's fitness. No DDS here; the participant is services/sim_node/.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# float64 is the project's physics: every committed result was computed with it. float32 exists
# only to measure what single precision would cost and change (docs/simulator-performance.md).
set(TAUGAIT_BULLET_PRECISION "float64" CACHE STRING "Bullet's scalar: float64 (the project's physics) or float32")
if(TAUGAIT_BULLET_PRECISION STREQUAL "float64")
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
elseif(TAUGAIT_BULLET_PRECISION STREQUAL "float32")
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
else()
  message(FATAL_ERROR "TAUGAIT_BULLET_PRECISION='${TAUGAIT_BULLET_PRECISION}': give float64 or float32")
endif()
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

add_library(taugait_sim
  src/robot_model.cpp
  src/kinematic_tree.cpp
  src/sim_config.cpp
  src/servo_model.cpp
  src/bullet_robot.cpp
  src/fitness.cpp
  src/trial.cpp
  src/trial_loop.cpp
  src/signals_csv.cpp)
target_include_directories(taugait_sim PUBLIC include)
target_link_libraries(taugait_sim
  PUBLIC taugait_robot taugait_errors Eigen3::Eigen PkgConfig::BULLET
  PRIVATE taugait_config PkgConfig::URDFDOM fmt::fmt taugait_warnings)

