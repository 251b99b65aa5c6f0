# Tests of the MPI build (label "mpi"), each run under mpirun on 1, 2 and 3 ranks
# (--oversubscribe: the machine may have fewer cores than ranks).
# ghostfsi_add_mpi_test(NAME SOURCES...): one executable, one ctest entry per rank count.
function(ghostfsi_add_mpi_test name)
  add_executable(${name} ${ARGN} mpi_test_main.cpp)
  target_link_libraries(${name} PRIVATE ghostfsi_core GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    GHOSTFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GHOSTFSI_EXE="$<TARGET_FILE:ghostfsi>")
  add_dependencies(${name} ghostfsi)
  foreach(np 1 2 3)
    add_test(NAME ${name}_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root
                     ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:${name}>)
    # One OpenMP thread per rank: the ranks already oversubscribe the cores.
    set_tests_properties(${name}_np${np} PROPERTIES LABELS mpi TIMEOUT 300
                         ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endfunction()

ghostfsi_add_mpi_test(test_mpi_fem test_mpi_fem.cpp)
ghostfsi_add_mpi_test(test_mpi_fluid test_mpi_fluid.cpp)
ghostfsi_add_mpi_test(test_mpi_fsi2 test_mpi_fsi2.cpp)

# A run stopped after a checkpoint and restarted on as many ranks: the same outputs, bit for bit
# (needs Debian's python3-h5py; skipped with code 77 without it).
foreach(np 2 3)
  add_test(NAME mpi_restart_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.sh $<TARGET_FILE:ghostfsi>
                   ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} ${np})
  set_tests_properties(mpi_restart_np${np} PROPERTIES LABELS mpi TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

# ghostfsi run on 2 and 3 ranks against 1: gathered fields, probes.csv, summary.json.
foreach(np 2 3)
  add_test(NAME mpi_run_vs_serial_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_vs_serial.sh $<TARGET_FILE:ghostfsi>
                   ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} ${np})
  set_tests_properties(mpi_run_vs_serial_np${np} PROPERTIES LABELS mpi TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()

ghostfsi_add_mpi_test(test_mpi_rebalance test_mpi_rebalance.cpp)
