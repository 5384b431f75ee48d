# `taugait bridge`: the DDS participant around an ServoRobot (hardware/).
find_package(nlohmann_json 3 REQUIRED)
add_library(taugait_bridge_node src/bridge_node.cpp)
target_include_directories(taugait_bridge_node PUBLIC include)
target_link_libraries(taugait_bridge_node PUBLIC taugait_dds PRIVATE taugait_hardware taugait_robot_dds taugait_config nlohmann_json::nlohmann_json taugait_warnings)
