find_package(GTest REQUIRED)
include(GoogleTest)

# ghostfsi_add_test(NAME SOURCES... [LABELS l1 l2]): one GoogleTest executable per subsystem.
function(ghostfsi_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ghostfsi_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GHOSTFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GHOSTFSI_EXE="$<TARGET_FILE:ghostfsi>")
  add_dependencies(${name} ghostfsi)
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(sub sph parallel case io integrator fem ghost boundary)
  add_subdirectory(${sub})
endforeach()

# The MPI domain decomposition (label "mpi", run under mpirun): only with -DGHOSTFSI_MPI=ON.
if(GHOSTFSI_MPI)
  add_subdirectory(mpi)
endif()
