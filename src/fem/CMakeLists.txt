# Structure: explicit large-deformation FEM (issue 3). Add sources here with target_sources.
target_sources(ghostfsi_core PRIVATE
  element_block.cpp
  gmsh_reader.cpp
  internal_force.cpp
  mesh.cpp
  meshers.cpp
  naca.cpp
  quad_eas.cpp
  rigid_motion.cpp
  segments.cpp
  selection.cpp
  structure.cpp
  structure_case.cpp)
