# The libraries the participants are built from, over the cores (evolution/, sim/, hardware/,
# all over common/): the DDS wrapper (dds), the message conversions of the robot seam (robot_dds)
# and of genomes and trials (gait), MCAP recording, and the studies' cores (experiment: plans,
# scheduling, analyses, reports; no DDS). Nothing here includes a participant.
add_subdirectory(dds)
add_subdirectory(recording)
add_subdirectory(robot_dds)
add_subdirectory(gait)
add_subdirectory(experiment)
