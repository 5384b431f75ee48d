# A genome as a gait: decode it into a substrate controller for the Quadratot and score it in a
# trial. Joins the evolution core and the simulator; DDS only for the genome message conversion.
find_package(nlohmann_json 3 REQUIRED)
add_library(taugait_gait src/gait.cpp src/genome_msg.cpp src/setup_fingerprint.cpp src/evaluation_msg.cpp src/score.cpp src/substrate_generator.cpp
                         src/gait_controller.cpp src/joint_roles.cpp)
target_include_directories(taugait_gait PUBLIC include)
target_link_libraries(taugait_gait PUBLIC taugait_evolution taugait_sim taugait_robot taugait_msgs PRIVATE taugait_config yaml-cpp nlohmann_json::nlohmann_json tinyxml2::tinyxml2 fmt::fmt taugait_warnings)
