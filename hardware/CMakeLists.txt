# The AX-12A hardware side: Dynamixel Protocol 1.0, serial port, bus driver, Ax12Robot, the virtual
# bus; the bridge participant lives in node/.
add_library(taugait_hardware src/protocol1.cpp src/serial_port.cpp src/virtual_bus.cpp src/ax12_bus.cpp src/emulator.cpp src/ax12_robot.cpp src/hardware_config.cpp src/bus_timing.cpp src/adapter_latency.cpp src/bus_supervisor.cpp src/bus_tools.cpp)
target_link_libraries(taugait_hardware PUBLIC Threads::Threads taugait_robot PRIVATE taugait_config fmt::fmt)
target_include_directories(taugait_hardware PUBLIC include)
target_link_libraries(taugait_hardware PRIVATE taugait_warnings)

# `taugait bridge`: the DDS participant around an Ax12Robot.
add_library(taugait_bridge_node node/src/bridge_node.cpp)
target_include_directories(taugait_bridge_node PUBLIC node/include)
target_link_libraries(taugait_bridge_node PUBLIC taugait_dds PRIVATE taugait_hardware taugait_robot_dds taugait_warnings)
