# tests of fem
ghostfsi_add_test(test_fem SOURCES
  test_critical_step.cpp
  test_dynamics.cpp
  test_gmsh.cpp
  test_material.cpp
  test_mesh.cpp
  test_oscillation.cpp
  test_patch.cpp
  test_random_wall.cpp
  test_rigid.cpp
  test_structure_case.cpp)

# Turek-Hron CSM1/CSM3 on a 40 x 4 bar: about 20 s, so not in the "unit" label.
ghostfsi_add_test(test_fem_regression SOURCES test_csm_regression.cpp LABELS regression)
