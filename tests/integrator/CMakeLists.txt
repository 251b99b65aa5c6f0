ghostfsi_add_test(test_integrator SOURCES test_conservation.cpp test_taylor_green.cpp test_walls.cpp
                  test_open_boundary.cpp test_rotated_channel.cpp test_force_coefficients.cpp
                  test_tensile_control.cpp test_lattice_stability.cpp)
ghostfsi_add_test(test_fsi2 SOURCES test_fsi2.cpp LABELS regression)
# FSI2 at dx = 0.01 restarted in its flutter (tests/data): 248-256 s on one loaded core.
ghostfsi_add_test(test_fsi2_flutter SOURCES test_fsi2_flutter.cpp LABELS regression)
# The paper's tank at dx = 0.1 to 5 s, 122 and 44 wall elements: about 40 CPU seconds.
ghostfsi_add_test(test_still_water SOURCES test_still_water.cpp LABELS regression)

# Issue 4 at full resolution, the repository's case files: about 3.5 CPU minutes on one core.
ghostfsi_add_test(test_rotated_channel_full SOURCES test_rotated_channel_full.cpp
  LABELS validation)
