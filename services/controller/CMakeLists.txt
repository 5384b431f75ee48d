# The substrate controller participant, the robot across DDS, and `taugait run`.
add_library(taugait_controller src/dds_robot.cpp src/dds_trial.cpp src/controller_core.cpp src/controller_node.cpp)
target_include_directories(taugait_controller PUBLIC include)
target_link_libraries(taugait_controller
  PUBLIC taugait_dds taugait_gait taugait_robot
  PRIVATE taugait_robot_dds taugait_process taugait_config taugait_warnings)
