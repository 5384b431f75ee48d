# Strict YAML config reading shared by sim/ and hardware/ (unknown keys and bad values named).
add_library(taugait_config src/field_reader.cpp src/data_dir.cpp src/input_file.cpp src/output_file.cpp
                           src/config_set.cpp)
target_include_directories(taugait_config PUBLIC include)
target_link_libraries(taugait_config PUBLIC yaml-cpp taugait_errors PRIVATE taugait_warnings ${CMAKE_DL_LIBS})
# The development fallback of data_dir(); an installed binary finds <prefix>/share/taugait.
target_compile_definitions(taugait_config PRIVATE TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
