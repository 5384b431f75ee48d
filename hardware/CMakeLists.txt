# The AX-12A hardware side (issue 6, in progress): Dynamixel Protocol 1.0 so far.
add_library(taugait_hardware src/protocol1.cpp src/serial_port.cpp src/virtual_bus.cpp src/ax12_bus.cpp src/emulator.cpp)
target_link_libraries(taugait_hardware PUBLIC Threads::Threads)
target_include_directories(taugait_hardware PUBLIC include)
target_link_libraries(taugait_hardware PRIVATE taugait_warnings)
