# Tests of libs/ipc, one file per source file plus whole sessions, faults and a peer written
# from docs/protocol.md alone. Every wait is short; no test may hang (ctest TIMEOUT 60).
ergon_add_test(ipc_tests
  SOURCES
    message_test.cpp
    pipe_directory_test.cpp
    simulation_endpoint_test.cpp
    visual_endpoint_test.cpp
    session_test.cpp
    fault_test.cpp
    doc_peer_test.cpp
    peer_death_test.cpp
  DEPS Ergon::ipc
  TIMEOUT 60)

# Benchmark (not a test; timings are never asserted): round-trip latency per exchange.
add_executable(ipc_latency_benchmark ipc_latency_benchmark.cpp)
target_link_libraries(ipc_latency_benchmark PRIVATE Ergon::ipc Ergon::warnings)
# A quick run so that the program keeps working (no timing asserted).
add_test(NAME ipc_latency_smoke COMMAND ipc_latency_benchmark --count 200)
set_tests_properties(ipc_latency_smoke PROPERTIES TIMEOUT 60)
