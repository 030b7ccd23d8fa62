# Tests of libs/solver against analytic solutions of small hand-written DAEs.
ergon_add_test(solver_tests
  SOURCES
    ida_solver_test.cpp
    dae_accuracy_test.cpp
    linear_solver_test.cpp
    sample_times_test.cpp
    failure_test.cpp
    options_test.cpp
    serial_vector_ops_test.cpp
    event_accumulation_test.cpp
    event_times_test.cpp
    algebraic_unknowns_test.cpp
    accuracy_warnings_test.cpp
    blocked_crossing_test.cpp
    held_relations_test.cpp
  DEPS Ergon::solver SUNDIALS::nvecserial_shared
  LABELS solver)
# The optimised serial vector operations (serial_vector_ops.h) and the event list are private
# to libs/solver and tested directly.
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/solver/src)
