# The AX-12A hardware side (issue 6, in progress): Dynamixel Protocol 1.0 so far.
add_library(taugait_hardware src/protocol1.cpp)
target_include_directories(taugait_hardware PUBLIC include)
target_link_libraries(taugait_hardware PRIVATE taugait_warnings)
