# Tests of libs/sweep (plans, runs, the sweep directory, CSV comparison) and of the ergon
# sweep and ergon compare commands (byte identity with ergon run).
ergon_add_test(sweep_tests
  SOURCES
    sweep_plan_test.cpp
    sweep_test.cpp
    csv_compare_test.cpp
    ergon_sweep_test.cpp
  DEPS Ergon::sweep)
add_dependencies(sweep_tests ergon)

# ergon-sweep-mpi under mpirun (when MPI is there; the test runs mpirun from PATH).
if(TARGET ergon-sweep-mpi)
  ergon_add_test(sweep_mpi_tests SOURCES ergon_sweep_mpi_test.cpp DEPS Ergon::sweep)
  add_dependencies(sweep_mpi_tests ergon ergon-sweep-mpi)
endif()
