# The AX-12A hardware side: Dynamixel Protocol 1.0, serial port, bus driver, ServoRobot, the virtual
# bus; the bridge participant is services/bridge/.
add_library(taugait_hardware src/protocol1.cpp src/protocol2.cpp src/protocol2_bus.cpp src/virtual_x_bus.cpp src/serial_port.cpp src/virtual_bus.cpp src/ax12_bus.cpp src/emulator.cpp src/servo_robot.cpp src/ax12_servo_bus.cpp src/x_servo_bus.cpp src/hardware_config.cpp src/bus_timing.cpp src/adapter_latency.cpp src/bus_supervisor.cpp src/bus_tools.cpp)
target_link_libraries(taugait_hardware PUBLIC Threads::Threads taugait_robot taugait_errors PRIVATE taugait_config fmt::fmt)
target_include_directories(taugait_hardware PUBLIC include)
target_link_libraries(taugait_hardware PRIVATE taugait_warnings)

