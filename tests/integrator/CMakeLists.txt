ghostfsi_add_test(test_integrator SOURCES test_conservation.cpp test_taylor_green.cpp test_walls.cpp
  test_rotated_channel.cpp)
