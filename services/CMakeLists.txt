# Everything that speaks DDS, over the cores (evolution/, sim/, hardware/, all over common/): the
# DDS wrapper, the message conversions, the participants, the studies and the `taugait` front end.
add_subdirectory(dds)
add_subdirectory(recording)
add_subdirectory(robot_dds)
add_subdirectory(gait)
add_subdirectory(sim_node)
add_subdirectory(bridge)
add_subdirectory(evolution_service)
add_subdirectory(experiment)
add_subdirectory(controller)
add_subdirectory(view)
add_subdirectory(topic)
add_subdirectory(cli)
