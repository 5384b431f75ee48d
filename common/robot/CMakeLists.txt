# The robot seam (header-only, no DDS): what the controller talks to, whatever is behind it.
add_library(taugait_robot INTERFACE)
target_include_directories(taugait_robot INTERFACE include)
