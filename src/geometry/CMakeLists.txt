target_sources(ghostfsi_core PRIVATE naca.cpp shape.cpp)
