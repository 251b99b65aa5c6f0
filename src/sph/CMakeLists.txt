target_sources(ghostfsi_core PRIVATE fluid_state.cpp fluid_pass.cpp density_filter.cpp initial_state.cpp
                                    shift_correction.cpp)
