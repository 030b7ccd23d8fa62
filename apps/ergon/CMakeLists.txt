# The command-line parsing and the sweep's set-up, shared by ergon and ergon-sweep-mpi.
add_library(ergon_cli STATIC command_line.cpp command_sweep.cpp)
target_include_directories(ergon_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ergon_cli PUBLIC Ergon::sweep PRIVATE Ergon::warnings)

add_executable(ergon
  main.cpp
  command_run.cpp
  command_compare.cpp
  command_equations.cpp
  command_check.cpp
  command_format.cpp
  command_parts.cpp
  command_import_urdf.cpp
  command_visual_script.cpp
  ${PROJECT_SOURCE_DIR}/libs/geometry/cli/command_massprops.cpp)
target_include_directories(ergon PRIVATE ${PROJECT_SOURCE_DIR}/libs/geometry/cli)
target_link_libraries(ergon PRIVATE ergon_cli Ergon::geometry Ergon::urdf Ergon::warnings)

# `ergon sweep --hdf5` loads the HDF5 module (libs/sweep/src/hdf5_module.h).
add_dependencies(ergon ergon-sweep-hdf5)
