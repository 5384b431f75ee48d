# Recordings: MCAP files (writer, reader) with ros2msg schemas and CDR messages. DDS-free; the
# recorder and player participants wrap it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)

# The shipped ROS 2 .msg files, compiled in: the schemas of taugait's own types.
file(GLOB msg_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ros/taugait_msgs/msg/*.msg)
# Read at configure time: an edited .msg must configure again, or the build keeps the old text.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${msg_files})
set(defs "")
foreach(f IN LISTS msg_files)
  get_filename_component(name ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND defs "    {\"${name}\", R\"msg(${text})msg\"},\n")
endforeach()
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated/taugait_msg_definitions.hpp)
file(CONFIGURE OUTPUT ${generated} CONTENT "// Generated from ros/taugait_msgs/msg/*.msg by libs/recording/CMakeLists.txt.
#pragma once
#include <map>
#include <string_view>
namespace taugait::recording {
inline const std::map<std::string_view, std::string_view> kTaugaitMsgDefinitions = {
@defs@};
}  // namespace taugait::recording
" @ONLY)

add_library(taugait_recording src/mcap.cpp src/ros2msg_schemas.cpp)
target_include_directories(taugait_recording PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(taugait_recording PUBLIC taugait_errors PRIVATE taugait_config PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB taugait_warnings)
