target_sources(ghostfsi_core PRIVATE wall_segments.cpp ghost_pass.cpp lattice_calibration.cpp mirror_pass.cpp moments.cpp open_boundary.cpp
                                    penetration.cpp wall_support.cpp)
