# Geometry core (no Qt, no VTK): triangle meshes, STL reading and writing, topology checks,
# mass properties and primitive solids. Shared by the CLI and the 3D visualizer.
# cli/command_massprops.cpp is compiled into the ergon program, not into this library.
ergon_add_library(geometry
  SOURCES
    src/mesh.cpp
    src/stl_reader.cpp
    src/stl_writer.cpp
    src/mesh_check.cpp
    src/mass_properties.cpp
    src/primitives.cpp
  DEPS Ergon::base Eigen3::Eigen)
