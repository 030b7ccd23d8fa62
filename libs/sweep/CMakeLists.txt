# The sweep's HDF5 file uses the HDF5 C API (found at the top level) in a module of its own
# (src/hdf5_module.h), loaded when a sweep writes or reads HDF5: the program links no HDF5.
ergon_add_library(sweep
  SOURCES
    src/sweep_plan.cpp
    src/sweep.cpp
    src/shared_build.cpp
    src/sweep_directory.cpp
    src/hdf5_module_loader.cpp
    src/sweep_summary.cpp
    src/thread_sweep.cpp
    src/csv_compare.cpp
  DEPS Ergon::sim Threads::Threads ${CMAKE_DL_LIBS})

add_library(ergon-sweep-hdf5 MODULE src/hdf5_sweep_file.cpp)
target_link_libraries(ergon-sweep-hdf5 PRIVATE ergon_sweep hdf5::hdf5 Ergon::warnings)
target_link_options(ergon-sweep-hdf5 PRIVATE -Wl,--no-undefined)
set_target_properties(ergon-sweep-hdf5 PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# The programs and tests that may write or read HDF5 depend on the module (add_dependencies
# beside them).
