# Machinery: cell grid, OpenMP pass helpers, per-thread buffers; with -DGHOSTFSI_MPI=ON also the
# MPI communicator and the METIS element partition (parallel/mpi/, not compiled otherwise).
add_library(ghostfsi_parallel STATIC cell_grid.cpp)
target_include_directories(ghostfsi_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostfsi_parallel PUBLIC ghostfsi_kernels ghostfsi_options)

if(GHOSTFSI_MPI)
  find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
  find_library(METIS_LIBRARY metis REQUIRED)
  target_sources(ghostfsi_parallel PRIVATE mpi/communicator.cpp mpi/element_partition.cpp)
  target_include_directories(ghostfsi_parallel PRIVATE ${METIS_INCLUDE_DIR})
  target_link_libraries(ghostfsi_parallel PRIVATE ${METIS_LIBRARY})
endif()
