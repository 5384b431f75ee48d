# taugait's error vocabulary (BadInput, Unavailable) and the exit status of each: header only.
add_library(taugait_errors INTERFACE)
target_include_directories(taugait_errors INTERFACE include)
