# Tests of libs/geometry, one file per source file.
ergon_add_test(geometry_tests
  SOURCES
    stl_reader_test.cpp
    stl_writer_test.cpp
    mesh_check_test.cpp
    mass_properties_test.cpp
    primitives_test.cpp
  DEPS Ergon::geometry)

# The `ergon massprops` command: its source lives beside the library (it is compiled into the
# ergon program) and is tested here as a function, with its output captured.
set(ERGON_GEOMETRY_CLI_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../libs/geometry/cli)
ergon_add_test(geometry_cli_tests
  SOURCES
    command_massprops_test.cpp
    ${ERGON_GEOMETRY_CLI_DIR}/command_massprops.cpp
  DEPS Ergon::geometry)
target_include_directories(geometry_cli_tests PRIVATE ${ERGON_GEOMETRY_CLI_DIR})

# Benchmark (not a test; timings are never asserted): loading a 1-million-triangle binary STL.
add_executable(stl_load_benchmark stl_load_benchmark.cpp)
target_link_libraries(stl_load_benchmark PRIVATE Ergon::geometry Ergon::warnings)
