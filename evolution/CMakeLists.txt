# The learning half: NEAT, CPPNs, the HyperNEAT / tau-HyperNEAT decoder and the substrate
# runtime. No DDS here: evaluation goes through the BatchEvaluator seam.
add_library(taugait_evolution
  src/random.cpp
  src/verified_evaluator.cpp
  src/activation.cpp
  src/genome.cpp
  src/innovation_record.cpp
  src/neat_config.cpp
  src/distance.cpp
  src/reproduction.cpp
  src/population.cpp
  src/cppn.cpp
  src/substrate.cpp
  src/substrate_network.cpp
  src/batch_evaluator.cpp
  src/serialization.cpp
  src/network_dot.cpp)
target_include_directories(taugait_evolution PUBLIC include)
target_link_libraries(taugait_evolution PUBLIC yaml-cpp taugait_errors Threads::Threads PRIVATE taugait_config taugait_warnings)
