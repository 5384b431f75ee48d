# The bottom layer, used by every core and participant: the robot seam (joint arrays, targets,
# states, AX-12A units) and the strict YAML field reader. No DDS, no physics, no NEAT.
add_subdirectory(errors)
add_subdirectory(robot)
add_subdirectory(config)
add_subdirectory(process)
add_subdirectory(build_info)
