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

# NACA profile (32)-(34), its body mesh, exclusion shape and case keys.
ghostfsi_add_test(test_naca SOURCES test_naca.cpp)
# The airfoil submerged at rest: its buoyancy from the ghost forces, about 20 s.
ghostfsi_add_test(test_naca_regression SOURCES test_naca_regression.cpp LABELS regression)

# scripts/naca_plot.py on synthetic data with known answers (skipped, code 77, without Debian's
# python3-numpy, -h5py and -matplotlib).
find_program(GHOSTFSI_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GHOSTFSI_SYSTEM_PYTHON)
  add_test(NAME naca_plot_self_test
           COMMAND ${GHOSTFSI_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/naca_plot.py --self-test)
  set_tests_properties(naca_plot_self_test PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
  # The airfoil's potential-flow start: a circle in a channel against the images' solution.
  add_test(NAME potential_start_self_test
           COMMAND ${GHOSTFSI_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/potential_start.py
                   --self-test)
  set_tests_properties(potential_start_self_test PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                       TIMEOUT 120)
  # The airfoil's vortex kick: its circulation and divergence.
  add_test(NAME kick_vortex_self_test
           COMMAND ${GHOSTFSI_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/kick_vortex.py --self-test)
  set_tests_properties(kick_vortex_self_test PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 60)
  # The shear layers' pseudo-spectral reference against Michalke's inviscid growth rate.
  add_test(NAME shear_layer_self_test
           COMMAND ${GHOSTFSI_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/shear_layer.py --self-test)
  set_tests_properties(shear_layer_self_test PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
  # The airfoil wake mode's windowed amplitude and growth rate on a synthetic growing mode.
  add_test(NAME naca_mode_self_test
           COMMAND ${GHOSTFSI_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/naca_mode.py --self-test)
  set_tests_properties(naca_mode_self_test PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 60)
  # The continuity density against the kernel sum, on a box with a known offset.
  add_test(NAME density_drift_self_test
           COMMAND ${GHOSTFSI_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/density_drift.py
                   --self-test)
  set_tests_properties(density_drift_self_test PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                       TIMEOUT 60)
endif()
