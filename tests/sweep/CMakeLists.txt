# Tests of libs/sweep: plans, runs (against analytic responses), the sweep directory and
# --resume, runs on threads (also run under ThreadSanitizer by test.sh), CSV comparison.
ergon_add_test(sweep_tests
  SOURCES
    sweep_plan_test.cpp
    sweep_test.cpp
    csv_compare_test.cpp
    sweep_summary_test.cpp
    shared_build_test.cpp
    thread_sweep_test.cpp
  DEPS Ergon::sweep)

# The ergon sweep and ergon compare commands (byte identity with ergon run, bad input).
ergon_add_test(sweep_cli_tests SOURCES ergon_sweep_test.cpp DEPS Ergon::sweep)
add_dependencies(sweep_cli_tests ergon)

# ergon sweep --hdf5, read back with the HDF5 C API against the CSV files of the same sweep.
ergon_add_test(sweep_hdf5_tests SOURCES ergon_sweep_hdf5_test.cpp DEPS Ergon::sweep hdf5::hdf5)
add_dependencies(sweep_hdf5_tests ergon)

# ergon-sweep-mpi under mpirun (when MPI is there; the test runs mpirun from PATH).
if(TARGET ergon-sweep-mpi)
  ergon_add_test(sweep_mpi_tests SOURCES ergon_sweep_mpi_test.cpp DEPS Ergon::sweep hdf5::hdf5)
  add_dependencies(sweep_mpi_tests ergon ergon-sweep-mpi)
endif()
