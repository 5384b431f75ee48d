# Studies over many runs (the seed paper's experiment): the study plan and its directories, the
# analysis of finished runs (champions decoded and replayed, gait coordination, rank tests) and
# the report. No DDS: the runs themselves are the evolution service's.
add_library(taugait_experiment src/study.cpp src/coordination.cpp src/rank_sum_test.cpp src/study_analysis.cpp
                               src/study_report.cpp src/transfer.cpp src/effect_size.cpp src/network_drawings.cpp
                               src/experiment_definition.cpp src/paper_claims.cpp src/report_cells.cpp src/robustness.cpp
                               src/study_scheduler.cpp src/multiple_comparisons.cpp src/delay_ablation.cpp
                               src/progress_format.cpp src/study_progress.cpp src/csv_table.cpp
                               src/study_comparison.cpp src/arm_comparisons.cpp
                               src/transfer_study.cpp src/study_resume.cpp src/study_runner.cpp)
target_include_directories(taugait_experiment PUBLIC include)
target_link_libraries(taugait_experiment
  PUBLIC taugait_evolution taugait_robot taugait_gait taugait_config taugait_process yaml-cpp
  PRIVATE taugait_sim fmt::fmt spdlog::spdlog taugait_warnings)
