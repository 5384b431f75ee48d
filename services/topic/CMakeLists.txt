add_library(taugait_topic src/rate_meter.cpp src/topic_commands.cpp)
target_include_directories(taugait_topic PUBLIC include)
target_link_libraries(taugait_topic PUBLIC taugait_dds PRIVATE taugait_warnings)
