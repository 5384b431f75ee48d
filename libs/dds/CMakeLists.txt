add_library(taugait_dds
  src/options.cpp
  src/profiles.cpp
  src/participant.cpp
  src/authentication_log.cpp
  src/rtps_guard.cpp
  src/guarded_transport.cpp
  src/security_check.cpp
  src/endpoint.cpp
  src/take_loop.cpp
  src/shutdown.cpp
  src/shm_cleanup.cpp
  src/dynamic_sample.cpp
  src/discovery_graph.cpp
  src/raw_type.cpp)
taugait_embed_text(TARGET taugait_dds SYMBOL dds_profiles_xml FILE ${PROJECT_SOURCE_DIR}/configs/dds/profiles.xml)
target_include_directories(taugait_dds PUBLIC include)
target_link_libraries(taugait_dds
  PUBLIC taugait_msgs fastrtps yaml-cpp spdlog::spdlog Threads::Threads
  PRIVATE taugait_config taugait_warnings tinyxml2::tinyxml2 OpenSSL::Crypto)
