# Strict YAML config reading shared by sim/ and hardware/ (unknown keys and bad values named).
add_library(taugait_config src/field_reader.cpp)
target_include_directories(taugait_config PUBLIC include)
target_link_libraries(taugait_config PUBLIC yaml-cpp PRIVATE taugait_warnings)
