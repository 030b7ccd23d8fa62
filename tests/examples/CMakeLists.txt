# Tests of the example models under models/examples (and the library components they use)
# against analytic solutions, independent integrations and the canonical file format.
ergon_add_test(examples_tests
  SOURCES
    mass_spring_damper_test.cpp
    series_rlc_test.cpp
    dc_motor_test.cpp
    two_tanks_test.cpp
    pendulum_test.cpp
    cartesian_pendulum_test.cpp
    rigid_inertias_test.cpp
    algebraic_loop_test.cpp
    hierarchical_chain_test.cpp
    signal_blocks_test.cpp
    round_trip_test.cpp
  DEPS Ergon::sim
  LABELS examples)
