target_sources(ghostfsi_core PRIVATE simulation.cpp probes.cpp fluid_decomposition.cpp)
