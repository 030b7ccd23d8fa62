# Tests of libs/urdf: the reader against hand-computed frames and its error messages.
ergon_add_test(urdf_tests
  SOURCES
    urdf_reader_test.cpp
  DEPS Ergon::urdf)
