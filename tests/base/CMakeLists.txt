# Tests of libs/base. The heap policy is process-wide: its tests run one per process (ctest
# runs each GoogleTest case on its own).
ergon_add_test(base_heap_tests
  SOURCES large_page_heap_test.cpp
  DEPS Ergon::base)
