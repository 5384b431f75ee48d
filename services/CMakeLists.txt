# The DDS plumbing every participant shares, the monitoring tool, and the `taugait` front end.
add_subdirectory(robot)
add_subdirectory(config)
add_subdirectory(dds)
add_subdirectory(robot_dds)
add_subdirectory(gait)
add_subdirectory(evolution_service)
add_subdirectory(topic)
add_subdirectory(cli)
