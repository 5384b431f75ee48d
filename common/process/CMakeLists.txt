# Child processes (posix_spawn): this executable or another program, with its signals unblocked,
# its output to a log, stopped when its owner goes. Used by every part that starts a process.
add_library(taugait_process src/child_process.cpp src/run_supervisor.cpp)
target_include_directories(taugait_process PUBLIC include)
target_link_libraries(taugait_process PUBLIC taugait_errors PRIVATE taugait_warnings)
