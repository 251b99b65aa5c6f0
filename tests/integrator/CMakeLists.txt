ghostfsi_add_test(test_integrator SOURCES test_conservation.cpp test_taylor_green.cpp test_walls.cpp
                  test_open_boundary.cpp test_rotated_channel.cpp)
ghostfsi_add_test(test_fsi2 SOURCES test_fsi2.cpp LABELS regression)

# Issue 4 at full resolution, the repository's case files: about 3.5 CPU minutes on one core.
ghostfsi_add_test(test_rotated_channel_full SOURCES test_rotated_channel_full.cpp
  LABELS validation)
