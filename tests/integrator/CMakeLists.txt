ghostfsi_add_test(test_integrator SOURCES test_conservation.cpp test_taylor_green.cpp test_walls.cpp
                  test_open_boundary.cpp)
ghostfsi_add_test(test_fsi2 SOURCES test_fsi2.cpp LABELS regression)
