# Tests of the ergon command-line program: runs the binary and checks its output and status.
ergon_add_test(apps_tests
  SOURCES ergon_cli_test.cpp ergon_cli_limits_test.cpp ergon_run_stream_test.cpp
    ergon_cli_import_test.cpp ergon_cli_set_test.cpp
  DEPS Ergon::base Ergon::geometry)
add_dependencies(apps_tests ergon)
