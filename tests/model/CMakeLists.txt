# Tests of libs/model (and of libs/base's file_io, which saving goes through).
ergon_add_test(model_tests
  SOURCES
    bgm_file_test.cpp
    bundle_connection_test.cpp
    element_kind_test.cpp
    component_library_test.cpp
    file_io_test.cpp
    json_document_test.cpp
    input_limits_test.cpp
    layout_test.cpp
  DEPS Ergon::model simdjson::simdjson)
# The private JSON reading (libs/model/src/json_document.h, which includes simdjson) is tested
# directly.
target_include_directories(model_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/model/src)

# Build-time (semantic) errors of models: flattening, references, structure. Needs libs/dae.
ergon_add_test(model_errors_tests
  SOURCES model_errors_test.cpp build_limits_test.cpp
  DEPS Ergon::dae)

# Whole-executable entries too, so that `ctest -R model` selects these suites (the
# per-case entries are named after the GoogleTest suites).
add_test(NAME model_tests_all COMMAND model_tests)
add_test(NAME model_errors_tests_all COMMAND model_errors_tests)
set_tests_properties(model_tests_all model_errors_tests_all PROPERTIES TIMEOUT 300)
