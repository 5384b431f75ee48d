# Between the robot seam and the DDS messages: conversions, command validation.
add_library(taugait_robot_dds src/conversions.cpp)
target_include_directories(taugait_robot_dds PUBLIC include)
target_link_libraries(taugait_robot_dds PUBLIC taugait_robot taugait_msgs PRIVATE taugait_warnings)
