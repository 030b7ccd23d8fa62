# Tests of libs/sim beyond simulation_test.cpp (in tests/dae): IPC blocks and their peers,
# concurrent runs of one built model, models built only to run, events, runs without states,
# results that do not depend on the file's order, warnings where accuracy is at risk, events
# that make an algebraic unknown jump (rigid pairs; electrical networks with a loop through a TF
# or a flow source at a C || R), a reaction network against its closed form, models written from
# docs/file-format.md alone against equations of motion derived by hand.
ergon_add_test(sim_tests
  SOURCES
    concurrent_runs_test.cpp
    row_stream_test.cpp
    ipc_exchange_test.cpp
    run_only_build_test.cpp
    model_events_test.cpp
    stateless_run_test.cpp
    permuted_models_test.cpp
    accuracy_warnings_test.cpp
    algebraic_jump_events_test.cpp
    algebraic_loop_events_test.cpp
    reaction_network_test.cpp
    cubic_table_run_test.cpp
    vector_signals_test.cpp
    held_relations_test.cpp
    docs_only_models_test.cpp
  DEPS Ergon::sim)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/dae)
