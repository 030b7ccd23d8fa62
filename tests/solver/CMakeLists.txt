# Tests of libs/solver against analytic solutions of small hand-written DAEs.
ergon_add_test(solver_tests
  SOURCES
    ida_solver_test.cpp
    dae_accuracy_test.cpp
    linear_solver_test.cpp
    sample_times_test.cpp
    failure_test.cpp
    options_test.cpp
  DEPS Ergon::solver
  LABELS solver)
