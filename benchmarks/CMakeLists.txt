find_package(benchmark REQUIRED)

# Fluid (issue 2): fluid pass, neighbour build and whole step on Taylor-Green.
add_executable(bench_fluid bench_fluid.cpp)
target_link_libraries(bench_fluid PRIVATE ghostfsi_core benchmark::benchmark)
target_compile_definitions(bench_fluid PRIVATE GHOSTFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Structure (issue 3): Turek-Hron CSM1/CSM3 driver and the internal-force micro-benchmark.
add_executable(fem_csm fem_csm.cpp)
target_link_libraries(fem_csm PRIVATE ghostfsi_core)
add_executable(fem_internal_force fem_internal_force.cpp)
target_link_libraries(fem_internal_force PRIVATE ghostfsi_core benchmark::benchmark_main)

# Ghost particle geometry (issue 4): ns and ghosts per near-wall particle.
add_executable(bench_ghost bench_ghost.cpp)
target_link_libraries(bench_ghost PRIVATE ghostfsi_core benchmark::benchmark)

# Nightly Turek-Hron regression (issue 5): CSM3, CFD2, CFD3, FSI2 at the paper's resolution,
# hours of wall time; the nightly job runs it with `ctest -L validation`, CI does not.
add_test(NAME nightly_turek_hron
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nightly_turek_hron --build ${PROJECT_BINARY_DIR}
                 --out ${PROJECT_BINARY_DIR}/nightly)
set_tests_properties(nightly_turek_hron PROPERTIES LABELS validation TIMEOUT 36000)
