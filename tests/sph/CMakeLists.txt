ghostfsi_add_test(test_sph SOURCES test_kernels.cpp test_geometry_and_rules.cpp
                  test_shift_correction.cpp test_delta_plus_shift.cpp
                  test_density_filter.cpp test_lattice_spectrum.cpp)
