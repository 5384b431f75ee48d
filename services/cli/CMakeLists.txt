add_executable(taugait src/main.cpp src/logging.cpp src/common_options.cpp src/topic_cli.cpp src/recording_cli.cpp src/genome_cli.cpp src/substrate_cli.cpp src/sim_cli.cpp src/evolution_cli.cpp src/child.cpp src/controller_cli.cpp src/hardware_cli.cpp src/bus_cli.cpp src/transfer_cli.cpp src/security_cli.cpp src/experiment_cli.cpp src/view_cli.cpp)
target_include_directories(taugait PRIVATE include)
target_compile_definitions(taugait PRIVATE TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(taugait PRIVATE taugait_topic taugait_sim_node taugait_evolution_service taugait_controller taugait_hardware taugait_bridge_node taugait_experiment taugait_view taugait_view_render taugait_gait taugait_dds taugait_process taugait_config taugait_build_info CLI11::CLI11 taugait_warnings)
