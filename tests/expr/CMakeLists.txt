# Unit tests of libs/expr, one file per source file.
ergon_add_test(expr_tests
  SOURCES
    parser_test.cpp
    builders_test.cpp
    differentiate_test.cpp
    evaluate_test.cpp
    tape_test.cpp
    resolve_test.cpp
    table_test.cpp
  DEPS Ergon::expr)
