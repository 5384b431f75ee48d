# The participants, each a thin shell (DDS, clock, files) over the libraries in libs/ and the
# cores below them (evolution/, sim/, hardware/, all over common/), and the `taugait` front end.
add_subdirectory(sim_node)
add_subdirectory(bridge)
add_subdirectory(evolution_service)
add_subdirectory(controller)
add_subdirectory(view)
add_subdirectory(topic)
add_subdirectory(cli)
