# Boundary to SUNDIALS IDA: integrates a DaeSystem. SUNDIALS stays private to this library.
ergon_add_library(solver
  SOURCES
    src/ida_solver.cpp
    src/ida_callbacks.cpp
    src/linear_solver_setup.cpp
    src/sundials_check.cpp
    src/options_check.cpp
    src/sample_times.cpp
    src/event_accumulation.cpp
    src/event_times.cpp
    src/accuracy_warnings.cpp
    src/consistent_values.cpp
    src/blocked_crossing.cpp
    src/held_relations.cpp
    src/algebraic_unknowns.cpp
    src/stateless_run.cpp
    src/failure_report.cpp
    src/serial_vector_ops.cpp
  DEPS Ergon::base
  PRIVATE_DEPS
    Eigen3::Eigen
    SUNDIALS::ida_shared
    SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunmatrixsparse_shared
    SUNDIALS::sunlinsolklu_shared)
