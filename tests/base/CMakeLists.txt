# Tests of libs/base: ERGON_ASSERT's messages; the atomic save killed at random moments, with either kind of temporary,
# and the clean-up of stale temporaries. The private file_io_detail.h is reached directly.
ergon_add_test(base_tests
  SOURCES atomic_save_test.cpp error_test.cpp
  DEPS Ergon::base)
target_include_directories(base_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/base/src)
