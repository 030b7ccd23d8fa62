# The sweep's HDF5 file uses the HDF5 C API (found at the top level), privately.
ergon_add_library(sweep
  SOURCES
    src/sweep_plan.cpp
    src/sweep.cpp
    src/sweep_directory.cpp
    src/hdf5_sweep_file.cpp
    src/sweep_summary.cpp
    src/thread_sweep.cpp
    src/csv_compare.cpp
  DEPS Ergon::sim Threads::Threads
  PRIVATE_DEPS hdf5::hdf5)
