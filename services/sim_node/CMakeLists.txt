# `taugait sim`: the DDS participant around a BulletRobot (sim/).
add_library(taugait_sim_node src/sim_node.cpp)
target_include_directories(taugait_sim_node PUBLIC include)
target_link_libraries(taugait_sim_node PUBLIC taugait_dds PRIVATE taugait_sim taugait_robot_dds taugait_config taugait_warnings)
