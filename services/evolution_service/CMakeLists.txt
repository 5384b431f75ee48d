# The evolution service, its DDS batch evaluator, and the evaluation worker.
add_library(taugait_evolution_service src/addressee_filter.cpp src/evolution_service.cpp src/dds_evaluator.cpp src/worker.cpp src/plot_script.cpp
  src/run_directory.cpp src/dispatcher.cpp src/evolution_run.cpp src/generation_table.cpp)
target_include_directories(taugait_evolution_service PUBLIC include)
target_link_libraries(taugait_evolution_service
  PUBLIC taugait_dds taugait_evolution taugait_gait
  PRIVATE taugait_controller taugait_robot_dds taugait_config taugait_build_info taugait_warnings)
