ghostfsi_add_test(test_ghost SOURCES test_ghost_geometry.cpp test_ghost_scenes.cpp
                  test_ghost_runs.cpp test_ghost_symmetry.cpp)
