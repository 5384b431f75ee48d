# GoogleTest suites, run by ctest. Labels: unit (no network), integration (DDS participants,
# processes; run inside the private network namespace of scripts/test.sh).
add_library(taugait_test_support STATIC support/process.cpp support/isolation.cpp support/rtps_attack.cpp)
target_include_directories(taugait_test_support PUBLIC support)
target_link_libraries(taugait_test_support PUBLIC GTest::gtest taugait_warnings)
target_compile_definitions(taugait_test_support PUBLIC
  TAUGAIT_BIN="$<TARGET_FILE:taugait>"
  TAUGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(taugait_dds_test_main STATIC support/dds_test_main.cpp)
target_link_libraries(taugait_dds_test_main PUBLIC taugait_test_support)

# Every unit-test executable, as one target: `cmake --build B --target taugait_unit_tests -jN`
# builds them in parallel, where naming 60 targets on one command line builds them one by one
# (scripts/test.sh builds this under ASan + UBSan).
add_custom_target(taugait_unit_tests)

# taugait_test(<name> LABEL <label> [DOMAIN <id>] SOURCES ... LIBS ...)
# Every test of one executable shares a DDS domain and a resource lock, so tests of different
# executables can run in parallel without hearing each other.
function(taugait_test name)
  cmake_parse_arguments(T "" "LABEL;DOMAIN;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} taugait_test_support taugait_warnings GTest::gmock)
  if(T_LABEL STREQUAL "unit")
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
    add_dependencies(taugait_unit_tests ${name})
  else()
    target_link_libraries(${name} PRIVATE taugait_dds_test_main)
    add_dependencies(${name} taugait)
  endif()
  if(NOT T_DOMAIN)
    set(T_DOMAIN 0)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 30
    PROPERTIES LABELS ${T_LABEL} ENVIRONMENT "TAUGAIT_DOMAIN=${T_DOMAIN}" RESOURCE_LOCK ${name}
               TIMEOUT ${T_TIMEOUT})
endfunction()

taugait_test(test_topics LABEL unit SOURCES unit/test_topics.cpp LIBS taugait_msgs)
taugait_test(test_rate_meter LABEL unit SOURCES unit/test_rate_meter.cpp LIBS taugait_topic)
taugait_test(test_shm_cleanup LABEL unit SOURCES unit/test_shm_cleanup.cpp LIBS taugait_dds)
taugait_test(test_rtps_guard LABEL unit SOURCES unit/test_rtps_guard.cpp LIBS taugait_dds)
taugait_test(test_dynamic_sample LABEL unit SOURCES unit/test_dynamic_sample.cpp LIBS taugait_dds)

taugait_test(test_roundtrip LABEL integration DOMAIN 11 SOURCES integration/test_roundtrip.cpp LIBS taugait_dds)
taugait_test(test_profiles LABEL integration DOMAIN 12 SOURCES integration/test_profiles.cpp LIBS taugait_dds)
taugait_test(test_deadline LABEL integration DOMAIN 13 SOURCES integration/test_deadline.cpp LIBS taugait_dds)
taugait_test(test_topic_cli LABEL integration DOMAIN 14 SOURCES integration/test_topic_cli.cpp LIBS taugait_dds)
taugait_test(test_wire LABEL integration DOMAIN 15 SOURCES integration/test_wire.cpp LIBS taugait_dds)
taugait_test(test_install LABEL integration DOMAIN 42 SOURCES integration/test_install.cpp)
target_compile_definitions(test_install PRIVATE TAUGAIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
taugait_test(test_genome_draw LABEL integration SOURCES integration/test_genome_draw.cpp LIBS taugait_dds)
taugait_test(test_committed_generations LABEL integration SOURCES integration/test_committed_generations.cpp
             LIBS taugait_dds TIMEOUT 600)
taugait_test(test_ros_mirror_topics LABEL integration DOMAIN 41 SOURCES integration/test_ros_mirror_topics.cpp LIBS taugait_dds)

taugait_test(test_neat_config LABEL unit SOURCES unit/test_neat_config.cpp LIBS taugait_evolution)
taugait_test(test_genome LABEL unit SOURCES unit/test_genome.cpp LIBS taugait_evolution)
taugait_test(test_distance LABEL unit SOURCES unit/test_distance.cpp LIBS taugait_evolution)
taugait_test(test_reproduction LABEL unit SOURCES unit/test_reproduction.cpp LIBS taugait_evolution)
taugait_test(test_substrate LABEL unit SOURCES unit/test_substrate.cpp LIBS taugait_evolution taugait_gait)
taugait_test(test_population LABEL unit SOURCES unit/test_population.cpp LIBS taugait_evolution TIMEOUT 300)
taugait_test(test_serialization LABEL unit SOURCES unit/test_serialization.cpp LIBS taugait_evolution taugait_config fmt::fmt)
taugait_test(test_config_set LABEL unit SOURCES unit/test_config_set.cpp LIBS taugait_config)
taugait_test(test_verified_evaluator LABEL unit SOURCES unit/test_verified_evaluator.cpp LIBS taugait_evolution)
taugait_test(test_batch_evaluator LABEL unit SOURCES unit/test_batch_evaluator.cpp LIBS taugait_evolution)
taugait_test(test_run_directory LABEL unit SOURCES unit/test_run_directory.cpp LIBS taugait_evolution_service)
taugait_test(test_periodic_clock LABEL unit SOURCES unit/test_periodic_clock.cpp LIBS taugait_robot)
taugait_test(test_child_process LABEL unit SOURCES unit/test_child_process.cpp LIBS taugait_process)
taugait_test(test_dispatcher LABEL unit SOURCES unit/test_dispatcher.cpp LIBS taugait_evolution_service)
taugait_test(test_addressee_filter LABEL unit SOURCES unit/test_addressee_filter.cpp LIBS taugait_evolution_service)
taugait_test(test_evolution_run LABEL unit SOURCES unit/test_evolution_run.cpp LIBS taugait_evolution_service taugait_build_info)
taugait_test(test_view_model LABEL unit SOURCES unit/test_view_model.cpp LIBS taugait_view_core)
taugait_test(test_signals_csv LABEL unit SOURCES unit/test_signals_csv.cpp LIBS taugait_sim)
taugait_test(test_replay_timeline LABEL unit SOURCES unit/test_replay_timeline.cpp LIBS taugait_view_core taugait_recording taugait_sim)

taugait_test(test_sim LABEL unit SOURCES unit/test_sim.cpp LIBS taugait_sim taugait_config TIMEOUT 300)
taugait_test(test_sim_node LABEL integration DOMAIN 16 SOURCES integration/test_sim_node.cpp LIBS taugait_dds)
taugait_test(test_closed_loop LABEL integration DOMAIN 17 SOURCES integration/test_closed_loop.cpp LIBS taugait_dds yaml-cpp TIMEOUT 600)
taugait_test(test_setup_fingerprint LABEL unit SOURCES unit/test_setup_fingerprint.cpp LIBS taugait_gait)
taugait_test(test_evaluation_msg LABEL unit SOURCES unit/test_evaluation_msg.cpp LIBS taugait_gait)
taugait_test(test_score LABEL unit SOURCES unit/test_score.cpp LIBS taugait_gait)
taugait_test(test_substrate_generator LABEL unit SOURCES unit/test_substrate_generator.cpp LIBS taugait_gait fmt::fmt)
pkg_check_modules(TEST_URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
taugait_test(test_hexapod_urdf LABEL unit SOURCES unit/test_hexapod_urdf.cpp
             LIBS taugait_gait taugait_sim taugait_evolution taugait_errors taugait_hardware PkgConfig::TEST_URDFDOM)
taugait_test(test_study_progress LABEL unit SOURCES unit/test_study_progress.cpp LIBS taugait_experiment)
taugait_test(test_committed_champions LABEL unit SOURCES unit/test_committed_champions.cpp LIBS taugait_gait taugait_evolution_service TIMEOUT 300)
taugait_test(test_controller_core LABEL unit SOURCES unit/test_controller_core.cpp LIBS taugait_controller)
taugait_test(test_controller LABEL integration DOMAIN 18 SOURCES integration/test_controller.cpp LIBS taugait_gait fmt::fmt yaml-cpp TIMEOUT 300)

taugait_test(test_protocol1 LABEL unit SOURCES unit/test_protocol1.cpp LIBS taugait_hardware)
taugait_test(test_protocol2 LABEL unit SOURCES unit/test_protocol2.cpp LIBS taugait_hardware)
taugait_test(test_virtual_x_bus LABEL unit SOURCES unit/test_virtual_x_bus.cpp LIBS taugait_hardware)
taugait_test(test_protocol2_bus LABEL unit SOURCES unit/test_protocol2_bus.cpp LIBS taugait_hardware)
taugait_test(test_ax12_bus LABEL unit SOURCES unit/test_ax12_bus.cpp LIBS taugait_hardware yaml-cpp)
taugait_test(test_servo_robot LABEL unit SOURCES unit/test_servo_robot.cpp LIBS taugait_hardware)
taugait_test(test_x_servo_robot LABEL unit SOURCES unit/test_x_servo_robot.cpp LIBS taugait_hardware)
taugait_test(test_bus_tools LABEL unit SOURCES unit/test_bus_tools.cpp LIBS taugait_hardware)
taugait_test(test_hotswap LABEL integration DOMAIN 19 SOURCES integration/test_hotswap.cpp LIBS taugait_dds)
taugait_test(test_bridge LABEL integration DOMAIN 20 SOURCES integration/test_bridge.cpp LIBS taugait_dds taugait_hardware yaml-cpp)

taugait_test(test_coordination LABEL unit SOURCES unit/test_coordination.cpp LIBS taugait_experiment)
taugait_test(test_rank_sum_test LABEL unit SOURCES unit/test_rank_sum_test.cpp LIBS taugait_experiment)
taugait_test(test_study LABEL unit SOURCES unit/test_study.cpp LIBS taugait_experiment)
taugait_test(test_study_comparison LABEL unit SOURCES unit/test_study_comparison.cpp LIBS taugait_experiment)
taugait_test(test_study_scheduler LABEL unit SOURCES unit/test_study_scheduler.cpp LIBS taugait_experiment)
taugait_test(test_study_runner LABEL unit SOURCES unit/test_study_runner.cpp LIBS taugait_experiment)
taugait_test(test_robustness LABEL unit SOURCES unit/test_robustness.cpp LIBS taugait_experiment taugait_sim)
taugait_test(test_delay_ablation LABEL unit SOURCES unit/test_delay_ablation.cpp LIBS taugait_experiment)
taugait_test(test_experiment_definition LABEL unit SOURCES unit/test_experiment_definition.cpp
             LIBS taugait_experiment taugait_sim)
taugait_test(test_transfer LABEL unit SOURCES unit/test_transfer.cpp LIBS taugait_experiment)
taugait_test(test_effect_size LABEL unit SOURCES unit/test_effect_size.cpp LIBS taugait_experiment)
taugait_test(test_multiple_comparisons LABEL unit SOURCES unit/test_multiple_comparisons.cpp LIBS taugait_experiment)
taugait_test(test_report_cells LABEL unit SOURCES unit/test_report_cells.cpp LIBS taugait_experiment)
taugait_test(test_paper_claims LABEL unit SOURCES unit/test_paper_claims.cpp LIBS taugait_experiment)
taugait_test(test_arm_comparisons LABEL unit SOURCES unit/test_arm_comparisons.cpp LIBS taugait_experiment)
taugait_test(test_study_resume LABEL unit SOURCES unit/test_study_resume.cpp LIBS taugait_experiment taugait_config)
taugait_test(test_trial_options LABEL unit SOURCES unit/test_trial_options.cpp LIBS taugait_sim)
taugait_test(test_config_fields LABEL unit SOURCES unit/test_config_fields.cpp LIBS taugait_sim taugait_config)
taugait_test(test_errors LABEL unit SOURCES unit/test_errors.cpp LIBS taugait_config taugait_evolution taugait_hardware taugait_process taugait_sim)
taugait_test(test_run_supervisor LABEL unit SOURCES unit/test_run_supervisor.cpp LIBS taugait_process)
taugait_test(test_trial_loop LABEL unit SOURCES unit/test_trial_loop.cpp LIBS taugait_sim)
taugait_test(test_experiment LABEL integration DOMAIN 21 SOURCES integration/test_experiment.cpp LIBS taugait_dds taugait_evolution
             TIMEOUT 600)

add_subdirectory(fuzz)
taugait_test(test_bad_input LABEL fault DOMAIN 25 SOURCES integration/test_bad_input.cpp LIBS taugait_dds)
taugait_test(test_faults LABEL fault DOMAIN 22 SOURCES integration/test_faults.cpp LIBS taugait_dds yaml-cpp TIMEOUT 600)

# Multi-host: the tests run inside with_hosts.sh, which builds 4 hosts (network namespaces on a
# bridge) inside the suite's private namespace. Needs root in that namespace (scripts/test.sh).
add_executable(test_multihost multihost/test_multihost.cpp)
target_link_libraries(test_multihost PRIVATE taugait_dds_test_main taugait_warnings yaml-cpp)
add_dependencies(test_multihost taugait)
add_test(NAME multihost COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost/with_hosts.sh 4 $<TARGET_FILE:test_multihost>)
set_tests_properties(multihost PROPERTIES LABELS multihost ENVIRONMENT "TAUGAIT_DOMAIN=23" RESOURCE_LOCK test_multihost
                     TIMEOUT 900)
# A study through a real Slurm (munge, slurmctld, slurmd on 127.0.0.1) in a nested namespace.
add_test(NAME Slurm.AStudyCancelledAndSubmittedAgainEqualsTheLocalRun
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm.sh $<TARGET_FILE:taugait> ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.AStudyCancelledAndSubmittedAgainEqualsTheLocalRun PROPERTIES LABELS integration
                     ENVIRONMENT "TAUGAIT_DOMAIN=46" TIMEOUT 600)
add_test(NAME Deploy.TheSystemdUnitsVerifyAndATypoIsCaught
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy/check_units.sh $<TARGET_FILE:taugait> ${PROJECT_SOURCE_DIR})
set_tests_properties(Deploy.TheSystemdUnitsVerifyAndATypoIsCaught PROPERTIES LABELS unit)
# The benchmark's zero-cost workers against a real service (only where the benchmarks are built).
if(TARGET bench_service_capacity)
  taugait_test(test_bench_workers LABEL integration DOMAIN 47 SOURCES integration/test_bench_workers.cpp LIBS taugait_dds)
  add_dependencies(test_bench_workers bench_service_capacity)
endif()
taugait_test(test_security LABEL security DOMAIN 24 SOURCES integration/test_security.cpp LIBS taugait_dds yaml-cpp TIMEOUT 300)
taugait_test(test_forgery LABEL security DOMAIN 43 SOURCES integration/test_forgery.cpp LIBS yaml-cpp TIMEOUT 300)
add_subdirectory(interop)
add_subdirectory(view)
taugait_test(test_ros_mirror LABEL unit SOURCES unit/test_ros_mirror.cpp LIBS taugait_robot_dds)
taugait_test(test_conversions LABEL unit SOURCES unit/test_conversions.cpp LIBS taugait_robot_dds taugait_recording)
taugait_test(test_robot_description LABEL unit SOURCES unit/test_robot_description.cpp LIBS taugait_robot_dds)
taugait_test(test_mcap LABEL unit SOURCES unit/test_mcap.cpp LIBS taugait_recording)
taugait_test(test_network_dot LABEL unit SOURCES unit/test_network_dot.cpp LIBS taugait_evolution)

# The libraries' include graph keeps to docs/architecture.md's layers, with no cycle.
add_test(NAME Layers.IncludesPointDownAndHaveNoCycle
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(Layers.IncludesPointDownAndHaveNoCycle PROPERTIES LABELS unit)
add_test(NAME Layers.TheCheckerNamesEveryKindOfWrongArrow
         COMMAND /bin/bash ${PROJECT_SOURCE_DIR}/tests/layers/checker_catches.sh ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)
set_tests_properties(Layers.TheCheckerNamesEveryKindOfWrongArrow PROPERTIES LABELS unit)

# Every C++ file follows .clang-format, and the check itself catches a misformatted file.
add_test(NAME Format.EveryCxxFileFollowsClangFormat
         COMMAND /bin/bash ${PROJECT_SOURCE_DIR}/tests/format/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Format.EveryCxxFileFollowsClangFormat PROPERTIES LABELS unit)
add_test(NAME Format.TheCheckNamesAMisformattedFile
         COMMAND /bin/bash ${PROJECT_SOURCE_DIR}/tests/format/checker_catches.sh
                 ${PROJECT_SOURCE_DIR}/tests/format/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Format.TheCheckNamesAMisformattedFile PROPERTIES LABELS unit)
# The .clang-tidy that scripts/tidy.sh runs over the sources (after ctest) fails each enforced
# family's finding.
add_test(NAME Tidy.TheConfigurationFailsEachEnforcedCheck
         COMMAND /bin/bash ${PROJECT_SOURCE_DIR}/tests/tidy/checker_catches.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Tidy.TheConfigurationFailsEachEnforcedCheck PROPERTIES LABELS unit)

# The results page's multiplicity policy covers every test it prints: page_tests.csv, made from
# the page by scripts/page_tests.py, must match it (a p added to the page without rerunning the
# script fails here), and the script's adjustments are checked against hand-computed values.
add_test(NAME ResultsPage.EveryPrintedTestIsInThePageWidePolicy
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/page_tests.py --check)
set_tests_properties(ResultsPage.EveryPrintedTestIsInThePageWidePolicy PROPERTIES LABELS unit)
add_test(NAME ResultsPage.TheAdjustmentsAreBenjaminiHochbergAndHolm
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/results/test_page_tests.py)
set_tests_properties(ResultsPage.TheAdjustmentsAreBenjaminiHochbergAndHolm PROPERTIES LABELS unit)
